// core/audio's decoder on real files made by espeak-ng, sox and ffmpeg: samples equal sox's own
// conversion, the stream's start time is kept against the video's (40 ms), seeking is
// sample-exact, channels are kept, and bad input gets a clear FileError.

#include "audio_fixtures.h"
#include "core/audio/audio_decoder.h"
#include "core/audio/wav_writer.h"
#include "core/io/file_error.h"
#include "test_support.h"

#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using namespace aubs;
using namespace aubs::audio;

namespace {

std::vector<float> decodeAll(AudioDecoder &d)
{
    std::vector<float> all;
    while (d.read(all, 65536) > 0) {
    }
    return all;
}

std::vector<float> rawFloats(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    const QByteArray b = f.readAll();
    std::vector<float> v(size_t(b.size()) / sizeof(float));
    std::memcpy(v.data(), b.constData(), v.size() * sizeof(float));
    return v;
}

// The lag (in samples) at which `needle` best matches `hay`, searched in [lo, hi].
int bestLag(const std::vector<float> &hay, const std::vector<float> &needle, int lo, int hi)
{
    int best = lo;
    double bestValue = -1e300;
    for (int k = lo; k <= hi; ++k) {
        double s = 0.0;
        for (size_t n = 0; n < needle.size(); n += 2) {
            const qint64 m = qint64(n) + k;
            if (m >= 0 && m < qint64(hay.size()))
                s += double(needle[n]) * hay[size_t(m)];
        }
        if (s > bestValue) {
            bestValue = s;
            best = k;
        }
    }
    return best;
}

QByteArray wavHeader(int rate, int channels, quint32 dataBytes)
{
    return audio::wavHeader(rate, channels, dataBytes, audio::WavSamples::Pcm16);
}

}  // namespace

class TestAudioDecoder : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void wavEqualsSox();
    void startTimeAgainstVideo_data();
    void startTimeAgainstVideo();
    void seekIsSampleExact_data();
    void seekIsSampleExact();
    void channelsKeptAndMixed();
    void badInput();
    void headerClaimingTenHoursIsStreamed();

private:
    QTemporaryDir m_dir;
    QString m_speech;  // 48 kHz mono speech with pauses
    QString m_why;
};

void TestAudioDecoder::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_speech = test::speechWithPauses(QDir(m_dir.path()), &m_why);
}

void TestAudioDecoder::wavEqualsSox()
{
    if (m_speech.isEmpty())
        AUBS_SKIP_UNLESS_CI(m_why);
    const QString raw = m_dir.filePath(QStringLiteral("speech.f32"));
    QVERIFY2(test::runTool(QStringLiteral("sox"), {m_speech, QStringLiteral("-t"), QStringLiteral("f32"), raw}, &m_why),
             qPrintable(m_why));
    const std::vector<float> sox = rawFloats(raw);
    AudioDecoder d(m_speech);
    QCOMPARE(d.sampleRate(), 48000);
    QCOMPARE(d.channels(), 1);
    QCOMPARE(d.info().codec, QStringLiteral("pcm_s16le"));
    const std::vector<float> got = decodeAll(d);
    QCOMPARE(got.size(), sox.size());
    QVERIFY(d.atEnd());
    for (size_t i = 0; i < got.size(); ++i)
        if (got[i] != sox[i])
            QFAIL(qPrintable(QStringLiteral("sample %1: %2, sox %3").arg(i).arg(got[i]).arg(sox[i])));
}

void TestAudioDecoder::startTimeAgainstVideo_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("codec");
    QTest::addColumn<double>("tolerance");  // seconds from 40 ms; negative: only ffmpeg's placement is checked
    // ffmpeg muxes AAC's 1,024 priming samples with a start 32 samples early (its own decoder
    // and ffprobe place the speech at 39.33 ms too); PCM is exact.
    QTest::newRow("mp4 aac") << QStringLiteral("v.mp4") << QStringLiteral("aac") << 0.001;
    QTest::newRow("mov pcm") << QStringLiteral("v.mov") << QStringLiteral("pcm_s16le") << 1.0 / 48000;
    QTest::newRow("mkv pcm") << QStringLiteral("v.mkv") << QStringLiteral("pcm_s16le") << 1.0 / 48000;
    // Opus in Matroska and MP3 in AVI lose the offset when ffmpeg muxes them (Opus's pre-skip,
    // AVI's missing start time): there the decoder must agree with ffmpeg's own placement.
    QTest::newRow("mkv opus") << QStringLiteral("o.mkv") << QStringLiteral("libopus") << -1.0;
    QTest::newRow("avi mp3") << QStringLiteral("v.avi") << QStringLiteral("libmp3lame") << -1.0;
}

