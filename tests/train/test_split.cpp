// The paper's split is PyTorch's random_split exactly (fixtures made by PyTorch itself with
// tools/train/make_split_fixtures.py), the split by participant keeps every speaker in one part,
// and split files with a key in two parts or an empty part are refused with the file named.

#include "core/io/file_error.h"
#include "core/train/split.h"
#include "infer/fixtures.h"
#include "test_support.h"
#include "train_test_support.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRandomGenerator>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>

using namespace aubs;
using namespace aubs::train;

namespace {

QJsonArray fixtureCases()
{
    QFile f(test::dataPath(QStringLiteral("train/split_fixtures.json")));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("split_fixtures.json missing");
    return QJsonDocument::fromJson(f.readAll()).object().value(QLatin1String("cases")).toArray();
}

std::vector<qint64> indices(const QJsonValue &v)
{
    std::vector<qint64> out;
    for (const QJsonValue &e : v.toArray())
        out.push_back(qint64(e.toDouble()));
    return out;
}

QString invalidOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const std::invalid_argument &e) {
        return QString::fromUtf8(e.what());
    }
    return QStringLiteral("no error");
}


}  // namespace

class TestSplit : public QObject {
    Q_OBJECT

private slots:
    void equalsPyTorchOnEveryFixture()
    {
        const QJsonArray cases = fixtureCases();
        QVERIFY(cases.size() >= 50);
        for (const QJsonValue &c : cases) {
            const qint64 n = qint64(c[QLatin1String("n")].toDouble());
            const quint64 seed = quint64(c[QLatin1String("seed")].toDouble());
            std::vector<double> fractions;
            for (const QJsonValue &f : c[QLatin1String("fractions")].toArray())
                fractions.push_back(f.toDouble());
            const auto parts = randomSplitIndices(n, fractions, seed);
            const QJsonArray expected = c[QLatin1String("parts")].toArray();
            QCOMPARE(parts.size(), size_t(expected.size()));
            for (qsizetype i = 0; i < expected.size(); ++i)
                QVERIFY2(parts[size_t(i)] == indices(expected[i]),
                         qPrintable(QStringLiteral("n %1 seed %2 part %3").arg(n).arg(seed).arg(i)));
        }
    }

    void papersKeysGiveThePapersCounts()
    {
        QStringList keys = test::paperShapedKeys(true);
        QCOMPARE(keys.size(), 3750);
        std::shuffle(keys.begin(), keys.end(), *QRandomGenerator::global());  // any order in
        const Split s = splitKeys(keys);
        QCOMPARE(s.train.size(), 2625);
        QCOMPARE(s.validation.size(), 375);
        QCOMPARE(s.test.size(), 750);
        // Exactly PyTorch's: the fixture's indices into the sorted keys.
        keys.sort();
        const QJsonValue paper = fixtureCases().last();
        QCOMPARE(paper[QLatin1String("n")].toInt(), 3750);
        const QStringList *parts[] = {&s.train, &s.validation, &s.test};
        for (int p = 0; p < 3; ++p) {
            const std::vector<qint64> expected = indices(paper[QLatin1String("parts")][p]);
            QCOMPARE(qsizetype(expected.size()), parts[p]->size());
            for (size_t i = 0; i < expected.size(); ++i)
                QCOMPARE(parts[p]->at(qsizetype(i)), keys[qsizetype(expected[i])]);
        }
    }

