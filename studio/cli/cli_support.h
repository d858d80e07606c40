#pragma once
// What every `aubs` subcommand shares: registration, argument parsing with --help, the exit
// codes (0 success, 1 internal failure, 2 bad input or usage), JSON printing, --jobs and
// --shard K/N, and progress on stderr.
//
// A subcommand lives in its own cmd_<name>.cpp and registers itself with a static
// CommandRegistration, so adding one touches no other file.

#include <QCommandLineParser>
#include <QJsonDocument>
#include <QString>
#include <QStringList>
#include <functional>
#include <stdexcept>
#include <vector>

namespace aubs::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

// Thrown for wrong arguments; main prints "aubs <cmd>: <message>" and exits 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
    explicit UsageError(const QString &message) : std::runtime_error(message.toStdString()) {}
};

struct Command {
    QString name;
    QString summary;                              // one line for `aubs --help`, untranslated (see below)
    std::function<int(const QStringList &)> run;  // arguments after the subcommand name
    bool needsGui = false;                        // draws with Qt Gui (e.g. a PDF): main makes a QGuiApplication
};

const std::vector<Command> &commands();

// The summary is marked QT_TRANSLATE_NOOP("aubs::cli::Commands", "...") where it is registered;
// `aubs --help` shows its translation (tests/i18n checks that every command's is in the catalogues).
struct CommandRegistration {
    CommandRegistration(const char *name, const char *summary, std::function<int(const QStringList &)> run,
                        bool needsGui = false);
};

// Adds an option that may be given more than once (--pred, --set). Every other option that takes
// a value is single-valued: parseOrExit refuses it given twice instead of letting the last win.
void addRepeatableOption(QCommandLineParser &parser, const QCommandLineOption &option);

// Parses arguments (program name first) with --help handled: prints help and exits 0.
// Throws UsageError for unknown options and for a single-valued option given twice. The
// description is shown by --help.
void parseOrExit(QCommandLineParser &parser, const QString &command, const QString &description,
                 const QStringList &arguments);

// --jobs N (default: the machine's cores) and --shard K/N (1-based; default 1/1).
void addBatchOptions(QCommandLineParser &parser);
int jobsOption(const QCommandLineParser &parser);
struct Shard {
    int index = 1;  // 1-based
    int count = 1;
    // Whether the i-th item of a sorted list belongs to this shard (round robin).
    bool contains(qsizetype i) const { return i % count == index - 1; }
};
Shard shardOption(const QCommandLineParser &parser);

// The one parser of numbers on the command line: finite, inside its range, or a UsageError
// naming the option and the range ("--rate: expected a number in (0, 1000], got inf").
struct Range {
    double min;
    double max;
    bool minOpen = false;  // min itself excluded: (min, ...
    bool maxOpen = false;  // max itself excluded: ..., max)
    QString text() const;  // "(0, 1000]"
    bool contains(double v) const;
};
// The range of every frame or sample rate an option gives (Hz).
inline const Range kRateRange{0, 1000, true, false};
double number(const QString &text, const QString &option, const Range &range);
// A whole number in [min, max] (no fraction, no exponent overflow).
qint64 wholeNumber(const QString &text, const QString &option, qint64 min, qint64 max);
// The option's value parsed with number(), or fallback when it is not given. name without "--".
double numberOption(const QCommandLineParser &parser, const QString &name, const Range &range, double fallback);
qint64 wholeNumberOption(const QCommandLineParser &parser, const QString &name, qint64 min, qint64 max, qint64 fallback);

// Thrown when standard output cannot be written (a full disk, a closed pipe or descriptor):
// main prints "aubs <cmd>: standard output: cannot write: <reason>" and exits 1.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The one writer of standard output: every write is checked, and finishOutput() (main, after
// the command) flushes and checks again, so that a failed write never ends in exit 0.
void printText(const QString &text);  // stdout, as is
void printJson(const QJsonDocument &doc);
void printLine(const QString &line);  // stdout, with a newline
void printError(const QString &line); // stderr
// Flushes stdout; throws OutputError when anything written to it was lost.
void finishOutput();
// "\r[done/total] what" on stderr when stderr is a terminal, one line per 5% otherwise.
void reportProgress(qsizetype done, qsizetype total, const QString &what);

}  // namespace aubs::cli
