// aubs live: Live Link Face's network stream from the command line. `send` replays a raw
// capture to a receiver at its original pace; `record` receives for a while and writes the
// take folder (docs/live.md).

#include "cli_support.h"

#include "core/io/file_bytes.h"
#include "core/io/file_error.h"
#include "core/live/capture_sender.h"
#include "core/live/host_clock.h"
#include "core/live/livelink_receiver.h"
#include "core/live/take_project.h"
#include "core/live/take_recorder.h"
#include "core/live/webcam_recorder.h"

#include <QCoreApplication>
#include <QDir>
#include <QEventLoop>
#include <QTimer>

namespace {

using namespace aubs;
using namespace aubs::live;

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::cli::live)
};

constexpr double kMaxDurationS = 24 * 3600.0;
constexpr qint64 kMaxCaptureBytes = qint64(1) << 30;  // ~3.4 million packets, ~15 h at 60 fps
constexpr double kSilentAfterS = 2.0;                 // a phone silent this long is reported

quint16 portNumber(const QString &text, const QString &option)
{
    bool ok = false;
    const uint v = text.toUInt(&ok);
    if (!ok || v > 65535)
        throw cli::UsageError(Text::tr("%1 expects a port number from 0 to 65535, got '%2'").arg(option, text));
    return quint16(v);
}

QHostAddress hostAddress(const QString &text, const QString &option)
{
    QHostAddress a;
    if (text == QLatin1String("localhost"))
        return QHostAddress(QHostAddress::LocalHost);
    if (!a.setAddress(text))
        throw cli::UsageError(Text::tr("%1 expects an IPv4 or IPv6 address, got '%2'").arg(option, text));
    return a;
}

// HOST:PORT, [IPV6]:PORT.
std::pair<QHostAddress, quint16> hostAndPort(const QString &text)
{
    const qsizetype colon = text.lastIndexOf(QLatin1Char(':'));
    if (colon <= 0)
        throw cli::UsageError(Text::tr("--to expects HOST:PORT, got '%1'").arg(text));
    QString host = text.left(colon);
    if (host.startsWith(QLatin1Char('[')) && host.endsWith(QLatin1Char(']')))
        host = host.mid(1, host.size() - 2);
    return {hostAddress(host, QStringLiteral("--to")), portNumber(text.mid(colon + 1), QStringLiteral("--to"))};
}

int send(const QStringList &args)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("capture"), Text::tr("Raw capture (datagrams back to back, as nc -ul writes them)."),
                                 QStringLiteral("CAPTURE"));
    parser.addOption({QStringLiteral("to"), Text::tr("Receiver to send to (default 127.0.0.1:11111)."), QStringLiteral("host:port"),
                      QStringLiteral("127.0.0.1:11111")});
    cli::parseOrExit(parser, QStringLiteral("live send"),
                     Text::tr("Sends a raw Live Link Face capture to a receiver (the studio, aubs live record, Unreal)\n"
                        "at its original pace: each packet at its phone frame time, in the file's order."),
                     args);
    const QStringList pos = parser.positionalArguments();
    if (pos.size() != 1)
        throw cli::UsageError(Text::tr("expected one CAPTURE (see --help)"));
    const auto [address, port] = hostAndPort(parser.value(QStringLiteral("to")));
    if (port == 0)
        throw cli::UsageError(Text::tr("--to needs a port other than 0"));
    QByteArray bytes = readFileBytes(pos[0], kMaxCaptureBytes);
    RawCapture capture = splitRawCapture(bytes, pos[0]);
    const std::vector<qint64> due = replaySchedule(capture);
    cli::printError(Text::tr("aubs live send: %1 packets of %2 subject(s), %3 s, to %4 port %5")
                        .arg(capture.packets.size())
                        .arg(capture.subjects.size())
                        .arg(double(due.back()) / 1e9, 0, 'f', 3)
                        .arg(address.toString())
                        .arg(port));
    CaptureSender sender(std::move(bytes), std::move(capture));
    QEventLoop loop;
    QString failure;
    QObject::connect(&sender, &CaptureSender::finished, &loop, &QEventLoop::quit);
    QObject::connect(&sender, &CaptureSender::failed, &loop, [&](const QString &reason) {
        failure = reason;
        loop.quit();
    });
    QTimer progress;
    QObject::connect(&progress, &QTimer::timeout, [&] { cli::reportProgress(sender.sent(), sender.total(), Text::tr("packets sent")); });
    progress.start(500);
    sender.start(address, port);
    if (sender.sent() < sender.total() && failure.isEmpty())
        loop.exec();
    if (!failure.isEmpty()) {
        cli::printError(QStringLiteral("aubs live send: %1").arg(failure));
        return cli::kExitFailure;
    }
    cli::printError(Text::tr("aubs live send: %1 packets sent; the latest left %2 ms after its time")
                        .arg(sender.sent())
                        .arg(double(sender.maxLatenessNs()) / 1e6, 0, 'f', 2));
    return cli::kExitOk;
}

