// Issue 18, "nothing unbounded" and clear verdicts: every size a user or a file gives the
// commands is refused with its range before anything is allocated (18.5, 18.6); wrong inputs get
// the reason that applies to them (18.7); only the tool's own message reaches the user (18.8).
// The built `aubs` on copies of real files and on small files written here.

#include "cli_support.h"
#include "test_support.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>

using aubs::test::CliRun;
using aubs::test::dataPath;
using aubs::test::runAubs;

namespace {

void writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QCOMPARE(f.write(bytes), bytes.size());
}

// An ELAN file with one FACS tier of two annotations, the second ending at endMs.
QByteArray eaf(const QString &tier, qint64 endMs)
{
    return QStringLiteral(R"(<?xml version="1.0" encoding="UTF-8"?>
<ANNOTATION_DOCUMENT AUTHOR="" DATE="2024-01-01T00:00:00+00:00" FORMAT="3.0" VERSION="3.0">
  <HEADER MEDIA_FILE="" TIME_UNITS="milliseconds"/>
  <TIME_ORDER>
    <TIME_SLOT TIME_SLOT_ID="ts1" TIME_VALUE="0"/><TIME_SLOT TIME_SLOT_ID="ts2" TIME_VALUE="500"/>
    <TIME_SLOT TIME_SLOT_ID="ts3" TIME_VALUE="1000"/><TIME_SLOT TIME_SLOT_ID="ts4" TIME_VALUE="%2"/>
  </TIME_ORDER>
  <TIER LINGUISTIC_TYPE_REF="default" TIER_ID="%1">
    <ANNOTATION><ALIGNABLE_ANNOTATION ANNOTATION_ID="a1" TIME_SLOT_REF1="ts1" TIME_SLOT_REF2="ts2"><ANNOTATION_VALUE>AU12</ANNOTATION_VALUE></ALIGNABLE_ANNOTATION></ANNOTATION>
    <ANNOTATION><ALIGNABLE_ANNOTATION ANNOTATION_ID="a2" TIME_SLOT_REF1="ts3" TIME_SLOT_REF2="ts4"><ANNOTATION_VALUE>AU6</ANNOTATION_VALUE></ALIGNABLE_ANNOTATION></ANNOTATION>
  </TIER>
  <LINGUISTIC_TYPE LINGUISTIC_TYPE_ID="default" TIME_ALIGNABLE="true"/>
</ANNOTATION_DOCUMENT>
)")
        .arg(tier)
        .arg(endMs)
        .toUtf8();
}

}  // namespace

