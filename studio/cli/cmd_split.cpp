// aubs split: the paper's train / validation / test split of a data set's keys (PyTorch's
// random_split, exactly), or a split by participant; the JSON `aubs train --split` reads.

#include "cli_support.h"

#include "core/io/file_error.h"
#include "core/train/split.h"

#include <QCoreApplication>
#include <stdexcept>

namespace {

using namespace aubs;

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::cli::split)
};

int run(const QStringList &args)
{
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("keys"),
                      Text::tr("A text file of recording keys, one per line (any order), or a data set's folder (its "
                         "recordings keyed <participant>!<volume>!<script> from the file names, as the dataset panel "
                         "keys them)."),
                      QStringLiteral("FILE_OR_DIR")});
    parser.addOption({QStringLiteral("seed"), Text::tr("Seed of torch.Generator().manual_seed (default 42, the paper's)."),
                      QStringLiteral("S"), QStringLiteral("42")});
    parser.addOption({QStringLiteral("fractions"), Text::tr("Train, validation and test fractions (default the paper's 0.7,0.1,0.2)."),
                      QStringLiteral("F,F,F"), QStringLiteral("0.7,0.1,0.2")});
    parser.addOption({QStringLiteral("by"),
                      Text::tr("recording (the paper's split of the sorted keys) or participant (the sorted participants are "
                         "split, each with all its recordings: no speaker in two parts)."),
                      QStringLiteral("unit"), QStringLiteral("recording")});
    parser.addOption({QStringLiteral("json"), Text::tr("Print {\"train\": [...], \"validation\": [...], \"test\": [...]}.")});
    cli::parseOrExit(parser, QStringLiteral("split"),
                     Text::tr("Splits recording keys into train, validation and test parts as the paper's code did:\n"
                        "the keys sorted, then PyTorch's random_split(keys, [0.7, 0.1, 0.2],\n"
                        "generator=torch.Generator().manual_seed(42)), reproduced exactly (3,750 keys give\n"
                        "2,625 / 375 / 750). Without --json prints one line per key: part, tab, key."),
                     args);
    if (!parser.isSet(QStringLiteral("keys")))
        throw cli::UsageError(Text::tr("--keys FILE_OR_DIR is required"));
    bool ok = false;
    train::SplitOptions options;
    options.seed = parser.value(QStringLiteral("seed")).toULongLong(&ok);
    if (!ok)
        throw cli::UsageError(Text::tr("--seed expects a non-negative integer, got '%1'").arg(parser.value(QStringLiteral("seed"))));
    try {
        options.fractions = train::parseFractions(parser.value(QStringLiteral("fractions")));
    } catch (const std::invalid_argument &e) {
        throw cli::UsageError(QStringLiteral("--fractions: ") + QString::fromUtf8(e.what()));
    }
    const QString by = parser.value(QStringLiteral("by"));
    if (by == QLatin1String("participant"))
        options.by = train::SplitBy::Participant;
    else if (by != QLatin1String("recording"))
        throw cli::UsageError(Text::tr("--by is recording or participant, got '%1'").arg(by));

    const QString keysPath = parser.value(QStringLiteral("keys"));
    QStringList unmatched;
    const QStringList keys = train::readKeys(keysPath, &unmatched);
    for (const QString &f : unmatched)
        cli::printError(Text::tr("aubs split: ignored (no recording key in its name): %1").arg(f));
    train::Split split;
    try {
        split = train::splitKeys(keys, options);
    } catch (const std::invalid_argument &e) {
        throw FileError(keysPath, QString::fromUtf8(e.what()));
    }
    if (parser.isSet(QStringLiteral("json"))) {
        cli::printJson(QJsonDocument(train::splitToJson(split)));
        return cli::kExitOk;
    }
    const std::pair<const char *, const QStringList *> parts[] = {
        {"train", &split.train}, {"validation", &split.validation}, {"test", &split.test}};
    for (const auto &[name, list] : parts)
        for (const QString &key : *list)
            cli::printLine(QLatin1String(name) + QLatin1Char('\t') + key);
    cli::printError(Text::tr("aubs split: %1 train, %2 validation, %3 test")
                        .arg(split.train.size()).arg(split.validation.size()).arg(split.test.size()));
    return cli::kExitOk;
}

aubs::cli::CommandRegistration reg("split", QT_TRANSLATE_NOOP("aubs::cli::Commands", "the paper's train/validation/test split of a data set (PyTorch's, exactly)"), &run);

}  // namespace
