#include "core/io/format.h"
#include "core/io/openface_reader.h"
#include "core/model/vocabulary.h"
#include "io_test_support.h"
#include "test_support.h"

#include <QTest>
#include <cmath>

using namespace aubs;
using aubs::test::expectFileError;
using aubs::test::writeFile;

namespace {

// A current (2.2) FeatureExtraction header with -aus -pose -gaze and two eye landmarks, "," separated.
QByteArray currentHeader()
{
    QByteArray h = "frame,face_id,timestamp,confidence,success,gaze_0_x,gaze_0_y,gaze_0_z,gaze_angle_x,gaze_angle_y,"
                   "eye_lmk_x_0,eye_lmk_y_0,pose_Tx,pose_Ty,pose_Tz,pose_Rx,pose_Ry,pose_Rz";
    for (const QString &au : vocab::openFaceIntensityAus())
        h += ',' + au.toUtf8();
    for (const QString &au : vocab::openFacePresenceAus())
        h += ',' + au.toUtf8();
    return h + '\n';
}

QByteArray currentRow(int frame, int face, double t, double confidence, int success, double au)
{
    QByteArray r = QByteArray::number(frame) + ',' + QByteArray::number(face) + ',' + QByteArray::number(t, 'f', 3) + ',' +
                   QByteArray::number(confidence, 'f', 2) + ',' + QByteArray::number(success);
    for (int i = 0; i < 13; ++i)
        r += ",0.5";
    for (int i = 0; i < 17; ++i)
        r += ',' + QByteArray::number(au, 'f', 2);
    for (int i = 0; i < 18; ++i)
        r += ",1.0";
    return r + '\n';
}

}  // namespace

class TestOpenFaceReader : public QObject {
    Q_OBJECT
private slots:
    void readsReal2018File()
    {
        const QString path = aubs::test::dataPath(QStringLiteral("real/openface/OpenFace_Test.csv"));
        QCOMPARE(detectFormat(path), Format::OpenFace);
        const Track t = readTrack(path);
        QCOMPARE(t.kind(), TrackKind::ActionUnits);
        QCOMPARE(t.sampleCount(), 100);
        QCOMPARE(t.channelCount(), 429);  // 431 columns minus frame and timestamp
        for (const QString &au : vocab::openFaceIntensityAus() + vocab::openFacePresenceAus())
            QVERIFY2(t.channelIndex(au) >= 0, qPrintable(au));
        QCOMPARE(t.value(0, t.channelIndex(QStringLiteral("AU01_r"))), 0.6773f);
        QCOMPARE(t.value(0, t.channelIndex(QStringLiteral("pose_Rx"))), 0.29759f);
        QCOMPARE(t.timeAt(99), 0.099);
        // The file's timestamps step 1 ms: (100 - 1) / 0.099 s.
        QVERIFY(std::abs(t.nominalRate() - 1000.0) < 1e-6);
        QVERIFY(std::abs(t.duration() - 0.1) < 1e-9);
        QCOMPARE(t.invalidCount(), 0);
        QVERIFY(t.source().notes.contains(QStringLiteral("2018 header")));
        QVERIFY(t.source().notes.contains(QStringLiteral("', ' separator")));
    }

    void readsCurrentHeaderAndValidity()
    {
        QTemporaryDir dir;
        QByteArray csv = currentHeader();
        for (int i = 0; i < 10; ++i)
            csv += currentRow(i + 1, 0, i / 30.0, i == 3 ? 0.3 : 0.98, i == 5 ? 0 : 1, 1.25);
        const QString path = writeFile(dir, QStringLiteral("current.csv"), csv);
        QCOMPARE(detectFormat(path), Format::OpenFace);
        const Track t = readTrack(path);
        QCOMPARE(t.sampleCount(), 10);
        QCOMPARE(t.channelCount(), 15 + 35);  // frame, face_id and timestamp are bookkeeping
        QCOMPARE(t.channelIndex(QStringLiteral("face_id")), -1);
        QVERIFY(t.channelIndex(QStringLiteral("gaze_angle_x")) >= 0);
        QCOMPARE(t.invalidCount(), 2);
        QVERIFY(!t.isValid(3));  // low confidence
        QVERIFY(!t.isValid(5));  // success 0, values kept
        QCOMPARE(t.value(5, t.channelIndex(QStringLiteral("AU12_r"))), 1.25f);
        QVERIFY(std::abs(t.nominalRate() - 30.0) < 0.05);
        QVERIFY(t.source().notes.contains(QStringLiteral("current header")));
        QVERIFY(t.source().notes.contains(QStringLiteral("measured")));

        ReadOptions strict;
        strict.minConfidence = 0.99;
        QCOMPARE(readTrack(path, Format::OpenFace, strict).invalidCount(), 10);
    }

