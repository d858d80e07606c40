// `aubs audio` against sox's own figures on the same files (made by espeak-ng and sox):
//   - the overall level: sox `stats` "RMS lev dB" and "Pk lev dB" (printed to 0.01 dB);
//   - each 10 ms loudness frame: sox `trim START 0.01 stats` "RMS lev dB" of the same samples;
//   - EBU R128 integrated loudness: ffmpeg's own ebur128 filter ("I:", printed to 0.1 LU);
//   - voice activity: the speech spans sox's `silence` effect cut at -50 dBFS (their lengths by
//     `soxi -D`), against `aubs audio --onset-db -50 --release-db -50` and the adaptive default;
//   - the WAV it writes: sox reads the same samples back.
// And the recording's clock (a 40 ms audio offset in a .mov moves every time by 40 ms), bad
// input (no audio, output onto input).

#include "audio_fixtures.h"
#include "cli_support.h"
#include "core/annotation/eaf.h"
#include "core/audio/audio_decoder.h"
#include "test_support.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace aubs;

namespace {

// A figure from sox's `stats` output, e.g. "RMS lev dB".
double soxStat(const QByteArray &output, const QString &label)
{
    const QRegularExpression re(QRegularExpression::escape(label) + QStringLiteral("\\s+(-?[0-9.]+|-inf)"));
    const auto m = re.match(QString::fromUtf8(output));
    return m.hasMatch() ? m.captured(1).toDouble() : std::nan("");
}

QList<QList<double>> csvRows(const QString &path)
{
    QFile f(path);
    QList<QList<double>> rows;
    if (!f.open(QIODevice::ReadOnly))
        return rows;
    f.readLine();
    while (!f.atEnd()) {
        QList<double> row;
        for (const QByteArray &cell : f.readLine().trimmed().split(','))
            row << cell.toDouble();
        rows << row;
    }
    return rows;
}

}  // namespace

class TestAudioCli : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void loudnessMatchesSox();
    void voiceActivityMatchesSoxSilence();
    void timesAreOnTheVideoClock();
    void badInput();

private:
    QJsonObject runJson(const QStringList &args);
    QTemporaryDir m_dir;
    QString m_speech;
    QString m_why;
};

void TestAudioCli::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_speech = test::speechWithPauses(QDir(m_dir.path()), &m_why);
}

QJsonObject TestAudioCli::runJson(const QStringList &args)
{
    const test::CliRun r = test::runAubs(QStringList{QStringLiteral("audio"), QStringLiteral("--json")} + args);
    if (r.exitCode != 0)
        qWarning("%s", r.err.constData());
    return QJsonDocument::fromJson(r.out).object();
}