void printSummary(const Receiver &receiver, const TakeRecorder &recorder)
{
    for (const Subject &s : receiver.subjects())
        cli::printLine(Text::tr("subject %1 (%2) from %3: %4 packets (%5 header-only), %6 frames, %7 lost, %8 repeated, %9 out of order")
                           .arg(s.name, s.deviceId, s.from.toString())
                           .arg(s.packets)
                           .arg(s.headerOnly)
                           .arg(s.sequence.unique())
                           .arg(s.sequence.lost())
                           .arg(s.sequence.repeats())
                           .arg(s.sequence.reordered()));
    QStringList refused;
    for (int e = 1; e < kPacketErrorCount; ++e)
        if (receiver.refused(PacketError(e)))
            refused << QStringLiteral("%1 %2").arg(receiver.refused(PacketError(e))).arg(packetErrorName(PacketError(e)));
    cli::printLine(Text::tr("datagrams: %1 received, %2 refused%3").arg(receiver.datagrams()).arg(receiver.refused())
                       .arg(refused.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(refused.join(QLatin1String(", ")))));
    if (!receiver.lastRefusal().isEmpty())
        cli::printLine(Text::tr("last refused: %1").arg(receiver.lastRefusal()));
    for (const QString &d : recorder.subjectDirs())
        cli::printLine(Text::tr("take written: %1").arg(QDir::toNativeSeparators(d)));
}

