#include "cli_support.h"
#include "slurm_environment.h"

#include <QCoreApplication>
#include <QThread>
#include <cstdio>
#include <unistd.h>

namespace aubs::cli {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::cli::Support)
};

std::vector<Command> &registry()
{
    static std::vector<Command> list;
    return list;
}

}  // namespace

const std::vector<Command> &commands()
{
    return registry();
}

CommandRegistration::CommandRegistration(const char *name, const char *summary,
                                         std::function<int(const QStringList &)> run, bool needsGui)
{
    registry().push_back({QString::fromUtf8(name), QString::fromUtf8(summary), std::move(run), needsGui});
}

void parseOrExit(QCommandLineParser &parser, const QString &command, const QString &description,
                 const QStringList &arguments)
{
    parser.setApplicationDescription(description);
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")},
                                  QStringLiteral("Show this help."));
    parser.addOption(help);
    if (!parser.parse(arguments))
        throw UsageError(parser.errorText());
    if (parser.isSet(help)) {
        QString text = parser.helpText();
        // Qt names the binary in its usage line (in the interface language); show the subcommand
        // as users type it.
        if (const qsizetype at = text.indexOf(arguments.value(0)); at >= 0)
            text.replace(at, arguments.value(0).size(), QStringLiteral("aubs ") + command);
        std::fputs(text.toUtf8().constData(), stdout);
        std::exit(kExitOk);
    }
}

void addBatchOptions(QCommandLineParser &parser)
{
    parser.addOption({QStringLiteral("jobs"),
                      QStringLiteral("Worker threads (default: SLURM_CPUS_PER_TASK inside a Slurm job, else all cores)."),
                      QStringLiteral("N")});
    parser.addOption({QStringLiteral("shard"),
                      QStringLiteral("Process only shard K of N of the sorted inputs (1-based). 'slurm' reads the shard "
                                     "from a Slurm array job (SLURM_ARRAY_TASK_ID, _MIN, _COUNT); 'slurm/N' takes "
                                     "SLURM_ARRAY_TASK_ID as the 0-based shard of N, for resubmitting some shards."),
                      QStringLiteral("K/N|slurm|slurm/N")});
}

int jobsOption(const QCommandLineParser &parser)
{
    if (!parser.isSet(QStringLiteral("jobs")))
        return slurmCpusPerTask().value_or(std::max(1, QThread::idealThreadCount()));
    bool ok = false;
    const int n = parser.value(QStringLiteral("jobs")).toInt(&ok);
    if (!ok || n < 1)
        throw UsageError(Text::tr("--jobs expects a whole number of at least 1, got '%1'")
                             .arg(parser.value(QStringLiteral("jobs"))));
    return n;
}

Shard shardOption(const QCommandLineParser &parser)
{
    if (!parser.isSet(QStringLiteral("shard")))
        return {};
    const QString v = parser.value(QStringLiteral("shard"));
    if (v == QLatin1String("slurm") || v.startsWith(QLatin1String("slurm/")))
        return slurmShard(v);
    const QStringList parts = v.split(QLatin1Char('/'));
    bool ok1 = false, ok2 = false;
    Shard s;
    if (parts.size() == 2) {
        s.index = parts[0].toInt(&ok1);
        s.count = parts[1].toInt(&ok2);
    }
    if (!ok1 || !ok2 || s.count < 1 || s.index < 1 || s.index > s.count)
        throw UsageError(Text::tr("--shard expects K/N with 1 <= K <= N, got '%1'").arg(v));
    return s;
}

double positiveDouble(const QString &text, const QString &option)
{
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || !(v > 0))
        throw UsageError(Text::tr("%1 expects a positive number, got '%2'").arg(option, text));
    return v;
}

void printJson(const QJsonDocument &doc)
{
    std::fputs(doc.toJson(QJsonDocument::Indented).constData(), stdout);
}

void printLine(const QString &line)
{
    std::fputs((line + QLatin1Char('\n')).toUtf8().constData(), stdout);
}

void printError(const QString &line)
{
    std::fputs((line + QLatin1Char('\n')).toUtf8().constData(), stderr);
}

void reportProgress(qsizetype done, qsizetype total, const QString &what)
{
    static const bool tty = isatty(fileno(stderr));
    if (tty) {
        std::fprintf(stderr, "\r[%lld/%lld] %s\x1b[K", qlonglong(done), qlonglong(total), what.toUtf8().constData());
        if (done == total)
            std::fputc('\n', stderr);
    } else if (total > 0) {
        const qsizetype step = std::max<qsizetype>(1, total / 20);
        if (done % step == 0 || done == total)
            std::fprintf(stderr, "[%lld/%lld] %s\n", qlonglong(done), qlonglong(total), what.toUtf8().constData());
    }
}

}  // namespace aubs::cli
