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
#include <cstring>
#include <memory>

using namespace aubs::cli;

namespace {

struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::cli::Main)
};

void printUsage()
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
    std::fputs(text.toUtf8().constData(), stdout);
}

}  // namespace

int main(int argc, char **argv)
{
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
        printUsage();
        return args.size() < 2 ? kExitBadInput : kExitOk;
    }
    if (args[1] == QLatin1String("--version")) {
        printLine(QStringLiteral("aubs " AUBS_VERSION));
        return kExitOk;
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
        return it->run(sub);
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
