// aubs render: the avatar driven by a blend-shape track (or by named weights), rendered offscreen
// to a PNG, a folder of PNGs or a video; ground truth beside predictions from one camera, or the
// predictions coloured by their per-vertex displacement from the ground truth.

#include "cli_support.h"

#include "core/avatar/bundled_avatar.h"
#include "core/avatar/face_pose.h"
#include "core/avatar/gltf_loader.h"
#include "core/io/file_error.h"
#include "core/io/format.h"
#include "core/render/offscreen_renderer.h"
#include "core/io/atomic_write.h"
#include "core/io/video_output.h"

#include <QDir>
#include <QFileInfo>
#include <optional>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

namespace aubs::cli {
namespace {

using avatar::FacePose;

enum class OutKind { Png, Folder, Video };

OutKind outKind(const QString &out)
{
    const QString suffix = QFileInfo(out).suffix().toLower();
    if (suffix == QLatin1String("png"))
        return OutKind::Png;
    if (suffix == QLatin1String("mp4") || suffix == QLatin1String("avi") || suffix == QLatin1String("mkv") ||
        suffix == QLatin1String("mov"))
        return OutKind::Video;
    if (suffix.isEmpty() || QFileInfo(out).isDir())
        return OutKind::Folder;
    throw UsageError(QStringLiteral("--out expects FILE.png, a folder or VIDEO.mp4/.avi/.mkv, got '%1'").arg(out));
}

std::pair<int, int> parseSize(const QString &text)
{
    const QStringList wh = text.toLower().split(QLatin1Char('x'));
    bool okW = false, okH = false;
    const int w = wh.value(0).toInt(&okW), h = wh.value(1).toInt(&okH);
    if (wh.size() != 2 || !okW || !okH || w < 16 || h < 16 || w > 8192 || h > 8192)
        throw UsageError(QStringLiteral("--size expects WxH between 16 and 8192, got '%1'").arg(text));
    return {w, h};
}

// --set NAME=VALUE, applied over every view's pose.
std::vector<std::pair<QString, float>> parseSets(const QStringList &sets)
{
    std::vector<std::pair<QString, float>> out;
    for (const QString &s : sets) {
        const qsizetype eq = s.indexOf(QLatin1Char('='));
        FacePose probe;
        if (eq <= 0 || !avatar::setChannel(probe, s.left(eq), 0.f))
            throw UsageError(QStringLiteral("--set expects NAME=VALUE with an ARKit blend shape or rotation name "
                                            "(jawOpen=1, HeadYaw=0.3), got '%1'").arg(s));
        // Weights run 0 to 1 and rotations are radians; beyond +-10 nothing is a face any more.
        const double v = number(s.mid(eq + 1), QStringLiteral("--set ") + s.left(eq), {-10, 10});
        out.emplace_back(s.left(eq), float(v));
    }
    return out;
}

// A track that drives an avatar: blend shapes, not action units or anything else.
Track blendShapeTrack(const QString &path, const QString &option)
{
    Track t = readTrack(path);
    if (t.kind() != TrackKind::BlendShapes)
        throw FileError(path, QStringLiteral("%1 needs blend-shape weights; this is a %2 track without blend shapes")
                                  .arg(option, t.source().format));
    return t;
}

void writePng(const QString &path, const cv::Mat &image)
{
    std::vector<uchar> bytes;
    if (!cv::imencode(".png", image, bytes))
        throw FileError(path, QStringLiteral("cannot encode the PNG"));
    writeFileAtomically(path, QByteArray(reinterpret_cast<const char *>(bytes.data()), qsizetype(bytes.size())));
}

// Sample indices to render from --time or --frames (A:B, B excluded).
std::vector<int> samplesToRender(const QCommandLineParser &parser, const Track *track)
{
    if (!track)
        return {0};
    if (track->isEmpty())
        throw FileError(track->source().path, QStringLiteral("the track has no samples"));
    if (parser.isSet(QStringLiteral("time"))) {
        const double t = numberOption(parser, QStringLiteral("time"), {0, track->duration()}, 0);
        return {track->sampleAtOrBefore(track->startTime() + t)};
    }
    int a = 0, b = track->sampleCount();
    if (parser.isSet(QStringLiteral("frames"))) {
        const QStringList ab = parser.value(QStringLiteral("frames")).split(QLatin1Char(':'));
        bool okA = false, okB = false;
        a = ab.value(0).isEmpty() ? 0 : ab.value(0).toInt(&okA);
        b = ab.value(1).isEmpty() ? track->sampleCount() : ab.value(1).toInt(&okB);
        if (ab.value(0).isEmpty()) okA = true;
        if (ab.value(1).isEmpty()) okB = true;
        if (ab.size() != 2 || !okA || !okB || a < 0 || b <= a)
            throw UsageError(QStringLiteral("--frames expects A:B with 0 <= A < B (B excluded), got '%1'")
                                 .arg(parser.value(QStringLiteral("frames"))));
        b = std::min(b, track->sampleCount());
        if (a >= b)
            throw UsageError(QStringLiteral("--frames %1 starts after the track's last sample (%2 samples)")
                                 .arg(parser.value(QStringLiteral("frames"))).arg(track->sampleCount()));
    }
    std::vector<int> samples;
    for (int i = a; i < b; ++i)
        samples.push_back(i);
    return samples;
}

int run(const QStringList &args)
{
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("avatar"), QStringLiteral("glTF 2.0 / GLB avatar (default: the bundled ICT-FaceKit head)."), QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("weights"), QStringLiteral("Blend-shape track that drives the (first) avatar: Live Link Face CSV, plain CSV ..."), QStringLiteral("TRACK")});
    parser.addOption({QStringLiteral("time"), QStringLiteral("Render the sample at or before SECONDS after the track's start."), QStringLiteral("SECONDS")});
    parser.addOption({QStringLiteral("frames"), QStringLiteral("Render samples A to B-1 (0-based; either side may be empty)."), QStringLiteral("A:B")});
    addRepeatableOption(parser, {QStringLiteral("set"), QStringLiteral("Set a blend shape or rotation on every view (repeatable): jawOpen=1."), QStringLiteral("NAME=VALUE")});
    addRepeatableOption(parser, {QStringLiteral("side-by-side"), QStringLiteral("A prediction track drawn beside the --weights avatar, same camera (repeatable)."), QStringLiteral("TRACK")});
    parser.addOption({QStringLiteral("overlay"), QStringLiteral("Draw each --side-by-side track alone, coloured by its per-vertex displacement from --weights.")});
    parser.addOption({QStringLiteral("max-error"), QStringLiteral("With --overlay: displacement in millimetres shown as full red (default: each frame's largest)."), QStringLiteral("MM")});
    parser.addOption({QStringLiteral("camera"), QStringLiteral("front, three-quarter or profile."), QStringLiteral("PRESET"), QStringLiteral("front")});
    parser.addOption({QStringLiteral("size"), QStringLiteral("Size of each view."), QStringLiteral("WxH"), QStringLiteral("800x800")});
    parser.addOption({QStringLiteral("video"), QStringLiteral("Put this video's frame at the same time left of the avatars (the paper's Figure 1)."), QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("fps"), QStringLiteral("Frame rate of a video output (default: the track's rate)."), QStringLiteral("FPS")});
    parser.addOption({QStringLiteral("out"), QStringLiteral("FILE.png, a folder (one PNG per frame) or VIDEO.mp4/.avi/.mkv."), QStringLiteral("PATH")});
    parseOrExit(parser, QStringLiteral("render"),
                QStringLiteral("Renders the avatar offscreen (VTK, software OpenGL works) driven by a blend-shape track or by\n"
                               "--set weights. Needs an X display: on a headless machine run it under xvfb-run.\n"
                               "Examples:\n"
                               "  aubs render --set jawOpen=1 --set eyeBlinkLeft=1 --out face.png\n"
                               "  aubs render --weights gt.csv --side-by-side pred.csv --time 2.5 --out frame.png\n"
                               "  aubs render --weights gt.csv --side-by-side pred.csv --overlay --frames 0:600 --out error.mp4\n"
                               "  aubs render --weights gt.csv --side-by-side pred.csv --video face.mp4 --time 3 --out figure1.png"),
                args);
    if (!parser.isSet(QStringLiteral("out")))
        throw UsageError(QStringLiteral("--out is required"));
    const QString out = parser.value(QStringLiteral("out"));
    const OutKind kind = outKind(out);
    const auto [width, height] = parseSize(parser.value(QStringLiteral("size")));
    const auto sets = parseSets(parser.values(QStringLiteral("set")));
    const auto preset = render::cameraPresetFromName(parser.value(QStringLiteral("camera")));
    if (!preset)
        throw UsageError(QStringLiteral("--camera expects front, three-quarter or profile"));
    const QStringList predictionPaths = parser.values(QStringLiteral("side-by-side"));
    const bool overlay = parser.isSet(QStringLiteral("overlay"));
    if ((overlay || !predictionPaths.isEmpty()) && !parser.isSet(QStringLiteral("weights")))
        throw UsageError(QStringLiteral("--side-by-side and --overlay compare with the --weights track: give it"));
    if (overlay && predictionPaths.isEmpty())
        throw UsageError(QStringLiteral("--overlay needs at least one --side-by-side track"));
    if (!parser.isSet(QStringLiteral("weights")) && sets.empty())
        throw UsageError(QStringLiteral("give --weights TRACK or at least one --set NAME=VALUE"));
    if (parser.isSet(QStringLiteral("time")) && parser.isSet(QStringLiteral("frames")))
        throw UsageError(QStringLiteral("give either --time or --frames"));
    const double maxErrorMm = numberOption(parser, QStringLiteral("max-error"), {0, 1000, true}, 0);
    const double fpsOption = numberOption(parser, QStringLiteral("fps"), {0, 240, true}, 0);
    const QStringList inputs = QStringList{parser.value(QStringLiteral("avatar")), parser.value(QStringLiteral("weights")),
                                           parser.value(QStringLiteral("video"))} + predictionPaths;
    if (kind != OutKind::Folder)
        refuseOutputOntoInputs(out, inputs);

