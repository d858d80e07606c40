#include "core/train/split.h"

#include "core/io/file_error.h"
#include "core/metrics/pairing.h"
#include "core/train/json_file.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace aubs::train {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::train::Split)
};

[[noreturn]] void invalid(const QString &message)
{
    throw std::invalid_argument(message.toStdString());
}

const char *const kPartNames[] = {"train", "validation", "test"};

QStringList *part(Split &s, int i)
{
    return i == 0 ? &s.train : i == 1 ? &s.validation : &s.test;
}

}  // namespace

std::vector<qint64> randomSplitLengths(qint64 n, const std::vector<double> &fractions)
{
    if (n < 0 || n > kMaxSplitKeys)
        invalid(Text::tr("%1 items: at most %2 can be split").arg(n).arg(kMaxSplitKeys));
    if (fractions.empty())
        invalid(Text::tr("no fractions given"));
    // Python's sum(): left to right from 0 (Debian 12's Python 3.11; 3.12 compensates, which
    // changes nothing for fractions written with a few decimals).
    double sum = 0;
    for (double f : fractions)
        sum += f;
    // random_split: math.isclose(sum(lengths), 1) and sum(lengths) <= 1, else they are lengths.
    if (!(std::abs(sum - 1.0) <= 1e-9 * std::max(std::abs(sum), 1.0)) || sum > 1.0)
        invalid(Text::tr("the fractions sum to %1; they must sum to 1 (and not exceed it)").arg(sum, 0, 'g', 17));
    std::vector<qint64> lengths;
    for (size_t i = 0; i < fractions.size(); ++i) {
        if (!(fractions[i] >= 0 && fractions[i] <= 1))
            invalid(Text::tr("fraction %1 (%2) is not between 0 and 1").arg(i + 1).arg(fractions[i]));
        lengths.push_back(qint64(std::floor(double(n) * fractions[i])));
    }
    qint64 assigned = 0;
    for (qint64 l : lengths)
        assigned += l;
    for (qint64 i = 0; i < n - assigned; ++i)
        ++lengths[size_t(i) % lengths.size()];
    return lengths;
}

std::vector<double> parseFractions(const QString &text)
{
    std::vector<double> fractions;
    for (const QString &part : text.split(QLatin1Char(','))) {
        bool ok = false;
        fractions.push_back(part.trimmed().toDouble(&ok));
        if (!ok)
            invalid(Text::tr("expected three numbers separated by commas (e.g. 0.7,0.1,0.2), got '%1'").arg(text));
    }
    if (fractions.size() != 3)
        invalid(Text::tr("three fractions are needed (train, validation, test), got %1").arg(fractions.size()));
    randomSplitLengths(0, fractions);  // the fraction rules alone
    return fractions;
}

std::vector<qint64> torchRandperm(qint64 n, quint64 seed)
{
    if (n < 0 || n > kMaxSplitKeys)
        invalid(Text::tr("randperm of %1 items: at most %2").arg(n).arg(kMaxSplitKeys));
    // PyTorch's CPU generator is mt19937 with init_genrand(seed) on the seed's low 32 bits, the
    // same engine and seeding as std::mt19937; random() is its next 32-bit output.
    std::mt19937 engine(std::uint32_t(seed & 0xffffffffu));
    std::vector<qint64> r(static_cast<size_t>(n));
    for (qint64 i = 0; i < n; ++i)
        r[size_t(i)] = i;
    for (qint64 i = 0; i + 1 < n; ++i) {
        const qint64 z = qint64(engine() % std::uint32_t(n - i));
        std::swap(r[size_t(i)], r[size_t(i + z)]);
    }
    return r;
}

std::vector<std::vector<qint64>> randomSplitIndices(qint64 n, const std::vector<double> &fractions, quint64 seed)
{
    const std::vector<qint64> lengths = randomSplitLengths(n, fractions);
    const std::vector<qint64> perm = torchRandperm(n, seed);
    std::vector<std::vector<qint64>> parts;
    auto at = perm.begin();
    for (qint64 l : lengths) {
        parts.emplace_back(at, at + l);
        at += l;
    }
    return parts;
}

QString participantOf(const QString &key)
{
    const qsizetype bang = key.indexOf(QLatin1Char('!'));
    return bang <= 0 ? QString() : key.left(bang);
}

Split splitKeys(QStringList keys, const SplitOptions &options)
{
    if (options.fractions.size() != 3)
        invalid(Text::tr("three fractions are needed (train, validation, test), got %1").arg(options.fractions.size()));
    keys.sort();
    for (qsizetype i = 1; i < keys.size(); ++i)
        if (keys[i] == keys[i - 1])
            invalid(Text::tr("key %1 is given twice").arg(keys[i]));

    // The units random_split permutes: the keys themselves, or the participants.
    QStringList units = keys;
    QHash<QString, QStringList> keysOf;
    if (options.by == SplitBy::Participant) {
        units.clear();
        for (const QString &k : keys) {
            const QString p = participantOf(k);
            if (p.isEmpty())
                invalid(Text::tr("key %1 names no participant (expected <participant>!<volume>!<script>)").arg(k));
            if (!keysOf.contains(p))
                units << p;  // sorted, since the keys are
            keysOf[p] << k;
        }
    }
    const auto parts = randomSplitIndices(units.size(), options.fractions, options.seed);
    Split split;
    for (int i = 0; i < 3; ++i) {
        for (qint64 index : parts[size_t(i)]) {
            const QString &unit = units[qsizetype(index)];
            *part(split, i) << (options.by == SplitBy::Participant ? keysOf.value(unit) : QStringList{unit});
        }
        if (part(split, i)->isEmpty())
            invalid(Text::tr("the %1 part is empty (%2 %3 split %4 / %5 / %6)")
                        .arg(QLatin1String(kPartNames[i]))
                        .arg(units.size())
                        .arg(options.by == SplitBy::Participant ? Text::tr("participants") : Text::tr("recordings"))
                        .arg(parts[0].size())
                        .arg(parts[1].size())
                        .arg(parts[2].size()));
    }
    return split;
}