// The speech starts 40 ms after the first video frame: wherever the decoder puts sample 0
// (offsetToVideo), the speech's first sample lands 40 ms after the video's start, and exactly
// where ffmpeg's own command line puts it (decoded with aresample=async=1:first_pts=0, which
// pads the audio to the container's time 0 from the frames' timestamps).
void TestAudioDecoder::startTimeAgainstVideo()
{
    QFETCH(QString, name);
    QFETCH(QString, codec);
    QFETCH(double, tolerance);
    if (m_speech.isEmpty())
        AUBS_SKIP_UNLESS_CI(m_why);
    const QDir dir(m_dir.path());
    const QString video = test::videoWithAudio(dir, name, m_speech, 0.040, codec, 6.0, &m_why);
    if (video.isEmpty())
        AUBS_SKIP_UNLESS_CI(m_why);
    const AudioProbe probe = probeAudio(video);
    QVERIFY(probe.hasVideo);
    QCOMPARE(probe.videoStartTime, 0.0);
    QCOMPARE(int(probe.streams.size()), 1);
    AudioDecoder d(video);
    QCOMPARE(d.sampleRate(), 48000);
    const std::vector<float> got = decodeAll(d);
    AudioDecoder ref(m_speech);
    const std::vector<float> speech = decodeAll(ref);
    const double speechStart = d.info().offsetToVideo + bestLag(got, speech, -4800, 4800) / 48000.0;
    if (tolerance > 0)
        QVERIFY2(std::abs(speechStart - 0.040) <= tolerance + 1e-9,
                 qPrintable(QStringLiteral("speech at %1 s on the video clock (offset %2)")
                                .arg(speechStart).arg(d.info().offsetToVideo)));

    const QString raw = dir.filePath(name + QStringLiteral(".f32"));
    QVERIFY2(test::runTool(QStringLiteral("ffmpeg"), {QStringLiteral("-v"), QStringLiteral("error"), QStringLiteral("-y"),
                                                      QStringLiteral("-i"), video, QStringLiteral("-map"), QStringLiteral("0:a"),
                                                      QStringLiteral("-af"), QStringLiteral("aresample=async=1:first_pts=0"),
                                                      QStringLiteral("-f"), QStringLiteral("f32le"), raw}, &m_why),
             qPrintable(m_why));
    const double ffmpegStart = bestLag(rawFloats(raw), speech, 0, 4800) / 48000.0;
    QVERIFY2(std::abs(speechStart - ffmpegStart) <= 1.0 / 48000 + 1e-9,
             qPrintable(QStringLiteral("speech at %1 s, ffmpeg puts it at %2 s").arg(speechStart).arg(ffmpegStart)));
}

void TestAudioDecoder::seekIsSampleExact_data()
{
    QTest::addColumn<QStringList>("codec");
    QTest::addColumn<QString>("name");
    QTest::addColumn<float>("tolerance");
    // PCM, FLAC and MP3 decode bit-exactly after a seek. AAC's and Opus's decoders carry float
    // state (filter memories) that a seek restarts: the same samples, equal to about 1e-7. (The
    // AAC file is encoded without perceptual noise substitution, whose noise the decoder draws
    // from a pseudo-random sequence that a seek enters at another place.)
    QTest::newRow("wav") << QStringList() << QString() << 0.0f;
    QTest::newRow("flac") << QStringList{QStringLiteral("-c:a"), QStringLiteral("flac")} << QStringLiteral("s.flac") << 0.0f;
    QTest::newRow("mp3") << QStringList{QStringLiteral("-c:a"), QStringLiteral("libmp3lame")} << QStringLiteral("s.mp3") << 0.0f;
    QTest::newRow("ogg opus") << QStringList{QStringLiteral("-c:a"), QStringLiteral("libopus")} << QStringLiteral("s.ogg") << 1e-5f;
    QTest::newRow("m4a aac") << QStringList{QStringLiteral("-c:a"), QStringLiteral("aac"), QStringLiteral("-aac_pns"), QStringLiteral("0")}
                             << QStringLiteral("s.m4a") << 1e-5f;
}