int record(const QStringList &args)
{
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("address"), Text::tr("Address to listen on (default: every IPv4 and IPv6 address)."),
                      QStringLiteral("address")});
    parser.addOption({QStringLiteral("port"), Text::tr("UDP port to listen on (default 11111, Live Link Face's; 0: any free port)."),
                      QStringLiteral("port"), QString::number(kDefaultPort)});
    parser.addOption({QStringLiteral("duration"), Text::tr("Seconds to record (at most 86400)."), QStringLiteral("s")});
    parser.addOption({QStringLiteral("out"), Text::tr("Take folder to create (one folder per phone inside)."), QStringLiteral("dir")});
    parser.addOption({QStringLiteral("slate"), Text::tr("Slate name of the take (default aubs)."), QStringLiteral("name"), QStringLiteral("aubs")});
    parser.addOption({QStringLiteral("camera"), Text::tr("Also record this camera (a V4L2 device such as /dev/video0, or a video file as a stand-in)."),
                      QStringLiteral("source")});
    cli::parseOrExit(parser, QStringLiteral("live record"),
                     Text::tr("Receives Live Link Face's stream for a while and writes what arrives as a take folder in\n"
                        "the app's layout (CSV, frame_log.csv with the host clock, take.json) per phone."),
                     args);
    if (!parser.isSet(QStringLiteral("duration")) || !parser.isSet(QStringLiteral("out")))
        throw cli::UsageError(Text::tr("expected --duration and --out (see --help)"));
    const double duration = cli::number(parser.value(QStringLiteral("duration")), QStringLiteral("--duration"), {0, 86400, true, false});
    if (duration > kMaxDurationS)
        throw cli::UsageError(Text::tr("--duration is at most %1 s, got %2").arg(kMaxDurationS).arg(duration));
    const quint16 port = portNumber(parser.value(QStringLiteral("port")), QStringLiteral("--port"));
    const QHostAddress address = parser.isSet(QStringLiteral("address")) ? hostAddress(parser.value(QStringLiteral("address")), QStringLiteral("--address"))
                                                                         : QHostAddress(QHostAddress::Any);
    const QString out = parser.value(QStringLiteral("out"));

    Receiver receiver;
    QString error;
    if (!receiver.listen(address, port, &error))
        throw FileError(QStringLiteral("%1:%2").arg(address.toString()).arg(port), error);
    TakeRecorder recorder(&receiver);
    QObject::connect(&recorder, &TakeRecorder::message, [](const QString &m) { cli::printError(QStringLiteral("aubs live record: %1").arg(m)); });
    QObject::connect(&receiver, &Receiver::subjectAdded, [&](int s) {
        cli::printError(Text::tr("aubs live record: subject %1 from %2").arg(receiver.subjects()[size_t(s)].name, receiver.subjects()[size_t(s)].from.toString()));
    });
    recorder.start(out, parser.value(QStringLiteral("slate")));
    std::unique_ptr<WebcamRecorder> camera;
    if (parser.isSet(QStringLiteral("camera"))) {
        try {
            camera = std::make_unique<WebcamRecorder>(parser.value(QStringLiteral("camera")), QDir(out).filePath(QStringLiteral("camera")));
        } catch (const FileError &) {
            QDir().rmdir(out);  // created just now and still empty
            throw;
        }
        camera->start();
    }
    cli::printError(Text::tr("aubs live record: listening on %1 port %2 for %3 s").arg(address.toString()).arg(receiver.port()).arg(duration));

    // A phone that stops sending is reported once per silence.
    std::vector<bool> silent;
    QTimer watch;
    QObject::connect(&watch, &QTimer::timeout, [&] {
        const auto &subjects = receiver.subjects();
        silent.resize(subjects.size(), false);
        for (size_t i = 0; i < subjects.size(); ++i) {
            const bool now = double(hostClockNs() - subjects[i].lastArrivalNs) / 1e9 > kSilentAfterS;
            if (now && !silent[i])
                cli::printError(Text::tr("aubs live record: subject %1 has sent nothing for %2 s").arg(subjects[i].name).arg(kSilentAfterS));
            silent[i] = now;
        }
    });
    watch.start(500);
    QEventLoop loop;
    QTimer::singleShot(int(duration * 1000), &loop, &QEventLoop::quit);
    loop.exec();
    receiver.readPending();
    receiver.close();
    QStringList problems = recorder.stop();
    QString video, stamps;
    if (camera) {
        if (const QString m = camera->stop(); !m.isEmpty())
            cli::printError(QStringLiteral("aubs live record: %1").arg(m));
        cli::printLine(Text::tr("camera: %1 frames").arg(camera->frames()));
        if (camera->frames() > 0) {
            video = camera->videoPath();
            stamps = camera->timestampsPath();
        }
    }
    printSummary(receiver, recorder);
    if (recorder.subjectDirs().isEmpty()) {
        QDir().rmdir(out);  // only if empty (the camera's video, if any, is kept)
        throw FileError(QStringLiteral("%1:%2").arg(address.toString()).arg(receiver.port()),
                        video.isEmpty() ? Text::tr("no Live Link Face sample arrived in %1 s: nothing recorded").arg(duration)
                                        : Text::tr("no Live Link Face sample arrived in %1 s: only the camera's video was recorded (%2)")
                                              .arg(duration)
                                              .arg(QDir::toNativeSeparators(video)));
    }
    QString project;
    (void)writeTakeProject(out, recorder.subjectDirs(), video, stamps, &project);
    cli::printLine(Text::tr("project: %1").arg(QDir::toNativeSeparators(project)));
    return problems.isEmpty() ? cli::kExitOk : cli::kExitFailure;
}

int run(const QStringList &args)
{
    const QString sub = args.size() > 1 ? args[1] : QString();
    const QStringList rest = QStringList{args[0] + QStringLiteral(" ") + sub} + args.mid(2);
    if (sub == QLatin1String("send"))
        return send(rest);
    if (sub == QLatin1String("record"))
        return record(rest);
    if (sub == QLatin1String("--help") || sub == QLatin1String("-h")) {
        cli::printLine(Text::tr("aubs live send CAPTURE --to HOST:PORT      replay a raw capture at its pace\n"
                          "aubs live record --port P --duration S --out DIR   record a take from the stream"));
        return cli::kExitOk;
    }
    throw cli::UsageError(Text::tr("expected 'send' or 'record' (see aubs live --help), got '%1'").arg(sub));
}

aubs::cli::CommandRegistration reg("live", QT_TRANSLATE_NOOP("aubs::cli::Commands", "Live Link Face stream: replay a capture, record a take"), &run);

}  // namespace