    // ReadOptions::channels: only the channels asked for (plus confidence and success, which
    // decide validity), with the same values and validity as a full read.
    void readsOnlyTheChannelsAskedFor()
    {
        const QString path = aubs::test::dataPath(QStringLiteral("real/openface/OpenFace_Test.csv"));
        const Track full = readTrack(path);
        ReadOptions only;
        only.channels = {QStringLiteral("AU26_r"), QStringLiteral("AU45_c"), QStringLiteral("noSuchChannel")};
        const Track t = readTrack(path, Format::Unknown, only);
        QCOMPARE(t.channelNames(), QStringList({QStringLiteral("confidence"), QStringLiteral("success"), QStringLiteral("AU26_r"),
                                                QStringLiteral("AU45_c")}));
        QCOMPARE(t.sampleCount(), full.sampleCount());
        QCOMPARE(t.timestamps(), full.timestamps());
        QCOMPARE(t.invalidCount(), full.invalidCount());
        for (const QString &c : t.channelNames())
            for (int i = 0; i < t.sampleCount(); ++i)
                QCOMPARE(t.value(i, t.channelIndex(c)), full.value(i, full.channelIndex(c)));
        QVERIFY(t.source().notes.contains(QStringLiteral("only the channels asked for")));
    }

    void keepsTheFirstFaceOfMultiFaceOutput()
    {
        QTemporaryDir dir;
        QByteArray csv = currentHeader();
        for (int i = 0; i < 4; ++i)
            csv += currentRow(i + 1, 0, i / 30.0, 0.9, 1, 1.0) + currentRow(i + 1, 1, i / 30.0, 0.9, 1, 2.0);
        const Track t = readTrack(writeFile(dir, QStringLiteral("multi.csv"), csv));
        QCOMPARE(t.sampleCount(), 4);
        QCOMPARE(t.value(3, t.channelIndex(QStringLiteral("AU01_r"))), 1.0f);
        QVERIFY(t.source().notes.contains(QStringLiteral("other faces")));
    }

    void readsSingleImageOutput()
    {
        QTemporaryDir dir;
        const QByteArray csv = "face, confidence, AU01_r, AU02_r, AU01_c\n0, 0.95, 1.5, 0.2, 1\n1, 0.40, 0.1, 0.0, 0\n";
        const QString path = writeFile(dir, QStringLiteral("image.csv"), csv);
        QCOMPARE(detectFormat(path), Format::OpenFace);
        const Track t = readTrack(path);
        QCOMPARE(t.sampleCount(), 2);
        QCOMPARE(t.channelNames(), QStringList({QStringLiteral("confidence"), QStringLiteral("AU01_r"),
                                                QStringLiteral("AU02_r"), QStringLiteral("AU01_c")}));
        QVERIFY(!t.isValid(1));
        QCOMPARE(t.nominalRate(), 0.0);
        QVERIFY(t.source().notes.contains(QStringLiteral("single-image")));
    }

    void reportsMalformedInput()
    {
        QTemporaryDir dir;
        const QByteArray head = "frame, timestamp, confidence, success, AU01_r, AU02_r\n";
        const auto check = [&](const char *name, const QByteArray &body, qint64 line, qint64 column, const char *what) {
            const QString path = writeFile(dir, QString::fromLatin1(name), body);
            QVERIFY2(expectFileError([&] { readTrack(path, Format::OpenFace); }, path, line, column, QString::fromLatin1(what)), name);
        };
        check("truncated.csv", head + "1, 0.0, 0.9, 1, 0.5, 0.1\n2, 0.033, 0.9, 1, 0.5\n", 3, 6, "truncated");
        check("text.csv", head + "1, 0.0, 0.9, 1, abc, 0.1\n", 2, 5, "AU01_r");
        check("inf.csv", head + "1, 0.0, 0.9, 1, 0.5, inf\n", 2, 6, "finite");
        check("time.csv", head + "1, 0.5, 0.9, 1, 0.5, 0.1\n2, 0.2, 0.9, 1, 0.5, 0.1\n", 3, 2, "earlier");
        check("notime.csv", head + "1, , 0.9, 1, 0.5, 0.1\n", 2, 2, "timestamp");
        check("dup.csv", "frame, timestamp, confidence, success, AU01_r, AU01_r\n1, 0, 0.9, 1, 0.5, 0.1\n", 1, 6, "twice");
        check("empty.csv", "", 0, 0, "empty");
        check("headeronly.csv", head, 2, 0, "no data rows");
        check("missingts.csv", "frame, confidence, success, AU01_r\n1, 0.9, 1, 0.5\n", 1, 0, "timestamp");
        check("extra.csv", head + "1, 0.0, 0.9, 1, 0.5, 0.1, 7\n", 2, 7, "fields");
    }

    void nanCellsAreMissingNotErrors()
    {
        QTemporaryDir dir;
        const QString path = writeFile(dir, QStringLiteral("nan.csv"),
                                       "frame,timestamp,confidence,success,AU01_r\r\n1,0,0.9,1,nan\r\n2,0.033,0.9,1,0.4\r\n");
        const Track t = readTrack(path);
        QVERIFY(std::isnan(t.value(0, t.channelIndex(QStringLiteral("AU01_r")))));
        QVERIFY(!t.isValid(0));
        QVERIFY(t.isValid(1));
        QCOMPARE(t.value(1, t.channelIndex(QStringLiteral("AU01_r"))), 0.4f);
    }

    void parsesFromBytes()
    {
        const Track t = parseTrack("frame,timestamp,confidence,success,AU01_r\n1,0,0.9,1,2.5\n", QStringLiteral("memory.csv"));
        QCOMPARE(t.source().format, QStringLiteral("openface"));
        QCOMPARE(t.source().path, QStringLiteral("memory.csv"));
        QCOMPARE(t.value(0, 2), 2.5f);
    }
};

QTEST_GUILESS_MAIN(TestOpenFaceReader)
#include "test_openface_reader.moc"