void TestAudioCli::loudnessMatchesSox()
{
    if (m_speech.isEmpty())
        AUBS_SKIP_UNLESS_CI(m_why);
    const QString csv = m_dir.filePath(QStringLiteral("loudness.csv"));
    const QString wav = m_dir.filePath(QStringLiteral("decoded.wav"));
    const QJsonObject o = runJson({QStringLiteral("--in"), m_speech, QStringLiteral("--loudness"), csv,
                                   QStringLiteral("--wav"), wav});
    QVERIFY(!o.isEmpty());

    QByteArray sox;
    QVERIFY2(test::runTool(QStringLiteral("sox"), {m_speech, QStringLiteral("-n"), QStringLiteral("stats")}, &m_why, &sox),
             qPrintable(m_why));
    QVERIFY2(std::abs(o[QLatin1String("rms_dbfs")].toDouble() - soxStat(sox, QStringLiteral("RMS lev dB"))) <= 0.005 + 1e-9,
             sox.constData());
    QVERIFY2(std::abs(o[QLatin1String("peak_dbfs")].toDouble() - soxStat(sox, QStringLiteral("Pk lev dB"))) <= 0.005 + 1e-9,
             sox.constData());

    // Frames inside the first sentence and in the pauses (digital silence: -120 here, -inf or
    // a very low figure in sox).
    const QList<QList<double>> rows = csvRows(csv);
    QCOMPARE(rows.size(), qsizetype(std::ceil(o[QLatin1String("duration_s")].toDouble() * 100 - 1e-6)));
    for (const int frame : {55, 60, 73, 90, 121, 150, 10, 230}) {
        QByteArray part;
        QVERIFY2(test::runTool(QStringLiteral("sox"), {m_speech, QStringLiteral("-n"), QStringLiteral("trim"),
                                                       QString::number(frame * 0.01, 'f', 2), QStringLiteral("0.01"),
                                                       QStringLiteral("stats")}, &m_why, &part), qPrintable(m_why));
        const double soxDb = soxStat(part, QStringLiteral("RMS lev dB"));
        const double ours = rows[frame][1];
        QCOMPARE(rows[frame][0], frame * 0.01);
        if (std::isnan(soxDb) || soxDb < -119.0)  // sox prints -inf for digital silence
            QVERIFY2(ours <= -90.0, qPrintable(QStringLiteral("frame %1: %2 dBFS, sox silent").arg(frame).arg(ours)));
        else
            QVERIFY2(std::abs(ours - soxDb) <= 0.005 + 1e-9,
                     qPrintable(QStringLiteral("frame %1: %2 dBFS, sox %3").arg(frame).arg(ours).arg(soxDb)));
    }

    QByteArray ffmpeg;
    QVERIFY2(test::runTool(QStringLiteral("ffmpeg"), {QStringLiteral("-nostats"), QStringLiteral("-i"), m_speech,
                                                      QStringLiteral("-af"), QStringLiteral("ebur128"), QStringLiteral("-f"),
                                                      QStringLiteral("null"), QStringLiteral("-")}, &m_why, &ffmpeg),
             qPrintable(m_why));
    const auto i = QRegularExpression(QStringLiteral("Integrated loudness:\\s+I:\\s+(-?[0-9.]+) LUFS"))
                       .match(QString::fromUtf8(ffmpeg));
    QVERIFY2(i.hasMatch(), ffmpeg.right(800).constData());
    QVERIFY2(std::abs(o[QLatin1String("integrated_lufs")].toDouble() - i.captured(1).toDouble()) <= 0.05 + 1e-9,
             qPrintable(QStringLiteral("%1 LUFS, ffmpeg %2").arg(o[QLatin1String("integrated_lufs")].toDouble()).arg(i.captured(1))));

    QByteArray back;
    QVERIFY2(test::runTool(QStringLiteral("sox"), {wav, QStringLiteral("-n"), QStringLiteral("stats")}, &m_why, &back),
             qPrintable(m_why));
    QCOMPARE(soxStat(back, QStringLiteral("RMS lev dB")), soxStat(sox, QStringLiteral("RMS lev dB")));
    QCOMPARE(soxStat(back, QStringLiteral("Num samples")), soxStat(sox, QStringLiteral("Num samples")));
    audio::AudioDecoder a(m_speech), b(wav);
    std::vector<float> x, y;
    a.read(x, 1 << 24);
    b.read(y, 1 << 24);
    QVERIFY(x == y);
}

void TestAudioCli::voiceActivityMatchesSoxSilence()
{
    if (m_speech.isEmpty())
        AUBS_SKIP_UNLESS_CI(m_why);
    // The speech spans from the parts sox cut (speechWithPauses: pauses 0.5, 0.8, 1.0, 0.5 s).
    const QDir dir(m_dir.path());
    const double pauses[] = {0.5, 0.8, 1.0, 0.5};
    std::vector<std::pair<double, double>> expected;
    double t = 0.0;
    for (int i = 0; i < 3; ++i) {
        QByteArray d;
        QVERIFY2(test::runTool(QStringLiteral("soxi"), {QStringLiteral("-D"), dir.filePath(QStringLiteral("part%1.wav").arg(i))},
                               &m_why, &d), qPrintable(m_why));
        const double length = d.trimmed().toDouble();
        const double speech = length - pauses[i] - (i == 2 ? pauses[3] : 0.0);
        expected.emplace_back(t + pauses[i], t + pauses[i] + speech);
        t += length;
    }
    for (const bool fixed : {true, false}) {
        const QString eaf = dir.filePath(fixed ? QStringLiteral("fixed.eaf") : QStringLiteral("adaptive.eaf"));
        QStringList args = {QStringLiteral("--in"), m_speech, QStringLiteral("--vad"), eaf};
        if (fixed)
            args << QStringLiteral("--onset-db") << QStringLiteral("-50") << QStringLiteral("--release-db") << QStringLiteral("-50");
        const QJsonObject o = runJson(args);
        const annotation::AnnotationSet set = annotation::readEaf(eaf);
        const annotation::Tier *tier = set.tier(QStringLiteral("speech"));
        QVERIFY(tier);
        QCOMPARE(tier->size(), 3);
        QCOMPARE(o[QLatin1String("speech_intervals")].toArray().size(), 3);
        // sox's silence effect judges a 20 ms RMS window against the level, ours 10 ms frames:
        // the same boundaries to within 20 ms with sox's level; the adaptive default (here a
        // lower onset, -54.5 dBFS and so on) keeps a little more of the quiet ends: 50 ms.
        const double tolerance = fixed ? 0.020 : 0.050;
        for (int i = 0; i < 3; ++i) {
            const auto &a = tier->annotations()[size_t(i)];
            QCOMPARE(a.label, QStringLiteral("speech"));
            QVERIFY2(std::abs(a.start - expected[size_t(i)].first) <= tolerance
                         && std::abs(a.end - expected[size_t(i)].second) <= tolerance,
                     qPrintable(QStringLiteral("%1: speech %2-%3 s, sox %4-%5 s").arg(fixed ? "fixed" : "adaptive")
                                    .arg(a.start).arg(a.end).arg(expected[size_t(i)].first).arg(expected[size_t(i)].second)));
        }
    }
}