class CliLimits : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_gt, m_pred, m_of, m_video, m_eaf, m_hugeEaf, m_longEaf;

    QString path(const QString &name) const { return m_dir.filePath(name); }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_gt = path(QStringLiteral("gt/take.csv"));
        m_pred = path(QStringLiteral("pred/_pred_take.csv"));
        m_of = path(QStringLiteral("of.csv"));
        m_video = path(QStringLiteral("face.mp4"));
        for (const QString &d : {QStringLiteral("gt"), QStringLiteral("pred")})
            QVERIFY(QDir().mkpath(path(d)));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv")), m_gt));
        QVERIFY(QFile::copy(m_gt, m_pred));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("real/openface/OpenFace_Test.csv")), m_of));
        QVERIFY(QFile::copy(dataPath(QStringLiteral("real/video/single_face.mp4")), m_video));
        m_eaf = path(QStringLiteral("coding.eaf"));
        writeFile(m_eaf, eaf(QStringLiteral("FACS"), 2000));
        m_hugeEaf = path(QStringLiteral("huge.eaf"));
        writeFile(m_hugeEaf, eaf(QStringLiteral("FACS"), 999999999999999));
        m_longEaf = path(QStringLiteral("long.eaf"));  // six days: inside the file bound, too long a grid at 1000 Hz
        writeFile(m_longEaf, eaf(QStringLiteral("FACS"), qint64(6) * 24 * 3600 * 1000));
    }

    // 18.5 and 18.6: each refused with its range, exit 2, before anything is allocated (the
    // command returns at once; unbounded, these took 4.7 to 13 GB).
    void bounds_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("expected");
        const auto row = [](const char *name, const QStringList &a, const char *e) { QTest::newRow(name) << a << QString::fromUtf8(e); };
        const QString gt = m_gt, pred = m_pred;
        const QStringList metrics{QStringLiteral("metrics"), QStringLiteral("--gt"), gt, QStringLiteral("--pred"), pred};
        row("metrics --bootstrap 1e9", metrics + QStringList{QStringLiteral("--bootstrap"), QStringLiteral("1000000000")},
            "--bootstrap: expected a whole number in [0, 100000], got 1000000000");
        row("metrics --threshold nan", metrics + QStringList{QStringLiteral("--threshold"), QStringLiteral("nan")},
            "--threshold: expected a number in [0, 1000], got nan");
        row("metrics --time-range nan:inf", metrics + QStringList{QStringLiteral("--time-range"), QStringLiteral("nan:inf")},
            "--time-range START: expected a number in [-10000000, 10000000], got nan");
        row("metrics --offset inf", metrics + QStringList{QStringLiteral("--offset"), QStringLiteral("inf")},
            "--offset: expected a number in [-3600, 3600], got inf");
        row("metrics --jobs 0", metrics + QStringList{QStringLiteral("--jobs"), QStringLiteral("0")},
            "--jobs: expected a whole number in [1, 1024], got 0");
        row("agree --rate 1e12", {QStringLiteral("agree"), QStringLiteral("--eaf"), m_eaf, QStringLiteral("--tier"), QStringLiteral("FACS"),
                                  QStringLiteral("--tier2"), QStringLiteral("FACS"), QStringLiteral("--rate"), QStringLiteral("1e12")},
            "--rate: expected a number in (0, 1000], got 1e12");
        row(".eaf TIME_VALUE 999999999999999", {QStringLiteral("annotate"), QStringLiteral("info"), QStringLiteral("--eaf"), m_hugeEaf},
            "TIME_VALUE 999999999999999 is outside 0 to 604800000 time units (7 days)");
        row("agree over six days at 1000 Hz", {QStringLiteral("agree"), QStringLiteral("--eaf"), m_longEaf, QStringLiteral("--tier"),
                                              QStringLiteral("FACS"), QStringLiteral("--tier2"), QStringLiteral("FACS"),
                                              QStringLiteral("--rate"), QStringLiteral("1000")},
            "more than the 1e+07 frames an agreement compares");
        row("lag --resample-hz 1e7", {QStringLiteral("lag"), QStringLiteral("--method"), QStringLiteral("ncc-time"), QStringLiteral("--openface"),
                                      m_of, QStringLiteral("--arkit"), gt, QStringLiteral("--resample-hz"), QStringLiteral("1e7")},
            "--resample-hz: expected a number in (0, 1000], got 1e7");
        row("inspect --rate inf", {QStringLiteral("inspect"), QStringLiteral("--rate"), QStringLiteral("inf"), gt},
            "--rate: expected a number in (0, 1000], got inf");
        row("convert --rate 1e300", {QStringLiteral("convert"), QStringLiteral("--rate"), QStringLiteral("1e300"), gt, path(QStringLiteral("x.csv"))},
            "--rate: expected a number in (0, 1000], got 1e300");
        row("render --set jawOpen=nan", {QStringLiteral("render"), QStringLiteral("--set"), QStringLiteral("jawOpen=nan"), QStringLiteral("--out"),
                                         path(QStringLiteral("x.png"))},
            "--set jawOpen: expected a number in [-10, 10], got nan");
        row("render --time -3", {QStringLiteral("render"), QStringLiteral("--weights"), gt, QStringLiteral("--time"), QStringLiteral("-3"),
                                 QStringLiteral("--out"), path(QStringLiteral("x.png"))},
            "--time: expected a number in [0, ");
        row("render --time 99999", {QStringLiteral("render"), QStringLiteral("--weights"), gt, QStringLiteral("--time"), QStringLiteral("99999"),
                                    QStringLiteral("--out"), path(QStringLiteral("x.png"))},
            "got 99999");
        row("render --fps 1e9", {QStringLiteral("render"), QStringLiteral("--set"), QStringLiteral("jawOpen=1"), QStringLiteral("--fps"),
                                 QStringLiteral("1e9"), QStringLiteral("--out"), path(QStringLiteral("x.mp4"))},
            "--fps: expected a number in (0, 240], got 1e9");
        row("compare-video --max-frames 1e12", {QStringLiteral("compare-video"), m_video, m_video, QStringLiteral("--max-frames"),
                                                 QStringLiteral("1000000000000")},
            "--max-frames: expected a whole number in [0, 100000000], got 1000000000000");
        row("annotate export --rate 0", {QStringLiteral("annotate"), QStringLiteral("export"), QStringLiteral("--eaf"), m_eaf,
                                         QStringLiteral("--out"), path(QStringLiteral("x.tsv")), QStringLiteral("--rate"), QStringLiteral("0")},
            "--rate: expected a number in (0, 1000], got 0");
        row("--shard 1/1000000", metrics + QStringList{QStringLiteral("--shard"), QStringLiteral("1/1000000")},
            "--shard expects K/N with 1 <= K <= N <= 100000");
    }

    void bounds()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, expected);
        const CliRun r = runAubs(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(expected), r.err.constData());
    }

    // 18.7: the verdict that applies.
    void verdicts_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("expected");
        const auto row = [](const char *name, const QStringList &a, int code, const char *e) {
            QTest::newRow(name) << a << code << QString::fromUtf8(e);
        };
        QVERIFY(QDir().mkpath(path(QStringLiteral("empty"))));
        writeFile(path(QStringLiteral("big.csv")), "jawOpen,eyeBlinkLeft\n0.5,1e39\n");
        writeFile(path(QStringLiteral("huge.csv")), "jawOpen,eyeBlinkLeft\n0.5,1e308\n");
        writeFile(path(QStringLiteral("dup.csv")), "jawOpen,eyeBlinkLeft,jawOpen\n0.5,0.1,0.2\n");
        QByteArray npy("\x93NUMPY\x01\x00", 8);
        QByteArray header = "{'descr': '<f4', 'fortran_order': False, 'shape': (9223372036854775807, 52), }";
        header += QByteArray(64 - (10 + header.size()) % 64, ' ');
        header[header.size() - 1] = '\n';
        const quint16 len = quint16(header.size());
        npy.append(char(len & 0xff)).append(char(len >> 8)).append(header).append(QByteArray(208, '\0'));
        writeFile(path(QStringLiteral("shape.npy")), npy);

        row("metrics with zero pairs", {QStringLiteral("metrics"), QStringLiteral("--gt"), path(QStringLiteral("empty")), QStringLiteral("--pred"),
                                        path(QStringLiteral("pred"))},
            2, "no ground-truth/prediction pair found");
        row("a cell of 1e39", {QStringLiteral("inspect"), path(QStringLiteral("big.csv"))}, 2, "'1e39' in column 'eyeBlinkLeft' is outside float32 range");
        row("a cell of 1e308", {QStringLiteral("inspect"), path(QStringLiteral("huge.csv"))}, 2, "is outside float32 range");
        row("a duplicate column under detection", {QStringLiteral("inspect"), path(QStringLiteral("dup.csv"))}, 2, "jawOpen");
        row("--pred GRU=", {QStringLiteral("metrics"), QStringLiteral("--gt"), m_gt, QStringLiteral("--pred"), QStringLiteral("GRU=")}, 2,
            "--pred GRU=: the path after '=' is empty");
        row("a huge .npy shape", {QStringLiteral("inspect"), path(QStringLiteral("shape.npy"))}, 2, "needs 1.918e+21 bytes");
        row("render --weights on an OpenFace CSV", {QStringLiteral("render"), QStringLiteral("--weights"), m_of, QStringLiteral("--out"),
                                                    path(QStringLiteral("x.png")), QStringLiteral("--time"), QStringLiteral("1")},
            2, "--weights needs blend-shape weights; this is a openface track without blend shapes");
        row("report --shapes fooBar", {QStringLiteral("report"), QStringLiteral("--gt"), m_gt, QStringLiteral("--pred"), m_pred, QStringLiteral("--shapes"),
                                       QStringLiteral("jawOpen,fooBar"), QStringLiteral("--out"), path(QStringLiteral("r.html"))},
            2, "--shapes: fooBar is not an ARKit blend shape");
        row("--gt given twice", {QStringLiteral("metrics"), QStringLiteral("--gt"), m_gt, QStringLiteral("--gt"), m_pred, QStringLiteral("--pred"), m_pred},
            2, "--gt is given 2 times");
        row("bare aubs", {}, 2, "Usage: aubs <command> [options]");
    }

    void verdicts()
    {
        QFETCH(QStringList, args);
        QFETCH(int, exitCode);
        QFETCH(QString, expected);
        const CliRun r = runAubs(args);
        QCOMPARE(r.exitCode, exitCode);
        QVERIFY2(QString::fromUtf8(r.err).contains(expected), r.err.constData());
        QVERIFY2(r.out.isEmpty(), r.out.constData());  // a refusal prints nothing on stdout
    }

    void duplicateColumnReason()
    {
        const CliRun r = runAubs({QStringLiteral("inspect"), path(QStringLiteral("dup.csv"))});
        QVERIFY2(!r.err.contains("unrecognised format"), r.err.constData());
    }

    void mergeNamesMissingShard()
    {
        const QStringList metrics{QStringLiteral("metrics"), QStringLiteral("--gt"), m_gt, QStringLiteral("--pred"), m_pred,
                                  QStringLiteral("--bootstrap"), QStringLiteral("0")};
        QCOMPARE(runAubs(metrics + QStringList{QStringLiteral("--shard"), QStringLiteral("1/2"), QStringLiteral("--out"),
                                               path(QStringLiteral("part-1.json"))}).exitCode, 0);
        const CliRun r = runAubs({QStringLiteral("merge"), path(QStringLiteral("part-1.json"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("shard 2/2 missing"), r.err.constData());
    }

    // A FIFO (or process substitution) is read, not taken for an empty file.
    void fifoIsRead()
    {
        const QString fifo = path(QStringLiteral("pipe.csv"));
        QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
        QProcess writer;  // the shell opens the FIFO, so that this process never blocks on it
        writer.start(QStringLiteral("/bin/sh"), {QStringLiteral("-c"), QStringLiteral("cat \"$0\" > \"$1\""), m_gt, fifo});
        const CliRun r = runAubs({QStringLiteral("inspect"), fifo});
        writer.waitForFinished();
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("livelinkface"), r.out.constData());
    }

    // An mp4 whose index says 30 frames but whose data stops half way (moov first: faststart).
    void truncatedVideo()
    {
        const QString whole = path(QStringLiteral("whole.mp4")), cut = path(QStringLiteral("cut.mp4"));
        QProcess ffmpeg;
        ffmpeg.start(QStringLiteral("ffmpeg"), {QStringLiteral("-v"), QStringLiteral("quiet"), QStringLiteral("-f"), QStringLiteral("lavfi"),
                                                QStringLiteral("-i"), QStringLiteral("testsrc=duration=2:size=160x120:rate=30"),
                                                QStringLiteral("-c:v"), QStringLiteral("mpeg4"), QStringLiteral("-movflags"),
                                                QStringLiteral("+faststart"), whole});
        if (!ffmpeg.waitForFinished(60000) || ffmpeg.exitCode() != 0)
            AUBS_SKIP_UNLESS_CI(QStringLiteral("ffmpeg cannot write a test video here"));
        QCOMPARE(runAubs({QStringLiteral("inspect"), whole}).exitCode, 0);
        QFile in(whole);
        QVERIFY(in.open(QIODevice::ReadOnly));
        writeFile(cut, in.read(in.size() / 2));
        const CliRun r = runAubs({QStringLiteral("inspect"), cut});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("the container promises 60 frames but only the first"), r.err.constData());
        QVERIFY2(r.err.contains("truncated"), r.err.constData());
    }

    // 18.8: one line of our own, no OpenCV, FFmpeg, GStreamer or Qt lines around it.
    void onlyOurMessage()
    {
        const QString garbage = path(QStringLiteral("garbage.mp4"));
        writeFile(garbage, QByteArray("\x00\x00\x00\x18" "ftypmp42", 12) + QByteArray(4096, 'z'));
        for (const QStringList &args : {QStringList{QStringLiteral("inspect"), garbage},
                                        QStringList{QStringLiteral("compare-video"), garbage, m_video},
                                        QStringList{QStringLiteral("report"), QStringLiteral("--gt"), m_gt, QStringLiteral("--pred"), m_pred,
                                                    QStringLiteral("--video"), garbage, QStringLiteral("--video"), m_video,
                                                    QStringLiteral("--bootstrap"), QStringLiteral("0"), QStringLiteral("--out"),
                                                    path(QStringLiteral("noise/r.html"))}}) {
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.remove(QStringLiteral("XDG_RUNTIME_DIR"));
            const CliRun r = runAubs(args, 120000, env);
            QCOMPARE(r.exitCode, 2);
            const QList<QByteArray> lines = r.err.trimmed().split('\n');
            QVERIFY2(lines.size() == 1 && lines[0].startsWith("aubs "), r.err.constData());
            for (const char *noise : {"OpenCV(", "[ERROR", "[ WARN", "WARN:", "GStreamer", "XDG_RUNTIME_DIR", "moov", "Assertion"})
                QVERIFY2(!r.err.contains(noise), r.err.constData());
        }
    }
};

QTEST_GUILESS_MAIN(CliLimits)
#include "test_cli_limits.moc"