    void lengthsFollowRandomSplit()
    {
        QCOMPARE(randomSplitLengths(3750, kPaperFractions), (std::vector<qint64>{2625, 375, 750}));
        QCOMPARE(randomSplitLengths(7, kPaperFractions), (std::vector<qint64>{5, 1, 1}));  // 4, 0, 1 + 2 round robin
        QCOMPARE(randomSplitLengths(2, kPaperFractions), (std::vector<qint64>{2, 0, 0}));  // 1, 0, 0 + 1
        QVERIFY(invalidOf([] { randomSplitLengths(10, {0.7, 0.2, 0.2}); }).contains(QLatin1String("sum")));
        QVERIFY(invalidOf([] { randomSplitLengths(10, {1.2, -0.1, -0.1}); }).contains(QLatin1String("fraction 1 (1.2)")));
        QVERIFY(invalidOf([] { randomSplitLengths(10, {0.5, -0.25, 0.75}); }).contains(QLatin1String("between 0 and 1")));
        QVERIFY(invalidOf([] { randomSplitLengths(kMaxSplitKeys + 1, kPaperFractions); }).contains(QLatin1String("at most")));
    }

    void seedsDiffer()
    {
        const QStringList keys = test::paperShapedKeys(true);
        SplitOptions other;
        other.seed = 43;
        QVERIFY(splitKeys(keys) != splitKeys(keys, other));
        QCOMPARE(splitKeys(keys), splitKeys(keys));
    }

    void byParticipantKeepsSpeakersTogether()
    {
        const QStringList keys = test::paperShapedKeys(true);
        SplitOptions o;
        o.by = SplitBy::Participant;
        const Split s = splitKeys(keys, o);
        QCOMPARE(s.train.size() + s.validation.size() + s.test.size(), keys.size());
        QSet<QString> seen;
        QSet<QString> participants[3];
        const QStringList *parts[] = {&s.train, &s.validation, &s.test};
        for (int p = 0; p < 3; ++p)
            for (const QString &k : *parts[p]) {
                QVERIFY(!seen.contains(k));
                seen.insert(k);
                participants[p].insert(participantOf(k));
            }
        // 9 participants: floor 6 / 0 / 1, the remainder of 2 round robin: 7 / 1 / 1.
        QCOMPARE(participants[0].size(), 7);
        QCOMPARE(participants[1].size(), 1);
        QCOMPARE(participants[2].size(), 1);
        QVERIFY(!participants[0].intersects(participants[1]) && !participants[0].intersects(participants[2]) &&
                !participants[1].intersects(participants[2]));
        // The participants' order is random_split's over the sorted participants.
        const auto order = randomSplitIndices(9, kPaperFractions, kPaperSeed);
        QStringList all;
        for (const QString &k : keys)
            if (!all.contains(participantOf(k)))
                all << participantOf(k);
        all.sort();
        QCOMPARE(participantOf(s.validation.first()), all[qsizetype(order[1][0])]);
        QCOMPARE(participantOf(s.test.first()), all[qsizetype(order[2][0])]);
        QVERIFY(invalidOf([&] { (void)splitKeys({QStringLiteral("a!b!c"), QStringLiteral("nokey")}, o); })
                    .contains(QLatin1String("nokey")));
    }

