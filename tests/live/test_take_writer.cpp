// Takes in the app's layout: written row by row, read back with the same values (float32) and
// host times, completed after a SIGKILL, kept when the disk fills.

#include "core/io/file_error.h"
#include "core/io/format.h"
#include "core/live/raw_capture.h"
#include "core/live/take_writer.h"
#include "test_support.h"

#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <csignal>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace aubs;
using namespace aubs::live;

namespace {

// The samples of the committed capture (real values) with host arrival times 16.7 ms apart
// plus a jitter, as the receiver stamps them.
std::vector<Sample> captureSamples()
{
    QFile f(aubs::test::dataPath(QStringLiteral("live/MySlate_3.udp")));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    const QByteArray bytes = f.readAll();
    const RawCapture c = splitRawCapture(bytes, f.fileName());
    std::vector<Sample> out;
    qint64 ns = 7'000'000'000'000;
    for (const CapturedPacket &p : c.packets) {
        if (!p.hasValues)
            continue;
        const Packet packet = *parsePacket(bytes.constData() + p.offset, p.length).packet;
        ns += 16'666'667 + (out.size() % 7) * 123'457;
        out.push_back(Sample{ns, packet.time, packet.values});
    }
    return out;
}

// The first rows of t are samples' (values to the bit, times to the nanosecond of the clock).
void checkSameAsSamples(const Track &t, const std::vector<Sample> &samples, int rows)
{
    QVERIFY(t.sampleCount() >= rows);
    const QStringList &order = packetChannelOrder();
    for (int i = 0; i < rows; ++i) {
        QCOMPARE(t.timeAt(i), double(samples[size_t(i)].hostNs - samples[0].hostNs) / 1e9);
        for (int v = 0; v < kValueCount; ++v)
            QCOMPARE(t.value(i, t.channelIndex(order[v])), samples[size_t(i)].values[size_t(v)]);
    }
}

QJsonObject takeJson(const QString &dir)
{
    QFile f(QDir(dir).filePath(QStringLiteral("take.json")));
    f.open(QIODevice::ReadOnly);
    return QJsonDocument::fromJson(f.readAll()).object();
}

}  // namespace

class TestTakeWriter : public QObject {
    Q_OBJECT
private slots:
    void aTakeReadsBackWithTheSameValuesAndTimes()
    {
        const std::vector<Sample> samples = captureSamples();
        QCOMPARE(samples.size(), size_t(180));
        QTemporaryDir tmp;
        const QString dir = tmp.filePath(QStringLiteral("take"));
        {
            TakeWriter w(dir, TakeInfo{QStringLiteral("MySlate"), 3, QStringLiteral("Jason's iPhone"), QStringLiteral("ID")});
            for (const Sample &s : samples)
                w.append(s);
            QVERIFY(takeInProgress(dir));
            w.finish();
        }
        QVERIFY(!takeInProgress(dir));
        const QString csv = takeCsvPath(dir);
        QCOMPARE(QFileInfo(csv).fileName(), QStringLiteral("MySlate_3_Jason_s_iPhone.csv"));
        QCOMPARE(detectFormat(csv), Format::LiveLinkFace);
        const Track t = readTrack(csv);
        QCOMPARE(t.nominalRate(), 60.0);
        QVERIFY2(t.source().notes.contains(QStringLiteral("host clock")), qPrintable(t.source().notes));
        QCOMPARE(t.sampleCount(), 180);
        checkSameAsSamples(t, samples, 180);
        const QJsonObject o = takeJson(dir);
        QCOMPARE(o.value(QStringLiteral("frames")).toInt(), 180);
        QCOMPARE(o.value(QStringLiteral("videoTargetFrameRate")).toInt(), 60);
        QCOMPARE(o.value(QStringLiteral("startTimecode")).toString(), QStringLiteral("00:32:09:07.867"));
        QCOMPARE(qint64(o.value(QStringLiteral("endTimestamp")).toObject().value(QStringLiteral("value")).toDouble()), samples.back().hostNs);
        QVERIFY_THROWS_EXCEPTION(FileError, TakeWriter(dir, TakeInfo{}));  // never over another take
    }