// Any position read after a seek equals the same position read straight through.
void TestAudioDecoder::seekIsSampleExact()
{
    QFETCH(QStringList, codec);
    QFETCH(QString, name);
    QFETCH(float, tolerance);
    if (m_speech.isEmpty())
        AUBS_SKIP_UNLESS_CI(m_why);
    const QString file = name.isEmpty() ? m_speech : test::convertAudio(QDir(m_dir.path()), name, m_speech, codec, &m_why);
    if (file.isEmpty())
        AUBS_SKIP_UNLESS_CI(m_why);
    AudioDecoder d(file);
    const std::vector<float> all = decodeAll(d);
    const qint64 n = qint64(all.size());
    QVERIFY(n > 48000);
    QRandomGenerator random(16);
    std::vector<qint64> targets = {0, 1, 1023, 1024, 1025, n / 2, n - 300};
    for (int i = 0; i < 20; ++i)
        targets.push_back(random.bounded(n - 300));
    for (qint64 t : targets) {
        d.seek(t);
        QCOMPARE(d.position(), t);
        std::vector<float> got;
        QCOMPARE(d.read(got, 300), qint64(300));
        for (int k = 0; k < 300; ++k)
            if (std::abs(got[size_t(k)] - all[size_t(t + k)]) > tolerance)
                QFAIL(qPrintable(QStringLiteral("seek to %1: sample %2 is %3, straight through %4")
                                     .arg(t).arg(t + k).arg(got[size_t(k)]).arg(all[size_t(t + k)])));
    }
    d.seek(n + 1000);  // past the end: nothing more
    std::vector<float> none;
    QCOMPARE(d.read(none, 100), qint64(0));
}

void TestAudioDecoder::channelsKeptAndMixed()
{
    if (m_speech.isEmpty())
        AUBS_SKIP_UNLESS_CI(m_why);
    // Left: the speech; right: the speech at half level, inverted.
    const QString stereo = m_dir.filePath(QStringLiteral("stereo.wav"));
    QVERIFY2(test::runTool(QStringLiteral("sox"), {QStringLiteral("-D"), m_speech, stereo, QStringLiteral("remix"), QStringLiteral("1"),
                                                   QStringLiteral("1v-0.5")}, &m_why), qPrintable(m_why));
    AudioDecoder mono(m_speech);
    const std::vector<float> m = decodeAll(mono);
    AudioDecoder d(stereo);
    QCOMPARE(d.channels(), 2);
    const std::vector<float> s = decodeAll(d);
    QCOMPARE(s.size(), 2 * m.size());
    std::vector<float> mixed(m.size());
    mixToMono(s.data(), qint64(m.size()), 2, mixed.data());
    for (size_t i = 0; i < m.size(); i += 97) {
        QCOMPARE(s[2 * i], m[i]);
        QVERIFY(std::abs(s[2 * i + 1] + 0.5f * m[i]) <= 1.0f / 32768 + 1e-7f);
        QVERIFY(std::abs(mixed[i] - 0.5f * (s[2 * i] + s[2 * i + 1])) < 1e-7f);
    }
}