    QString avatarPath = parser.value(QStringLiteral("avatar"));
    if (avatarPath.isEmpty()) {
        avatarPath = avatar::bundledAvatarPath();
        if (avatarPath.isEmpty())
            throw UsageError(QStringLiteral("the bundled avatar (resources/avatars/ict_arkit_head.glb) was not found: give --avatar"));
    }
    const avatar::Avatar head = avatar::loadAvatar(avatarPath);

    std::vector<Track> tracks;  // ground truth first, then the predictions
    QStringList labels;
    if (parser.isSet(QStringLiteral("weights"))) {
        tracks.push_back(blendShapeTrack(parser.value(QStringLiteral("weights")), QStringLiteral("--weights")));
        labels << (predictionPaths.isEmpty() ? QString() : QStringLiteral("Ground truth"));
    }
    for (const QString &p : predictionPaths) {
        tracks.push_back(blendShapeTrack(p, QStringLiteral("--side-by-side")));
        labels << QFileInfo(p).completeBaseName();
    }
    const std::vector<int> samples = samplesToRender(parser, tracks.empty() ? nullptr : &tracks.front());
    if (kind == OutKind::Png && samples.size() != 1)
        throw UsageError(QStringLiteral("a PNG holds one frame: give --time, a one-frame --frames A:A+1, or a folder or video for --out"));

