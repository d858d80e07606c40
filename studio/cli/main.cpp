// aubs: the command line of aubs-studio. Each subcommand is a cmd_<name>.cpp over core.

#include "cli_support.h"
#include "core/i18n/translators.h"
#include "core/io/file_error.h"

#include <QCoreApplication>
#ifdef AUBS_HAVE_PDF
#include <QGuiApplication>
#endif
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <opencv2/core/utils/logger.hpp>
#include <unistd.h>

using namespace aubs::cli;

namespace {

struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::cli::Main)
};

QString usageText()
{
    std::vector<Command> list = commands();
    std::sort(list.begin(), list.end(), [](const Command &a, const Command &b) { return a.name < b.name; });
    QString text = Text::tr("Usage: aubs <command> [options]\n\n"
                            "aubs-studio's command line: inspect, convert, align and measure facial\n"
                            "action-unit and ARKit blend-shape data.\n\nCommands:\n");
    qsizetype width = 0;  // the longest name, so that every summary starts in one column
    for (const Command &c : list)
        width = std::max(width, c.name.size());
    for (const Command &c : list)
        text += QStringLiteral("  %1  %2\n")
                    .arg(c.name, -int(width))
                    .arg(QCoreApplication::translate("aubs::cli::Commands", c.summary.toUtf8().constData()));
    text += Text::tr("\n`aubs <command> --help` describes each command.\n"
                     "Exit codes: 0 success, 1 internal failure, 2 bad input or usage.\n");
    return text;
}

// Bare `aubs` is a mistake: its usage goes to stderr beside the exit code 2; --help asks for it.
void printUsage()
{
    printError(usageText().trimmed());
}

// What the command returned, unless its standard output was lost (a full disk, a closed pipe).
int finished(int code, const QString &who)
{
    try {
        finishOutput();
    } catch (const OutputError &e) {
        printError(QStringLiteral("%1: %2").arg(who, QString::fromUtf8(e.what())));
        return kExitFailure;
    }
    return code;
}

// Only the tool's own one-line reason reaches the user: OpenCV, its FFmpeg and GStreamer
// backends and Qt print warnings of their own ("raised OpenCV exception", "XDG_RUNTIME_DIR not
// set") that say nothing a user can act on. OpenCV reads its variables when it first logs, so
// they are set before anything else runs; a variable the user set is kept (for debugging).
void silenceLibraries()
{
    setenv("OPENCV_LOG_LEVEL", "SILENT", 0);
    setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);  // AV_LOG_QUIET
    setenv("OPENCV_VIDEOIO_DEBUG", "0", 0);
    setenv("GST_DEBUG", "0", 0);
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    qInstallMessageHandler([](QtMsgType type, const QMessageLogContext &, const QString &message) {
        if (type == QtFatalMsg) {
            std::fprintf(stderr, "aubs: %s\n", message.toLocal8Bit().constData());
            std::abort();
        }
    });
}

// A descriptor 0, 1 or 2 that the caller closed (`aubs inspect X >&-`) would be handed to the
// next file opened, so that "standard output" would land in an output file. /dev/null opened
// read-only takes its place: writes to it fail (EBADF) and are reported as a failed stdout.
void reserveStandardDescriptors()
{
    for (int fd = 0; fd <= 2; ++fd)
        if (fcntl(fd, F_GETFD) < 0 && errno == EBADF) {
            const int opened = open("/dev/null", O_RDONLY);
            if (opened >= 0 && opened != fd) {
                dup2(opened, fd);
                close(opened);
            }
        }
}

}  // namespace

int main(int argc, char **argv)
{
    reserveStandardDescriptors();
    silenceLibraries();
    // A command that draws (a report's PDF) gets a QGuiApplication on the offscreen platform unless
    // one is chosen, so it runs headless; every other command stays on QCoreApplication.
    const bool gui = argc > 1 && std::any_of(commands().begin(), commands().end(), [&](const Command &c) {
                         return c.needsGui && c.name == QLatin1String(argv[1]);
                     });
    if (gui && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
#ifdef AUBS_HAVE_PDF
    const std::unique_ptr<QCoreApplication> app =
        gui ? std::make_unique<QGuiApplication>(argc, argv) : std::make_unique<QCoreApplication>(argc, argv);
#else
    const auto app = std::make_unique<QCoreApplication>(argc, argv);  // built without Qt Gui: nothing draws
#endif
    QCoreApplication::setApplicationName(QStringLiteral("aubs"));
    QCoreApplication::setApplicationVersion(QStringLiteral(AUBS_VERSION));
    // Messages follow the locale (LANG=ja_JP.UTF-8: Japanese); the data written never changes.
    aubs::installTranslators(*app, aubs::systemLanguage());
    const QStringList args = QCoreApplication::arguments();
    if (args.size() < 2 || args[1] == QLatin1String("--help") || args[1] == QLatin1String("-h") ||
        args[1] == QLatin1String("help")) {
        if (args.size() < 2) {
            printUsage();
            return kExitBadInput;
        }
        printText(usageText());
        return finished(kExitOk, QStringLiteral("aubs"));
    }
    if (args[1] == QLatin1String("--version")) {
        printLine(QStringLiteral("aubs " AUBS_VERSION));
        return finished(kExitOk, QStringLiteral("aubs"));
    }
    const QString name = args[1];
    const auto &list = commands();
    const auto it = std::find_if(list.begin(), list.end(), [&](const Command &c) { return c.name == name; });
    if (it == list.end()) {
        printError(Text::tr("aubs: unknown command '%1' (see aubs --help)").arg(name));
        return kExitBadInput;
    }
    // The subcommand sees "aubs <name>" as its program name, then its own arguments.
    QStringList sub = args.mid(2);
    sub.prepend(args[0]);
    try {
        return finished(it->run(sub), QStringLiteral("aubs ") + name);
    } catch (const UsageError &e) {
        printError(QStringLiteral("aubs %1: %2").arg(name, QString::fromUtf8(e.what())));
    } catch (const aubs::FileError &e) {
        printError(QStringLiteral("aubs %1: %2").arg(name, e.toString()));
    } catch (const std::exception &e) {
        printError(QStringLiteral("aubs %1: %2").arg(name, QString::fromUtf8(e.what())));
        return kExitFailure;
    }
    return kExitBadInput;
}