void TestAudioCli::timesAreOnTheVideoClock()
{
    if (m_speech.isEmpty())
        AUBS_SKIP_UNLESS_CI(m_why);
    const QDir dir(m_dir.path());
    const QString video = test::videoWithAudio(dir, QStringLiteral("v.mov"), m_speech, 0.040,
                                               QStringLiteral("pcm_s16le"), 6.0, &m_why);
    if (video.isEmpty())
        AUBS_SKIP_UNLESS_CI(m_why);
    const QString csv = dir.filePath(QStringLiteral("video.csv"));
    const QJsonObject plain = runJson({QStringLiteral("--in"), m_speech});
    const QJsonObject o = runJson({QStringLiteral("--in"), video, QStringLiteral("--loudness"), csv});
    QCOMPARE(o[QLatin1String("offset_to_video_s")].toDouble(), 0.040);
    QCOMPARE(csvRows(csv).first().first(), 0.040);
    const QJsonArray a = plain[QLatin1String("speech_intervals")].toArray();
    const QJsonArray b = o[QLatin1String("speech_intervals")].toArray();
    QCOMPARE(a.size(), b.size());
    for (qsizetype i = 0; i < a.size(); ++i)
        QVERIFY(std::abs(b[i][0].toDouble() - a[i][0].toDouble() - 0.040) < 1e-9);

    const test::CliRun inspect = test::runAubs({QStringLiteral("inspect"), QStringLiteral("--json"), video});
    QCOMPARE(inspect.exitCode, 0);
    const QJsonObject stream = QJsonDocument::fromJson(inspect.out).array()[0][QLatin1String("audio_streams")][0].toObject();
    QCOMPARE(stream[QLatin1String("codec")].toString(), QStringLiteral("pcm_s16le"));
    QCOMPARE(stream[QLatin1String("rate_hz")].toInt(), 48000);
    QCOMPARE(stream[QLatin1String("channels")].toInt(), 1);
    QCOMPARE(stream[QLatin1String("start_s")].toDouble(), 0.040);
    QVERIFY(stream[QLatin1String("duration_s")].toDouble() > 5.0);
}

void TestAudioCli::badInput()
{
    const QDir dir(m_dir.path());
    QString why;
    const QString silent = dir.filePath(QStringLiteral("silent.mp4"));
    if (!test::runTool(QStringLiteral("ffmpeg"), {QStringLiteral("-v"), QStringLiteral("error"), QStringLiteral("-y"),
                                                  QStringLiteral("-f"), QStringLiteral("lavfi"), QStringLiteral("-i"),
                                                  QStringLiteral("testsrc=size=64x48:rate=10:duration=1"), silent}, &why))
        AUBS_SKIP_UNLESS_CI(why);
    test::CliRun r = test::runAubs({QStringLiteral("audio"), QStringLiteral("--in"), silent});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("has no audio stream"), r.err.constData());

    if (m_speech.isEmpty())
        AUBS_SKIP_UNLESS_CI(m_why);
    const QByteArray before = [&] { QFile f(m_speech); f.open(QIODevice::ReadOnly); return f.readAll(); }();
    r = test::runAubs({QStringLiteral("audio"), QStringLiteral("--in"), m_speech, QStringLiteral("--wav"), m_speech});
    QCOMPARE(r.exitCode, 2);
    QFile f(m_speech);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), before);
    r = test::runAubs({QStringLiteral("audio"), QStringLiteral("--in"), m_speech, QStringLiteral("--onset-db"), QStringLiteral("12")});
    QCOMPARE(r.exitCode, 2);
}

QTEST_GUILESS_MAIN(TestAudioCli)
#include "test_audio_cli.moc"
