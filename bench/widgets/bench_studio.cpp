// Speed of the studio's views, the figures of docs/studio.md:
//  1. curves: a full redraw with 156 curves of 10,000 samples visible (52 small plots x 3 tracks),
//     beside the same 156 curves in one plot, and a cursor move (its own layer);
//  2. scrubbing with a 1080p H.264 video and the curves: how long after the last scrub step the
//     frame on screen is exactly the one the clock asks for, with the frame cache cold and filled;
//  3. playback of a 60 fps recording (1080p 60 fps video, a real Live Link Face capture and two
//     predictions): frames shown against frames due, and whether the clock keeps real time.
// Run: xvfb-run -a build/release/bench/widgets/bench_studio [--quick] [--only curves|scrub|playback]
//      [--content camera|noise] [--videos DIR]
#include "core/project/project.h"
#include "core/model/vocabulary.h"
#include "widgets/curves/curves_widget.h"
#include "widgets/session/session.h"
#include "widgets/video/video_widget.h"
#include "widgets/video/video_worker.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QTemporaryDir>
#include <QTextStream>
#include <QThread>
#include <algorithm>
#include <array>
#include <ctime>
#include <sys/resource.h>
#include <functional>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <qcustomplot.h>
#include <random>

using namespace aubs;

namespace {

QTextStream out(stdout);

RecordingTrack blendShapes(const QString &name, TrackRole role, int samples, double rate, double seed)
{
    const QStringList names = vocab::arkitAppleOrder();
    ChannelMatrix values(samples, names.size());
    std::mt19937 rng(uint32_t(seed * 1000));
    std::normal_distribution<float> noise(0.f, 0.03f);
    for (int c = 0; c < names.size(); ++c)
        for (int i = 0; i < samples; ++i)
            values(i, c) = float(0.5 + 0.35 * std::sin(i / rate * (0.7 + 0.05 * c) + seed)) + noise(rng);
    RecordingTrack rt;
    rt.name = name;
    rt.role = role;
    rt.track = std::make_shared<const Track>(names, values, regularTimestamps(samples, rate), rate, TrackKind::BlendShapes);
    return rt;
}

struct Stats {
    double median, p90, max;
};

Stats stats(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return {v[v.size() / 2], v[std::min(v.size() - 1, v.size() * 9 / 10)], v.back()};
}

QString fmt(const Stats &s)
{
    return QStringLiteral("median %1 ms, p90 %2 ms, max %3 ms").arg(s.median, 0, 'f', 1).arg(s.p90, 0, 'f', 1).arg(s.max, 0, 'f', 1);
}

double msSince(const QElapsedTimer &t)
{
    return double(t.nsecsElapsed()) / 1e6;
}

double processCpuSeconds()
{
    rusage u;
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

double threadCpuMs()
{
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

// Wall and GUI-thread CPU time of `redraw` (CPU time is what an idle machine's wall time would
// be: the other helpers' builds share these two cores).
void timeRedraws(const QString &what, int repeats, const std::function<void(int)> &redraw)
{
    std::vector<double> wall, cpu;
    for (int i = 0; i < repeats; ++i) {
        QElapsedTimer t;
        t.start();
        const double c0 = threadCpuMs();
        redraw(i);
        cpu.push_back(threadCpuMs() - c0);
        wall.push_back(msSince(t));
    }
    out << "  " << what << ": wall " << fmt(stats(wall)) << "; CPU median " << QString::number(stats(cpu).median, 'f', 1)
        << " ms\n";
    out.flush();
}

// Every axis rect of the picture holds curve ink (dark or saturated pixels inside its frame):
// what reached the widget is the plots, not a blank or half-painted buffer.
bool everyPlotInked(const QImage &image, const QList<QCPAxisRect *> &rects)
{
    for (const QCPAxisRect *r : rects) {
        int ink = 0;
        const QRect area = r->rect().adjusted(3, 3, -3, -3).intersected(image.rect());
        for (int y = area.top(); y <= area.bottom(); ++y)
            for (int x = area.left(); x <= area.right(); ++x) {
                const QColor c = image.pixelColor(x, y);
                const int hi = std::max({c.red(), c.green(), c.blue()}), lo = std::min({c.red(), c.green(), c.blue()});
                ink += hi < 120 || hi - lo > 60;
            }
        if (ink < area.width())  // a curve crosses the whole width
            return false;
    }
    return !rects.isEmpty();
}

// A full redraw that reaches the screen: replot with rpImmediateRefresh repaints the widget
// synchronously (QWidget::repaint: painted and flushed to the window before it returns).
void redraw(QCustomPlot *plot)
{
    plot->replot(QCustomPlot::rpImmediateRefresh);
}

void benchCurves(int repeats)
{
    Session session;
    session.addTrack(blendShapes("ground truth", TrackRole::GroundTruth, 10000, 60.0, 0.0));
    session.addTrack(blendShapes("model A", TrackRole::Prediction, 10000, 60.0, 0.4));
    session.addTrack(blendShapes("model B", TrackRole::Prediction, 10000, 60.0, 0.9));
    CurvesWidget curves(session);
    curves.resize(1400, 900);
    curves.show();
    session.setShownChannels(vocab::arkitAppleOrder());
    const double span = 10000 / 60.0;
    curves.setTimeRange(0.0, span);  // all 10,000 samples of each curve visible
    QApplication::processEvents();
    QCustomPlot *plot = curves.plot();
    out << "curves: " << curves.plotCount() << " plots, " << curves.graphCount() << " curves x 10000 samples, 1400x900\n";

    for (bool shade : {false, true}) {
        curves.setShadeError(shade);
        const QString with = shade ? QStringLiteral(" with error shading") : QString();
        timeRedraws(QStringLiteral("full redraw") + with, repeats, [&](int) { redraw(plot); });
        // Panning: a new range every time, so nothing drawn before can be reused.
        timeRedraws(QStringLiteral("pan (range changes every redraw)") + with, repeats, [&](int i) {
            curves.setTimeRange(0.001 * (i + 1), span + 0.001 * (i + 1));
            redraw(plot);
        });
        out << "    every plot inked on screen: " << (everyPlotInked(plot->grab().toImage(), plot->axisRects()) ? "yes" : "NO")
            << "\n";
        curves.setTimeRange(0.0, span);
    }
    curves.setShadeError(false);
    timeRedraws(QStringLiteral("zoomed in (5 s = 300 samples per curve visible)"), repeats, [&](int i) {
        curves.setTimeRange(10.0 + 0.01 * i, 15.0 + 0.01 * i);
        redraw(plot);
    });
    curves.setTimeRange(0.0, span);
    timeRedraws(QStringLiteral("cursor move (its own layer)"), repeats * 5, [&](int i) {
        session.clock()->setTime(i * 0.37);
        plot->repaint();
    });

    // For comparison: the same 52 x 3 curves drawn by QCustomPlot's own QCPGraph (adaptive
    // sampling, fast polylines, channel fill for the shading), as the studio did before.
    QCustomPlot plain;
    plain.resize(plot->size());
    plain.setNotAntialiasedElements(QCP::aeAll);
    plain.setPlottingHints(QCP::phFastPolylines | QCP::phCacheLabels);
    plain.plotLayout()->clear();
    std::vector<std::array<QCPGraph *, 3>> graphs;
    for (int c = 0; c < 52; ++c) {
        auto *rect = new QCPAxisRect(&plain);
        plain.plotLayout()->addElement(c % 13, c / 13, rect);
        std::array<QCPGraph *, 3> g{};
        for (int t = 0; t < 3; ++t) {
            g[t] = plain.addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            QVector<double> k(10000), v(10000);
            const Track &tr = *session.track(t).track;
            for (int i = 0; i < 10000; ++i)
                k[i] = tr.timeAt(i), v[i] = tr.value(i, c);
            g[t]->setData(k, v, true);
            g[t]->setPen(QPen(plot->graph(t)->pen()));
        }
        rect->axis(QCPAxis::atBottom)->setRange(0, span);
        rect->axis(QCPAxis::atLeft)->setRange(-0.05, 1.05);
        graphs.push_back(g);
    }
    plain.show();
    QApplication::processEvents();
    timeRedraws(QStringLiteral("(comparison) the same 52 x 3 curves as QCPGraphs"), repeats, [&](int) { redraw(&plain); });
    for (auto &g : graphs)
        for (int t : {1, 2}) {
            g[t]->setBrush(QColor(200, 100, 0, 55));
            g[t]->setChannelFillGraph(g[0]);
        }
    timeRedraws(QStringLiteral("(comparison) QCPGraphs with channel fill shading"), std::max(2, repeats / 4),
                [&](int) { redraw(&plain); });
}

// Frames carry their number in 10 black/white blocks along the bottom (readable after H.264 and
// downscaling), so the benchmark checks that the frame on screen is the one asked for.
constexpr int kNumberBits = 10;

void stampNumber(cv::Mat &frame, int index)
{
    const int w = frame.cols / kNumberBits, h = frame.rows / 10;
    for (int bit = 0; bit < kNumberBits; ++bit)
        cv::rectangle(frame, cv::Rect(bit * w, frame.rows - h, w, h),
                      (index >> bit) & 1 ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 0, 0), cv::FILLED);
}

int readNumber(const QImage &shown)
{
    if (shown.isNull())
        return -1;
    const QImage image = shown.convertToFormat(QImage::Format_RGB888);
    const int w = image.width() / kNumberBits, h = image.height() / 10;
    int n = 0;
    for (int bit = 0; bit < kNumberBits; ++bit) {
        const QColor c = image.pixelColor(bit * w + w / 2, image.height() - h / 2);
        if (c.lightness() > 128)
            n |= 1 << bit;
    }
    return n;
}

enum class Content {
    Camera,  // a face-video-like picture: still textured background, a moving head, sensor noise
    Noise,   // the whole picture new every frame: the worst case for a decoder
};

QString writeVideo(const QString &dir, Content content, int frames, double fps, cv::Size size)
{
    const QString path = QStringLiteral("%1/bench_%2_%3p%4.mp4")
                             .arg(dir, content == Content::Camera ? QStringLiteral("camera") : QStringLiteral("noise"))
                             .arg(size.height)
                             .arg(fps);
    if (QFileInfo::exists(path))
        return path;  // --videos DIR: written by an earlier run
    cv::VideoWriter w(path.toStdString(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, size);
    if (!w.isOpened())
        return {};
    cv::Mat frame(size, CV_8UC3), background(size, CV_8UC3);
    cv::Mat coarse(size / 16, CV_8UC3);
    cv::randu(coarse, 40, 200);
    cv::resize(coarse, background, size, 0, 0, cv::INTER_CUBIC);
    // Sensor noise, new every frame (a window at a random place in a larger noise image), so the
    // encoder has to spend bits on it as on a real camera's picture.
    cv::Mat grain(size * 2, CV_8SC3);
    cv::randn(grain, 0, 3);
    std::mt19937 rng(3);
    for (int i = 0; i < frames; ++i) {
        if (content == Content::Noise) {
            cv::randu(coarse, 0, 255);
            cv::resize(coarse, frame, size, 0, 0, cv::INTER_LINEAR);
        } else {
            background.copyTo(frame);
            const cv::Point head(int(size.width / 2 + size.width / 8 * std::sin(i * 0.05)), int(size.height * 0.45));
            cv::ellipse(frame, head, {size.width / 9, size.height / 4}, 8 * std::sin(i * 0.07), 0, 360, {150, 170, 210}, cv::FILLED);
            const int mouth = int(size.height / 40 * (1.2 + std::sin(i * 0.3)));
            cv::ellipse(frame, head + cv::Point(0, size.height / 9), {size.width / 30, mouth}, 0, 0, 360, {40, 40, 90}, cv::FILLED);
            const cv::Rect window(int(rng() % uint32_t(size.width)), int(rng() % uint32_t(size.height)), size.width, size.height);
            cv::add(frame, grain(window), frame, cv::noArray(), CV_8UC3);
        }
        stampNumber(frame, i);
        w.write(frame);
    }
    return path;
}

struct Window {
    QWidget window;
    VideoWidget *video;
    CurvesWidget *curves;
    Window(Session &session)
    {
        auto *layout = new QHBoxLayout(&window);
        video = new VideoWidget(session);
        curves = new CurvesWidget(session);
        layout->addWidget(video, 1);
        layout->addWidget(curves, 1);
        window.resize(1600, 900);
        window.show();
        session.setShownChannels(vocab::arkitAppleOrder());
        QApplication::processEvents();
    }
};

void spin(double ms)
{
    QElapsedTimer t;
    t.start();
    while (msSince(t) < ms)
        QApplication::processEvents(QEventLoop::AllEvents, 1);
}

QString cacheLine(const VideoWorker *worker)
{
    const VideoWorker::CacheStats c = worker->cacheStats();
    return QStringLiteral("cache %1 frames, %2 MB of %3 MB, %4 hits / %5 misses")
        .arg(c.frames)
        .arg(c.bytes / 1048576.0, 0, 'f', 0)
        .arg(c.byteLimit / 1048576.0, 0, 'f', 0)
        .arg(c.hits)
        .arg(c.misses);
}

// Scrub gestures (15 mouse moves at 60 Hz, ~0.1 s of video each, then the mouse rests), timing
// how long after the last move the frame on screen is exactly the one the clock asks for (by its
// decoded timestamp, and by the number in its pixels). `warm`: first let the cache fill.
void benchScrub(const QString &video, const QString &label, int stops, bool warm)
{
    Session session;
    RecordingTrack v = readRecordingTrack(video);
    const double duration = v.video->duration();
    session.addTrack(v);
    const int samples = int(duration * 60);
    session.addTrack(blendShapes("ground truth", TrackRole::GroundTruth, samples, 60.0, 0.0));
    session.addTrack(blendShapes("model", TrackRole::Prediction, samples, 60.0, 0.5));
    Window w(session);
    VideoWidget *videoWidget = w.video;

    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jump(-1.5, 1.5);
    double t = duration / 2;
    session.clock()->setTime(t);
    QElapsedTimer fill;
    fill.start();
    if (warm)
        while (!videoWidget->worker()->cacheStats().complete && msSince(fill) < 60000)
            spin(20);
    const double fillSeconds = msSince(fill) / 1000;
    std::vector<double> delivery;  // request to exact frame on the GUI thread, every frame of the gestures
    int standIns = 0;              // nearest cached frames shown while an exact one was decoded
    QObject::connect(videoWidget->worker(), &VideoWorker::frameReady, videoWidget,
                     [&](const QImage &, int, double, qint64 requestedAt, bool exact) {
                         if (exact)
                             delivery.push_back((monotonicNs() - requestedAt) / 1e6);
                         else
                             ++standIns;
                     });
    std::vector<double> catchUp;
    int wrongPixels = 0;
    for (int stop = 0; stop < stops; ++stop) {
        const double direction = jump(rng) > 0 ? 1.0 : -1.0;
        for (int step = 0; step < 15; ++step) {
            t = std::clamp(t + direction * (0.05 + 0.1 * std::abs(jump(rng))), 0.0, duration - 0.1);
            session.clock()->setTime(t);
            spin(16.7);
        }
        QElapsedTimer wait;
        wait.start();
        while (!videoWidget->isSettled() && msSince(wait) < 10000)
            QApplication::processEvents(QEventLoop::AllEvents, 1);
        catchUp.push_back(msSince(wait));
        wrongPixels += readNumber(videoWidget->image()) != videoWidget->wantedFrame();
    }
    std::sort(catchUp.begin(), catchUp.end());
    const double p95 = catchUp[std::min(catchUp.size() - 1, catchUp.size() * 95 / 100)];
    const double mbits = QFileInfo(video).size() * 8 / 1e6 / duration;
    out << "scrub " << label << QStringLiteral(" (%1 Mbit/s)").arg(mbits, 0, 'f', 1) << (warm ? QStringLiteral(" (cache filled first: %1 s)").arg(fillSeconds, 0, 'f', 1) : " (cold)")
        << ", " << v.video->width << "x" << v.video->height << " with 52x2 curves, " << stops << " gestures: exact frame after "
        << fmt(stats(catchUp)) << ", p95 " << QString::number(p95, 'f', 1) << " ms; wrong number in pixels: " << wrongPixels
        << "; " << cacheLine(videoWidget->worker()) << "\n  each exact frame from its request to the GUI thread: "
        << fmt(stats(delivery)) << " (" << delivery.size() << " frames; " << standIns << " stand-ins shown meanwhile)\n";
    out.flush();
}

// Playback through the real Clock and widgets: frames shown against frames due, and whether the
// clock keeps real time.
void benchPlayback(const QString &video, const QString &liveLinkFace, double seconds)
{
    Session session;
    RecordingTrack v = readRecordingTrack(video);
    session.addTrack(v);
    RecordingTrack capture = readRecordingTrack(liveLinkFace);
    capture.role = TrackRole::GroundTruth;
    session.addTrack(capture);
    const int samples = int(v.video->duration() * 60);
    session.addTrack(blendShapes("model A", TrackRole::Prediction, samples, 60.0, 0.5));
    session.addTrack(blendShapes("model B", TrackRole::Prediction, samples, 60.0, 0.9));
    Window w(session);
    w.curves->setTimeRange(0.0, 10.0);
    session.clock()->setTime(0.0);
    spin(500);  // the first frame, and a head start for the cache as when a user presses play

    int ticks = 0, painted = 0, wrongPixels = 0;
    QSet<int> framesShown;
    QObject::connect(w.video->worker(), &VideoWorker::frameReady, w.video,
                     [&](const QImage &image, int index) {
                         framesShown.insert(index);
                         wrongPixels += readNumber(image) != index;
                     });
    QObject::connect(session.clock(), &Clock::timeChanged, [&] { ++ticks; });
    struct PaintCounter : QObject {
        int *count;
        bool eventFilter(QObject *, QEvent *e) override
        {
            *count += e->type() == QEvent::Paint;
            return false;
        }
    } counter;
    counter.count = &painted;
    w.video->installEventFilter(&counter);
    QElapsedTimer wall;
    wall.start();
    const double cpu0 = processCpuSeconds();
    const double startTime = session.clock()->time();
    session.clock()->play();
    double worstGap = 0;
    QElapsedTimer gap;
    gap.start();
    while (msSince(wall) < seconds * 1000) {
        QApplication::processEvents(QEventLoop::AllEvents, 5);
        worstGap = std::max(worstGap, msSince(gap));
        gap.restart();
    }
    const double clockAdvance = session.clock()->time() - startTime;
    const double elapsed = msSince(wall) / 1000.0;
    const double cpu = processCpuSeconds() - cpu0;
    session.clock()->pause();
    const int due = int(std::floor(clockAdvance * v.video->fps)) + 1;
    out << "playback " << v.video->width << "x" << v.video->height << " @ " << v.video->fps << " fps, Live Link Face track at "
        << capture.track->nominalRate() << " Hz + 2 predictions at 60 Hz (52 plots), " << seconds << " s:\n"
        << "  clock advanced " << clockAdvance << " s in " << elapsed << " s of wall time (" << ticks / elapsed
        << " ticks/s); video frames due " << due << ", shown " << framesShown.size() << ", dropped "
        << std::max(0, due - int(framesShown.size())) << "; wrong number in pixels: " << wrongPixels << "; video panel paints "
        << painted << "; longest event-loop stall " << QString::number(worstGap, 'f', 1) << " ms; " << cacheLine(w.video->worker())
        << "\n  CPU (all threads) " << QString::number(cpu, 'f', 2) << " s = " << QString::number(cpu / elapsed, 'f', 2)
        << " of the 2 cores' 2.0 per second; " << QString::number(1000 * cpu / std::max<qsizetype>(1, framesShown.size()), 'f', 1)
        << " ms per frame shown, so an idle machine could show " << QString::number(2000 / (1000 * cpu / std::max<qsizetype>(1, framesShown.size())), 'f', 0)
        << " frames/s\n";
    out.flush();
}

}  // namespace

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    const QStringList args = app.arguments();
    const bool quick = args.contains(QStringLiteral("--quick"));
    const int onlyAt = int(args.indexOf(QStringLiteral("--only")));
    const QString only = onlyAt > 0 && onlyAt + 1 < args.size() ? args[onlyAt + 1] : QString();
    const auto wanted = [&](const char *part) { return only.isEmpty() || only == QLatin1String(part); };
    out << "platform " << QGuiApplication::platformName() << ", " << QThread::idealThreadCount() << " threads\n";
    if (wanted("curves"))
        benchCurves(quick ? 5 : 20);
    out.flush();
    if (!wanted("scrub") && !wanted("playback"))
        return 0;

    // --videos DIR keeps the generated videos there (writing 1080p H.264 takes minutes here).
    QTemporaryDir temporary;
    const int videosAt = int(args.indexOf(QStringLiteral("--videos")));
    const QString videos = videosAt > 0 && videosAt + 1 < args.size() ? args[videosAt + 1] : temporary.path();
    const cv::Size hd(1920, 1080);
    const int stops = quick ? 6 : 20;
    // --content camera|noise: one of the two scrubbing videos only.
    const int contentAt = int(args.indexOf(QStringLiteral("--content")));
    const QString onlyContent = contentAt > 0 && contentAt + 1 < args.size() ? args[contentAt + 1] : QString();
    for (Content content : {Content::Camera, Content::Noise}) {
        if (!onlyContent.isEmpty() && onlyContent != (content == Content::Camera ? QLatin1String("camera") : QLatin1String("noise")))
            continue;
        const QString label = content == Content::Camera ? QStringLiteral("camera-like H.264") : QStringLiteral("full-frame noise H.264");
        if (!wanted("scrub"))
            break;
        const QString v = writeVideo(videos, content, quick ? 150 : 300, 30.0, hd);
        if (v.isEmpty()) {
            out << "scrub: this FFmpeg cannot write H.264 (avc1)\n";
            break;
        }
        for (bool warm : {false, true})
            benchScrub(v, label, stops, warm);
    }
    if (wanted("playback")) {
        const QString v60 = writeVideo(videos, Content::Camera, quick ? 300 : 600, 60.0, hd);
        const QString capture = QStringLiteral(AUBS_SOURCE_DIR "/tests/data/real/livelinkface/alex_rom_3.csv");
        if (!v60.isEmpty())
            benchPlayback(v60, capture, quick ? 4.0 : 8.0);
    }
    return 0;
}
