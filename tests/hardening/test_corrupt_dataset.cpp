// A data set the size of the paper's (3,780 recordings: 21 participants x 3 volumes x 60 scripts),
// generated small (a second per file) in the paper's layout, with a few corrupt files among them.
// The batch loader, `aubs lag` and `aubs metrics` must each name every corrupt file with its
// error and process all the others.

#include "cli_support.h"
#include "core/align/lag_table.h"
#include "core/io/batch_loader.h"
#include "core/model/vocabulary.h"
#include "test_support.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace aubs;

namespace {

constexpr int kParticipants = 21, kScripts = 60;
const char *const kVolumes[] = {"high", "low", "normal"};
constexpr int kRecordings = kParticipants * 3 * kScripts;  // 3,780
constexpr int kOpenFaceRows = 30;                          // 1 s at 30 fps
constexpr int kArkitRows = 60;                             // 1 s at 60 fps
constexpr int kCliTimeoutMs = 900000;  // 3,780 files read under ASan on 2 cores

struct Key {
    QString participant, volume, script;
    QString text() const { return participant + QLatin1Char('!') + volume + QLatin1Char('!') + script; }
    QString arkitName() const { return QStringLiteral("%1_ita_%2_%3_whole.csv").arg(participant, volume, script); }
};

void writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
        qFatal("cannot write %s", qPrintable(path));
}

// The jaw opens and closes once; both tools see it (AU26 in OpenFace, JawOpen in ARKit).
double jaw(double t) { return t < 0.3 || t > 0.7 ? 0.0 : 0.5; }

QByteArray openFaceCsv()
{
    QByteArray out = "frame, face_id, timestamp, confidence, success";
    const QStringList aus = vocab::openFaceIntensityAus();
    for (const QString &au : aus)
        out += ", " + au.toLatin1();
    out += '\n';
    for (int i = 0; i < kOpenFaceRows; ++i) {
        const double t = i / 30.0;
        out += QByteArray::number(i + 1) + ", 0, " + QByteArray::number(t, 'f', 3) + ", 0.98, 1";
        for (const QString &au : aus)
            out += au == QLatin1String("AU26_r") ? ", " + QByteArray::number(jaw(t) * 5, 'f', 2) : QByteArray(", 0.00");
        out += '\n';
    }
    return out;
}

QByteArray liveLinkFaceCsv()
{
    QByteArray out = "Timecode,BlendShapeCount";
    for (const QString &n : vocab::arkitLiveLinkOrder())
        out += ',' + vocab::liveLinkName(n).toLatin1();
    for (const char *r : {"HeadYaw", "HeadPitch", "HeadRoll", "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll", "RightEyeYaw",
                          "RightEyePitch", "RightEyeRoll"})
        out += QByteArray(",") + r;
    out += '\n';
    const int jawColumn = int(vocab::arkitLiveLinkOrder().indexOf(QStringLiteral("jawOpen")));
    for (int i = 0; i < kArkitRows; ++i) {
        out += "10:00:00:" + QByteArray::number(i).rightJustified(2, '0') + ".000,61";
        for (int c = 0; c < 61; ++c)
            out += c == jawColumn ? ',' + QByteArray::number(jaw(i / 60.0), 'f', 2) : QByteArray(",0");
        out += '\n';
    }
    return out;
}

}  // namespace