    cv::VideoCapture video;
    if (parser.isSet(QStringLiteral("video"))) {
        if (overlay || predictionPaths.size() != 1)
            throw UsageError(QStringLiteral("--video makes the Figure 1 layout: one --side-by-side track, no --overlay"));
        if (!video.open(QFile::encodeName(parser.value(QStringLiteral("video"))).toStdString()))
            throw FileError(parser.value(QStringLiteral("video")), QStringLiteral("OpenCV cannot open the video"));
    }

    const int views = std::max<int>(1, int(tracks.size()));
    render::OffscreenRenderer renderer(head, views, width, height,
                                       overlay ? render::Layout::ErrorOverlay : render::Layout::SideBySide);
    renderer.setCameraPreset(*preset);
    if (overlay) {
        labels.removeFirst();
        for (QString &l : labels)
            l = QStringLiteral("%1: error vs ground truth").arg(l);
        if (maxErrorMm > 0)
            renderer.setMaxError(float(maxErrorMm / 1000.0));
    }
    renderer.setLabels(labels);

    double fps = fpsOption > 0 ? fpsOption : tracks.empty() ? 30.0 : tracks.front().nominalRate();
    if (!(fps > 0) || fps > 240)
        fps = 30.0;
    std::optional<VideoOutput> videoOut;
    if (kind == OutKind::Video)
        videoOut.emplace(out, fps);
    if (kind == OutKind::Folder && !QDir().mkpath(out))
        throw FileError(out, QStringLiteral("cannot create the output folder"));

