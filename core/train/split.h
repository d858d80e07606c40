#pragma once
// The paper's train / validation / test split, exactly as PyTorch made it, and a split by
// participant beside it (no speaker in two parts, which the paper's split does not guarantee).
//
// The paper's code ordered its recordings by key (participant!volume!script, sorted) and called
// torch.utils.data.random_split(data, [0.7, 0.1, 0.2], generator=torch.Generator().manual_seed(42)).
// That is: counts floor(n x fraction), the remainder handed out one at a time round robin from the
// first part; then torch.randperm(n, generator) on the CPU (std::mt19937 seeded with the seed's
// low 32 bits; for i in 0..n-2 swap r[i] with r[i + next32() % (n - i)]); the first count[0]
// indices are the first part, and so on. tools/train/make_split_fixtures.py checks that this is
// what PyTorch does for every n up to 300 and writes PyTorch's own splits as test fixtures.

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <vector>

namespace aubs::train {

// The paper's fractions and seed.
inline const std::vector<double> kPaperFractions{0.7, 0.1, 0.2};
constexpr quint64 kPaperSeed = 42;
// More keys than any data set holds (the paper has 3,780): bounds what a key list can allocate.
constexpr qint64 kMaxSplitKeys = 10'000'000;

// random_split's part sizes for n items. Fractions must each be in [0, 1] and sum to 1 as
// Python's math.isclose(sum, 1) and sum <= 1 decide (else PyTorch reads them as lengths and
// fails). Throws std::invalid_argument saying which rule was broken.
std::vector<qint64> randomSplitLengths(qint64 n, const std::vector<double> &fractions);

// torch.randperm(n, generator=torch.Generator().manual_seed(seed)).tolist() on the CPU.
std::vector<qint64> torchRandperm(qint64 n, quint64 seed);

// random_split(range(n), fractions, generator=Generator().manual_seed(seed)): the indices of
// each part.
std::vector<std::vector<qint64>> randomSplitIndices(qint64 n, const std::vector<double> &fractions, quint64 seed);

// "0.7,0.1,0.2" as three fractions obeying randomSplitLengths' rules. Throws
// std::invalid_argument saying what is wrong.
std::vector<double> parseFractions(const QString &text);

struct Split {
    QStringList train, validation, test;
    bool operator==(const Split &) const = default;
};

enum class SplitBy {
    Recording,    // the paper's: random_split over the sorted keys
    Participant,  // random_split over the sorted participants; each takes all its recordings along
};

struct SplitOptions {
    quint64 seed = kPaperSeed;
    std::vector<double> fractions = kPaperFractions;  // train, validation, test
    SplitBy by = SplitBy::Recording;
};

// The participant of a key "<participant>!<volume>!<script>" (the text before the first '!'),
// empty when the key has no '!'.
QString participantOf(const QString &key);

// Splits the keys (any order; they are sorted first, as the paper's code ordered them). Each
// part keeps the order random_split gives it. Throws std::invalid_argument for three fractions
// that do not sum to 1, a key given twice, a key without a participant when splitting by
// participant, or a part left empty (a training run needs all three).
Split splitKeys(QStringList keys, const SplitOptions &options = {});

// {"train": [...], "validation": [...], "test": [...]}, what `aubs split --json` prints and
// `aubs train --split FILE.json` reads.
QJsonObject splitToJson(const Split &split);
// Reads that object. Throws FileError naming path for JSON that is not that object, a key that
// is not a string, a key given twice in a part or in two parts (naming both), or an empty part.
Split splitFromJson(const QByteArray &json, const QString &path);
Split readSplitFile(const QString &path);

// The keys to split: a text file with one key per line (any order; blank lines skipped; a key
// given twice is a FileError naming both lines), or a folder of a data set, keyed as the
// dataset panel keys it (core/metrics/pairing: track files under it, the paper's KeyPattern; a
// recording's key counts once however many files carry it, e.g. au/<key>.csv and
// ground_truth/<key>.csv). unmatched, when given, receives the folder's files whose names are
// not keys. Throws FileError for a missing path or a file or folder without keys.
QStringList readKeys(const QString &fileOrDir, QStringList *unmatched = nullptr);

}  // namespace aubs::train