    // The studio killed (SIGKILL) in the middle of a take: every row written before is there, and
    // recoverTake() (on the next start) cuts what the kill left half-written and completes
    // take.json.
    void aKilledTakeIsRecovered()
    {
        const std::vector<Sample> samples = captureSamples();
        QTemporaryDir tmp;
        const QString dir = tmp.filePath(QStringLiteral("take/phone"));
        int ready[2];
        QCOMPARE(pipe(ready), 0);
        const pid_t child = fork();
        if (child == 0) {
            TakeWriter w(dir, TakeInfo{QStringLiteral("S"), 1, QStringLiteral("phone"), {}});
            for (size_t i = 0; i < 100; ++i)
                w.append(samples[i]);
            (void)!write(ready[1], "x", 1);
            Sample more = samples.back();
            for (;;) {  // keeps writing later frames until killed
                more.time.frame += 1;
                more.hostNs += 16'666'667;
                w.append(more);
            }
        }
        char c;
        QCOMPARE(read(ready[0], &c, 1), ssize_t(1));
        QCOMPARE(kill(child, SIGKILL), 0);
        int status = 0;
        QCOMPARE(waitpid(child, &status, 0), child);
        QVERIFY(WIFSIGNALED(status));
        ::close(ready[0]);
        ::close(ready[1]);
        QVERIFY(takeInProgress(dir));
        // What the studio does on its next start: every unfinished take under its takes folder.
        const QStringList notes = recoverUnfinishedTakes(tmp.path());
        QCOMPARE(notes.size(), 1);
        QVERIFY2(notes[0].contains(QStringLiteral("take recovered")), qPrintable(notes.join(QLatin1Char('\n'))));
        QVERIFY(!takeInProgress(dir));
        Track t;
        try {
            t = readTrack(takeCsvPath(dir));
        } catch (const FileError &e) {
            QFAIL(qPrintable(e.toString()));
        }
        QVERIFY(t.sampleCount() >= 100);
        QVERIFY2(t.source().notes.contains(QStringLiteral("host clock")), qPrintable(t.source().notes));
        checkSameAsSamples(t, samples, 100);
        QCOMPARE(takeJson(dir).value(QStringLiteral("frames")).toInt(), t.sampleCount());
    }

    // A disk that fills (here: the file size limit, RLIMIT_FSIZE, which fails a write the same
    // way) stops the take with a message and keeps every row written before.
    void aFullDiskKeepsTheTakeSoFar()
    {
        const std::vector<Sample> samples = captureSamples();
        QTemporaryDir tmp;
        const QString dir = tmp.filePath(QStringLiteral("take"));
        rlimit old{};
        QCOMPARE(getrlimit(RLIMIT_FSIZE, &old), 0);
        const auto previous = std::signal(SIGXFSZ, SIG_IGN);
        rlimit small = old;
        small.rlim_cur = 40000;  // about 60 rows of the CSV
        QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
        int written = 0;
        QString message;
        {
            TakeWriter w(dir, TakeInfo{QStringLiteral("S"), 1, QStringLiteral("phone"), {}});
            try {
                for (const Sample &s : samples) {
                    w.append(s);
                    ++written;
                }
            } catch (const FileError &e) {
                message = e.toString();
            }
            QCOMPARE(w.rows(), qint64(written));
            w.finish();
        }
        setrlimit(RLIMIT_FSIZE, &old);
        std::signal(SIGXFSZ, previous);
        QVERIFY2(!message.isEmpty(), "the limit was never reached");
        QVERIFY2(message.contains(QStringLiteral("cannot write")), qPrintable(message));
        QVERIFY(written > 10 && written < 180);
        const Track t = readTrack(takeCsvPath(dir));
        QCOMPARE(t.sampleCount(), written);
        checkSameAsSamples(t, samples, written);
        QVERIFY(!takeInProgress(dir));
    }
};

QTEST_GUILESS_MAIN(TestTakeWriter)
#include "test_take_writer.moc"