    for (size_t i = 0; i < samples.size(); ++i) {
        std::vector<FacePose> poses;
        const double t = tracks.empty() ? 0.0 : tracks.front().timeAt(samples[i]);
        for (size_t k = 0; k < tracks.size(); ++k)
            poses.push_back(k == 0 ? avatar::poseAtSample(tracks[0], samples[i]) : avatar::poseAt(tracks[k], t));
        if (poses.empty())
            poses.emplace_back();
        for (FacePose &p : poses)
            for (const auto &[name, value] : sets)
                avatar::setChannel(p, name, value);
        cv::Mat image;
        if (video.isOpened()) {
            video.set(cv::CAP_PROP_POS_MSEC, (t - tracks.front().startTime()) * 1000.0);
            cv::Mat frame;
            if (!video.read(frame) || frame.empty())
                throw FileError(parser.value(QStringLiteral("video")),
                                QStringLiteral("no frame at %1 s (the video is shorter than the track, or damaged)")
                                    .arg(t - tracks.front().startTime()));
            image = render::renderFigureOne(renderer, frame, poses[0], poses[1]);
        } else {
            image = renderer.render(poses);
        }
        if (kind == OutKind::Png) {
            writePng(out, image);
        } else if (kind == OutKind::Folder) {
            const QString file = QDir(out).filePath(QStringLiteral("frame_%1.png").arg(samples[i], 6, 10, QLatin1Char('0')));
            refuseOutputOntoInputs(file, inputs);
            writePng(file, image);
        } else {
            videoOut->write(image);
        }
        if (samples.size() > 1)
            reportProgress(qsizetype(i + 1), qsizetype(samples.size()), QStringLiteral("frames"));
    }
    if (videoOut)
        videoOut->finish();  // throws unless every frame is in the file
    printLine(QStringLiteral("%1: %2 frame(s), %3 view(s) of %4x%5%6")
                  .arg(out).arg(videoOut ? videoOut->frames() : int(samples.size())).arg(views).arg(width).arg(height)
                  .arg(videoOut ? QStringLiteral(", codec %1 at %2 fps").arg(videoOut->codec()).arg(fps) : QString()));
    return kExitOk;
}

int runGuarded(const QStringList &args)
{
    try {
        return run(args);
    } catch (const render::RenderUnavailable &e) {
        printError(QStringLiteral("aubs render: %1").arg(QString::fromUtf8(e.what())));
        return kExitFailure;
    }
}

CommandRegistration reg("render", QT_TRANSLATE_NOOP("aubs::cli::Commands", "render the avatar offscreen from a track or weights (PNG, folder, video)"), &runGuarded);

}  // namespace
}  // namespace aubs::cli