void TestAudioDecoder::badInput()
{
    const QDir dir(m_dir.path());
    auto expectError = [](const QString &path, const QString &fragment) {
        try {
            AudioDecoder d(path);
            std::vector<float> out;
            d.read(out, 1000);
            QFAIL(qPrintable(QStringLiteral("no error for ") + path));
        } catch (const FileError &e) {
            QVERIFY2(e.path() == path && e.message().contains(fragment), qPrintable(e.toString()));
        }
    };
    expectError(dir.filePath(QStringLiteral("absent.wav")), QStringLiteral("no such file"));

    QFile text(dir.filePath(QStringLiteral("notes.wav")));
    QVERIFY(text.open(QIODevice::WriteOnly));
    text.write("these are not samples\n");
    text.close();
    expectError(text.fileName(), QStringLiteral("FFmpeg"));

    QFile rateZero(dir.filePath(QStringLiteral("rate0.wav")));
    QVERIFY(rateZero.open(QIODevice::WriteOnly));
    rateZero.write(wavHeader(0, 1, 2000) + QByteArray(2000, '\0'));
    rateZero.close();
    try {
        AudioDecoder d(rateZero.fileName());
        QFAIL("a sample rate of 0 was accepted");
    } catch (const FileError &e) {
        QVERIFY2(e.message().contains(QStringLiteral("sample rate")) || e.message().contains(QStringLiteral("FFmpeg")),
                 qPrintable(e.toString()));
    }

    QFile empty(dir.filePath(QStringLiteral("empty.wav")));  // a valid header, no samples
    QVERIFY(empty.open(QIODevice::WriteOnly));
    empty.write(wavHeader(48000, 1, 0));
    empty.close();
    {
        AudioDecoder d(empty.fileName());
        std::vector<float> out;
        QCOMPARE(d.read(out, 1000), qint64(0));
        QVERIFY(d.atEnd());
    }

    QString why;
    const QString silentVideo = dir.filePath(QStringLiteral("silent.mp4"));
    if (!test::runTool(QStringLiteral("ffmpeg"), {QStringLiteral("-v"), QStringLiteral("error"), QStringLiteral("-y"),
                                                  QStringLiteral("-f"), QStringLiteral("lavfi"), QStringLiteral("-i"),
                                                  QStringLiteral("testsrc=size=64x48:rate=10:duration=1"),
                                                  QStringLiteral("-c:v"), QStringLiteral("libx264"), silentVideo}, &why))
        AUBS_SKIP_UNLESS_CI(why);
    QVERIFY(probeAudio(silentVideo).streams.empty());
    expectError(silentVideo, QStringLiteral("no audio stream"));

    // A truncated file decodes what it has and ends, without a crash.
    if (m_speech.isEmpty())
        AUBS_SKIP_UNLESS_CI(m_why);
    const QString m4a = test::convertAudio(dir, QStringLiteral("cut.mkv"), m_speech,
                                           {QStringLiteral("-c:a"), QStringLiteral("aac")}, &why);
    if (m4a.isEmpty())
        AUBS_SKIP_UNLESS_CI(why);
    QFile cut(m4a);
    QVERIFY(cut.open(QIODevice::ReadWrite));
    cut.resize(cut.size() / 2);
    cut.close();
    AudioDecoder d(m4a);
    std::vector<float> out;
    while (d.read(out, 65536) > 0) {
    }
    QVERIFY(d.atEnd());
    QVERIFY(out.size() > 10000 && double(out.size()) < 0.8 * d.info().duration * 48000);
}

// A WAV header that claims 10 hours (3.5 GB of samples) over one second of data: the decoder
// reads it block by block without allocating from the claim, and ends where the data ends
// (FFmpeg bounds the duration by the file's size).
void TestAudioDecoder::headerClaimingTenHoursIsStreamed()
{
    const quint32 claimed = 10u * 3600u * 48000u * 2u;
    QFile f(m_dir.filePath(QStringLiteral("tenhours.wav")));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(wavHeader(48000, 1, claimed) + QByteArray(96000, '\x10'));
    f.close();
    AudioDecoder d(f.fileName());
    std::vector<float> block;
    qint64 total = 0;
    while (const qint64 n = d.read(block, 4800)) {
        total += n;
        QVERIFY(block.size() <= 4800);
        block.clear();
    }
    QCOMPARE(total, qint64(48000));
}

QTEST_GUILESS_MAIN(TestAudioDecoder)
#include "test_audio_decoder.moc"
