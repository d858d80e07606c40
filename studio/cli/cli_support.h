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

// Parses arguments (program name first) with --help handled: prints help and exits 0.
// Throws UsageError for unknown options. The description is shown by --help.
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

// A positive double or throws UsageError naming the option.
double positiveDouble(const QString &text, const QString &option);

void printJson(const QJsonDocument &doc);
void printLine(const QString &line);       // stdout
void printError(const QString &line);      // stderr
// "\r[done/total] what" on stderr when stderr is a terminal, one line per 5% otherwise.
void reportProgress(qsizetype done, qsizetype total, const QString &what);

}  // namespace aubs::cli