    void badKeyListsAreRefused()
    {
        QVERIFY(invalidOf([] { splitKeys({QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("a")}); }).contains(QLatin1String("twice")));
        const QString empty = invalidOf([] { splitKeys({QStringLiteral("a"), QStringLiteral("b")}); });
        QVERIFY2(empty.contains(QLatin1String("validation part is empty (2 recordings split 2 / 0 / 0)")), qPrintable(empty));
        QVERIFY(invalidOf([] { splitKeys({QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c")}, {42, {0.5, 0.5}}); })
                    .contains(QLatin1String("three fractions")));
    }

    void jsonRoundTripsAndBadFilesAreNamed()
    {
        const Split s = splitKeys(test::paperShapedKeys(true));
        const QByteArray json = QJsonDocument(splitToJson(s)).toJson();
        QCOMPARE(splitFromJson(json, QStringLiteral("x.json")), s);

        QTemporaryDir tmp;
        const QString path = tmp.filePath(QStringLiteral("split.json"));
        test::writeFile(path, R"({"train": ["a", "b"], "validation": ["c"], "test": ["b"]})");
        QString e = test::errorOf([&] { readSplitFile(path); });
        QVERIFY2(e.startsWith(path) && e.contains(QLatin1String("key b is in both \"train\" and \"test\"")), qPrintable(e));
        test::writeFile(path, R"({"train": ["a"], "validation": [], "test": ["b"]})");
        e = test::errorOf([&] { readSplitFile(path); });
        QVERIFY2(e.contains(QLatin1String("\"validation\" is empty")), qPrintable(e));
        test::writeFile(path, R"({"train": ["a", "a"], "validation": ["c"], "test": ["b"]})");
        QVERIFY(test::errorOf([&] { readSplitFile(path); }).contains(QLatin1String("twice in \"train\"")));
        test::writeFile(path, R"({"train": ["a", 3], "validation": ["c"], "test": ["b"]})");
        QVERIFY(test::errorOf([&] { readSplitFile(path); }).contains(QLatin1String("\"train\"[1]")));
        test::writeFile(path, R"(["a"])");
        QVERIFY(test::errorOf([&] { readSplitFile(path); }).contains(QLatin1String("expected an object")));
        test::writeFile(path, R"({"train": ["a"], "validation": ["c"]})");
        QVERIFY(test::errorOf([&] { readSplitFile(path); }).contains(QLatin1String("\"test\" must be an array")));
        test::writeFile(path, "{\"train\": [");
        QVERIFY(test::errorOf([&] { readSplitFile(path); }).contains(QLatin1String("JSON error")));
        QVERIFY(test::errorOf([&] { readSplitFile(tmp.filePath(QStringLiteral("absent.json"))); }).contains(QLatin1String("cannot open")));
    }

    void keysFromAFileOrAFolder()
    {
        QTemporaryDir tmp;
        const QString list = tmp.filePath(QStringLiteral("keys.txt"));
        test::writeFile(list, "p2!high!vowel_0\r\n\np1!low!vowel_1\n  p1!high!vowel_2  \n");
        QCOMPARE(readKeys(list), QStringList({"p2!high!vowel_0", "p1!low!vowel_1", "p1!high!vowel_2"}));
        test::writeFile(list, "a!b!c\nd!e!f\na!b!c\n");
        const QString twice = test::errorOf([&] { readKeys(list); });
        QVERIFY2(twice.startsWith(list + QStringLiteral(":3:")) && twice.contains(QLatin1String("first on line 1")), qPrintable(twice));
        test::writeFile(list, "\n\n");
        QVERIFY(test::errorOf([&] { readKeys(list); }).contains(QLatin1String("no key")));

        // A folder of corrected pairs: each key once although two files carry it.
        const QDir dir(tmp.filePath(QStringLiteral("pairs")));
        QVERIFY(dir.mkpath(QStringLiteral("au")) && dir.mkpath(QStringLiteral("ground_truth")));
        for (const char *k : {"p1!high!vowel_0", "p2!low!EMOTION100_001"}) {
            test::writeFile(dir.filePath(QStringLiteral("au/%1.csv").arg(QLatin1String(k))), "AU01_r\n0\n");
            test::writeFile(dir.filePath(QStringLiteral("ground_truth/%1.csv").arg(QLatin1String(k))), "EyeBlinkLeft\n0\n");
        }
        test::writeFile(dir.filePath(QStringLiteral("notes.csv")), "x\n");
        QStringList unmatched;
        QStringList keys = readKeys(dir.path(), &unmatched);
        keys.sort();
        QCOMPARE(keys, QStringList({"p1!high!vowel_0", "p2!low!EMOTION100_001"}));
        QCOMPARE(unmatched, QStringList{dir.filePath(QStringLiteral("notes.csv"))});
        QVERIFY(test::errorOf([&] { readKeys(tmp.filePath(QStringLiteral("absent"))); }).contains(QLatin1String("no such")));
    }
};

QTEST_GUILESS_MAIN(TestSplit)
#include "test_split.moc"
