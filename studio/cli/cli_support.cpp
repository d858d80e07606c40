#include "cli_support.h"

#include "core/io/atomic_write.h"

#include <QSet>
#include <QThread>
#include <cerrno>
#include <cmath>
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

// One command runs per process, so the repeatable options of its one parser are process-wide.
QSet<QString> &repeatableOptions()
{
    static QSet<QString> names;
    return names;
}

int stdoutError = 0;  // the first errno of a failed write to stdout

void writeStdout(const QByteArray &bytes)
{
    if (stdoutError != 0)
        return;
    errno = 0;
    if (std::fwrite(bytes.constData(), 1, size_t(bytes.size()), stdout) != size_t(bytes.size()))
        stdoutError = errno != 0 ? errno : EIO;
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
    const QCommandLineOption force(QStringLiteral("force"),
                                   QStringLiteral("Replace output files that are read-only (their mode is kept); without it "
                                                  "they are refused."));
    parser.addOption(force);
    if (!parser.parse(arguments))
        throw UsageError(parser.errorText());
    QStringList seen;
    for (const QString &name : parser.optionNames()) {
        if (seen.contains(name))
            continue;
        seen << name;
        if (!repeatableOptions().contains(name) && parser.values(name).size() > 1)
            throw UsageError(QStringLiteral("--%1 is given %2 times (%3); it takes one value")
                                 .arg(name)
                                 .arg(parser.values(name).size())
                                 .arg(parser.values(name).join(QStringLiteral(", "))));
    }
    allowReplacingReadOnlyFiles(parser.isSet(force));
    if (parser.isSet(help)) {
        QString text = parser.helpText();
        // Qt names the binary; show the subcommand as users type it.
        text.replace(QStringLiteral("Usage: ") + arguments.value(0), QStringLiteral("Usage: aubs ") + command);
        printText(text);
        try {
            finishOutput();
        } catch (const OutputError &e) {
            printError(QStringLiteral("aubs %1: %2").arg(command, QString::fromUtf8(e.what())));
            std::exit(kExitFailure);
        }
        std::exit(kExitOk);
    }
}

void addRepeatableOption(QCommandLineParser &parser, const QCommandLineOption &option)
{
    parser.addOption(option);
    for (const QString &name : option.names())
        repeatableOptions().insert(name);
}

void addBatchOptions(QCommandLineParser &parser)
{
    parser.addOption({QStringLiteral("jobs"), QStringLiteral("Worker threads (default: all cores)."), QStringLiteral("N")});
    parser.addOption({QStringLiteral("shard"),
                      QStringLiteral("Process only shard K of N of the sorted inputs (1-based), e.g. for Slurm array jobs."),
                      QStringLiteral("K/N")});
}

int jobsOption(const QCommandLineParser &parser)
{
    if (!parser.isSet(QStringLiteral("jobs")))
        return std::max(1, QThread::idealThreadCount());
    return int(wholeNumber(parser.value(QStringLiteral("jobs")), QStringLiteral("--jobs"), 1, 1024));
}

Shard shardOption(const QCommandLineParser &parser)
{
    if (!parser.isSet(QStringLiteral("shard")))
        return {};
    const QString v = parser.value(QStringLiteral("shard"));
    const QStringList parts = v.split(QLatin1Char('/'));
    bool ok1 = false, ok2 = false;
    Shard s;
    if (parts.size() == 2) {
        s.index = parts[0].toInt(&ok1);
        s.count = parts[1].toInt(&ok2);
    }
    if (!ok1 || !ok2 || s.count < 1 || s.index < 1 || s.index > s.count || s.count > 100000)
        throw UsageError(QStringLiteral("--shard expects K/N with 1 <= K <= N <= 100000, got '%1'").arg(v));
    return s;
}

QString Range::text() const
{
    return QStringLiteral("%1%2, %3%4")
        .arg(minOpen ? QLatin1Char('(') : QLatin1Char('['))
        .arg(QString::number(min, 'g', 12), QString::number(max, 'g', 12))
        .arg(maxOpen ? QLatin1Char(')') : QLatin1Char(']'));
}

bool Range::contains(double v) const
{
    return (minOpen ? v > min : v >= min) && (maxOpen ? v < max : v <= max);
}

double number(const QString &text, const QString &option, const Range &range)
{
    bool ok = false;
    const double v = text.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v) || !range.contains(v))
        throw UsageError(QStringLiteral("%1: expected a number in %2, got %3").arg(option, range.text(), text));
    return v;
}

qint64 wholeNumber(const QString &text, const QString &option, qint64 min, qint64 max)
{
    bool ok = false;
    const qint64 v = text.trimmed().toLongLong(&ok);
    if (!ok || v < min || v > max)
        throw UsageError(QStringLiteral("%1: expected a whole number in [%2, %3], got %4").arg(option).arg(min).arg(max).arg(text));
    return v;
}

double numberOption(const QCommandLineParser &parser, const QString &name, const Range &range, double fallback)
{
    return parser.isSet(name) ? number(parser.value(name), QStringLiteral("--") + name, range) : fallback;
}

qint64 wholeNumberOption(const QCommandLineParser &parser, const QString &name, qint64 min, qint64 max, qint64 fallback)
{
    return parser.isSet(name) ? wholeNumber(parser.value(name), QStringLiteral("--") + name, min, max) : fallback;
}

void printText(const QString &text)
{
    writeStdout(text.toUtf8());
}

void printJson(const QJsonDocument &doc)
{
    writeStdout(doc.toJson(QJsonDocument::Indented));
}

void printLine(const QString &line)
{
    writeStdout((line + QLatin1Char('\n')).toUtf8());
}

void finishOutput()
{
    errno = 0;
    if (std::fflush(stdout) != 0 && stdoutError == 0)
        stdoutError = errno != 0 ? errno : EIO;
    if (stdoutError != 0)
        throw OutputError(QStringLiteral("standard output: cannot write: %1").arg(systemErrorText(stdoutError)).toStdString());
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