class TestCorruptDataset : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_openface, m_arkit, m_pred;
    // The damaged files and a word their error must contain.
    QList<std::pair<QString, QString>> m_corrupt;

    QStringList filesUnder(const QString &dir) const
    {
        QStringList out;
        for (QDirIterator it(dir, {QStringLiteral("*.csv")}, QDir::Files, QDirIterator::Subdirectories); it.hasNext();)
            out << it.next();
        out.sort();
        return out;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_openface = m_dir.filePath(QStringLiteral("openface"));
        m_arkit = m_dir.filePath(QStringLiteral("arkit"));
        m_pred = m_dir.filePath(QStringLiteral("pred"));
        const QByteArray of = openFaceCsv(), llf = liveLinkFaceCsv();
        for (int p = 1; p <= kParticipants; ++p) {
            const QString participant = QStringLiteral("p%1").arg(p, 2, 10, QLatin1Char('0'));
            // The paper's ARKit folders: <participant>/csv_whole/individual/.
            const QString arkitDir = QStringLiteral("%1/%2/csv_whole/individual").arg(m_arkit, participant);
            QVERIFY(QDir().mkpath(arkitDir) && QDir().mkpath(m_openface) && QDir().mkpath(m_pred));
            for (const char *volume : kVolumes)
                for (int s = 1; s <= kScripts; ++s) {
                    const Key k{participant, QLatin1String(volume), QStringLiteral("EMOTION100_%1").arg(s, 3, 10, QLatin1Char('0'))};
                    writeFile(m_openface + QLatin1Char('/') + k.text() + QStringLiteral("!10-00-00-00.csv"), of);
                    writeFile(arkitDir + QLatin1Char('/') + k.arkitName(), llf);
                    writeFile(m_pred + QLatin1Char('/') + k.arkitName(), llf);
                }
        }
        // The damage: a file cut in the middle of a row, binary garbage, a number that is not one, an
        // empty file.
        const QString cut = m_openface + QStringLiteral("/p03!low!EMOTION100_007!10-00-00-00.csv");
        writeFile(cut, of.left(of.size() / 2) + "\x01\xff,,");
        const QString garbage = m_openface + QStringLiteral("/p11!high!EMOTION100_042!10-00-00-00.csv");
        writeFile(garbage, QByteArray(4000, '\x9c'));
        const QString badNumber = m_arkit + QStringLiteral("/p07/csv_whole/individual/p07_ita_normal_EMOTION100_013_whole.csv");
        QByteArray bad = llf;
        bad.replace(",0.50,", ",0.5x0,");
        writeFile(badNumber, bad);
        const QString empty = m_pred + QStringLiteral("/p19_ita_high_EMOTION100_060_whole.csv");
        writeFile(empty, {});
        m_corrupt = {{cut, QStringLiteral("expected")}, {garbage, QString()}, {badNumber, QStringLiteral("0.5x0")}, {empty, QStringLiteral("unrecognised format")}};
    }

    void batchLoaderListsTheCorruptFilesAndLoadsTheRest()
    {
        const QStringList paths = filesUnder(m_openface) + filesUnder(m_arkit) + filesUnder(m_pred);
        QCOMPARE(paths.size(), 3 * kRecordings);
        const std::vector<LoadedTrack> loaded = loadTracks(paths);
        QStringList failed;
        for (const LoadedTrack &t : loaded) {
            if (t.ok())
                continue;
            QVERIFY(t.error.has_value());
            QCOMPARE(t.error->path(), t.path);
            failed << t.path;
            for (const auto &[file, word] : m_corrupt)
                if (file == t.path)
                    QVERIFY2(t.error->toString().contains(word, Qt::CaseInsensitive), qPrintable(t.error->toString()));
        }
        QStringList expected;
        for (const auto &c : m_corrupt)
            expected << c.first;
        failed.sort();
        expected.sort();
        QCOMPARE(failed, expected);
    }

    void lagTableNamesTheCorruptPairs()
    {
        const QString table = m_dir.filePath(QStringLiteral("lag.csv"));
        const test::CliRun r = test::runAubs({QStringLiteral("lag"), QStringLiteral("--openface-dir"), m_openface, QStringLiteral("--arkit-dir"),
                               m_arkit, QStringLiteral("--out"), table, QStringLiteral("--jobs"), QStringLiteral("2")}, kCliTimeoutMs);
        QCOMPARE(r.exitCode, 2);  // bad input found, the rest measured
        for (int i = 0; i < 3; ++i)  // the OpenFace and ARKit files that are damaged
            QVERIFY2(r.err.contains(QFile::encodeName(m_corrupt[i].first)), r.err.right(2000).constData());
        QVERIFY2(r.err.contains(QByteArray::number(kRecordings - 3) + " pairs measured"), r.err.right(500).constData());
        QFile f(table);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll().count('\n'), qsizetype(kRecordings - 3 + 1));  // header and one row per measured pair
    }

    void metricsNameTheCorruptFiles()
    {
        const QString pattern = align::paperArkitKeyPattern().pattern();
        const test::CliRun r = test::runAubs({QStringLiteral("metrics"), QStringLiteral("--gt"), m_arkit, QStringLiteral("--pred"),
                               QStringLiteral("copy=") + m_pred, QStringLiteral("--gt-pattern"), pattern, QStringLiteral("--json"),
                               QStringLiteral("--jobs"), QStringLiteral("2")}, kCliTimeoutMs);
        QVERIFY2(r.exitCode == 0 || r.exitCode == 2, r.err.right(2000).constData());
        for (int i : {2, 3})  // the damaged ground truth and prediction
            QVERIFY2(r.err.contains(QFile::encodeName(m_corrupt[i].first)), r.err.right(2000).constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QStringLiteral("recordings")).toArray().size(), qsizetype(kRecordings - 2));
    }
};

QTEST_GUILESS_MAIN(TestCorruptDataset)
#include "test_corrupt_dataset.moc"