QJsonObject splitToJson(const Split &split)
{
    QJsonObject o;
    Split copy = split;
    for (int i = 0; i < 3; ++i)
        o.insert(QLatin1String(kPartNames[i]), QJsonArray::fromStringList(*part(copy, i)));
    return o;
}

namespace {

Split splitFromDocument(const QJsonDocument &doc, const QString &path)
{
    if (!doc.isObject())
        throw FileError(path, Text::tr("expected an object {\"train\": [keys], \"validation\": [keys], \"test\": [keys]}"));
    const QJsonObject root = doc.object();
    Split split;
    QHash<QString, int> partOf;
    for (int i = 0; i < 3; ++i) {
        const QString name = QLatin1String(kPartNames[i]);
        const QJsonValue v = root.value(name);
        if (!v.isArray())
            throw FileError(path, Text::tr("\"%1\" must be an array of recording keys").arg(name));
        const QJsonArray a = v.toArray();
        for (qsizetype j = 0; j < a.size(); ++j) {
            if (!a[j].isString() || a[j].toString().isEmpty())
                throw FileError(path, Text::tr("\"%1\"[%2] is not a recording key (a non-empty string)").arg(name).arg(j));
            const QString key = a[j].toString();
            if (const auto it = partOf.constFind(key); it != partOf.constEnd())
                throw FileError(path, *it == i ? Text::tr("key %1 is given twice in \"%2\"").arg(key, name)
                                               : Text::tr("key %1 is in both \"%2\" and \"%3\"")
                                                     .arg(key, QLatin1String(kPartNames[*it]), name));
            partOf.insert(key, i);
            *part(split, i) << key;
        }
        if (part(split, i)->isEmpty())
            throw FileError(path, Text::tr("\"%1\" is empty: training needs recordings in every part").arg(name));
    }
    return split;
}

}  // namespace

Split splitFromJson(const QByteArray &json, const QString &path)
{
    return splitFromDocument(parseJson(json, path), path);
}

Split readSplitFile(const QString &path)
{
    constexpr qint64 kMaxSplitFileBytes = 256 << 20;  // 10 million keys of 25 characters
    return splitFromDocument(readJsonFile(path, kMaxSplitFileBytes), path);
}

QStringList readKeys(const QString &fileOrDir, QStringList *unmatched)
{
    const QFileInfo info(fileOrDir);
    if (!info.exists())
        throw FileError(fileOrDir, Text::tr("no such file or folder"));
    QStringList keys;
    if (info.isDir()) {
        const KeyPattern pattern = KeyPattern::paper();
        QSet<QString> seen;
        for (const QString &file : metrics::trackFilesUnder(fileOrDir)) {
            const auto key = pattern.match(file);
            if (!key) {
                if (unmatched)
                    *unmatched << file;
                continue;
            }
            if (!seen.contains(key->text)) {
                seen.insert(key->text);
                keys << key->text;
            }
        }
        if (keys.size() > kMaxSplitKeys)
            throw FileError(fileOrDir, Text::tr("more than %1 recordings").arg(kMaxSplitKeys));
    } else {
        QFile f(fileOrDir);
        if (!f.open(QIODevice::ReadOnly))
            throw FileError(fileOrDir, Text::tr("cannot open: %1").arg(f.errorString()));
        constexpr qint64 kMaxKeyFileBytes = 256 << 20;
        if (f.size() > kMaxKeyFileBytes)
            throw FileError(fileOrDir, Text::tr("a key list of %1 bytes is too large").arg(f.size()));
        QHash<QString, qint64> lineOf;
        qint64 line = 0;
        for (const QByteArray &raw : f.readAll().split('\n')) {
            ++line;
            const QString key = QString::fromUtf8(raw).trimmed();
            if (key.isEmpty())
                continue;
            if (const auto it = lineOf.constFind(key); it != lineOf.constEnd())
                throw FileError(fileOrDir, Text::tr("key %1 is given twice (first on line %2)").arg(key).arg(*it), line);
            lineOf.insert(key, line);
            keys << key;
        }
    }
    if (keys.isEmpty())
        throw FileError(fileOrDir, info.isDir() ? Text::tr("no recording in this folder has a key <participant>!<volume>!<script>")
                                                : Text::tr("no key in this file (expected one per line)"));
    return keys;
}

}  // namespace aubs::train
