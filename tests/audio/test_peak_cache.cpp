// The peak cache against a brute-force min/max over the samples themselves, at every zoom from
// below one base block per column to the whole file in a few columns, and on a real decoded file.

#include "audio_fixtures.h"
#include "core/audio/audio_decoder.h"
#include "core/audio/peak_cache.h"
#include "test_support.h"

#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using namespace aubs::audio;

class TestPeakCache : public QObject {
    Q_OBJECT
private slots:
    void envelopeMatchesBruteForce();
    void levelsAndBounds();
    void decodedFile();
};

namespace {

// Brute force over the samples of a column, widened to the cache's block edges at the level it
// uses (a column's envelope may include up to one block beyond each of its ends).
void bruteForce(const std::vector<float> &x, double from, double to, qint64 block, float &lo, float &hi)
{
    const qint64 a = std::max<qint64>(0, qint64(std::floor(std::max(0.0, from) / block)) * block);
    const qint64 b = std::min<qint64>(qint64(x.size()), qint64(std::ceil(to / block)) * block);
    lo = 1.0f;
    hi = -1.0f;
    for (qint64 i = a; i < b; ++i) {
        lo = std::min(lo, x[size_t(i)]);
        hi = std::max(hi, x[size_t(i)]);
    }
}

}  // namespace

void TestPeakCache::envelopeMatchesBruteForce()
{
    QRandomGenerator random(7);
    std::vector<float> x(1'000'003);
    for (size_t i = 0; i < x.size(); ++i)  // bursts of a tone in noise: peaks that move per block
        x[i] = float(0.8 * std::sin(i * 0.01) * (((i / 5000) % 3) == 0) + 0.05 * (random.generateDouble() - 0.5));
    PeakCache cache;
    cache.build(x.data(), qint64(x.size()), 48000);
    QCOMPARE(cache.sampleCount(), qint64(x.size()));
    for (const double spc : {10.0, 64.0, 100.0, 333.3, 4096.0, 50000.0, 400000.0}) {
        const int columns = 300;
        std::vector<float> lo(columns), hi(columns);
        const double first = 12345.6;
        cache.envelope(first, spc, columns, lo.data(), hi.data());
        int level = 0;
        while (level + 1 < cache.levelCount() && cache.blockSize(level + 1) * 4.0 <= spc)
            ++level;
        for (int c = 0; c < columns; ++c) {
            float l, h;
            bruteForce(x, first + c * spc, first + (c + 1) * spc, cache.blockSize(level), l, h);
            if (l > h) {
                QVERIFY(lo[size_t(c)] > hi[size_t(c)]);
                continue;
            }
            QVERIFY2(std::abs(lo[size_t(c)] - l) <= 1.0f / 32767 && std::abs(hi[size_t(c)] - h) <= 1.0f / 32767,
                     qPrintable(QStringLiteral("%1 samples per column, column %2: %3..%4, brute force %5..%6")
                                    .arg(spc).arg(c).arg(lo[size_t(c)]).arg(hi[size_t(c)]).arg(l).arg(h)));
        }
    }
}

void TestPeakCache::levelsAndBounds()
{
    std::vector<float> x(64 * 4 * 4 * 4 + 5, 0.25f);
    x[100] = -0.5f;
    x[x.size() - 1] = 1.5f;  // clipped to full scale
    PeakCache cache;
    cache.build(x.data(), qint64(x.size()), 8000);
    QCOMPARE(cache.level(0).size(), size_t(4096 / 64 + 1));  // 64 full blocks and the partial last one
    QCOMPARE(cache.levelCount(), 5);                        // 65, 17, 5, 2, 1 blocks
    QCOMPARE(int(cache.level(cache.levelCount() - 1).size()), 1);
    float lo, hi;
    cache.envelope(0, double(x.size()), 1, &lo, &hi);
    QCOMPARE(lo, std::lround(-0.5f * 32767.0f) / 32767.0f);  // 16-bit quantisation
    QCOMPARE(hi, 1.0f);
    cache.envelope(-500, 100, 1, &lo, &hi);  // before the audio: nothing
    QVERIFY(lo > hi);
    cache.envelope(double(x.size()) + 10, 100, 1, &lo, &hi);  // after it
    QVERIFY(lo > hi);
    PeakCache empty;
    empty.build(nullptr, 0, 48000);
    empty.envelope(0, 10, 1, &lo, &hi);
    QVERIFY(lo > hi);
}

void TestPeakCache::decodedFile()
{
    QTemporaryDir dir;
    QString why;
    const QString speech = aubs::test::speechWithPauses(QDir(dir.path()), &why);
    if (speech.isEmpty())
        AUBS_SKIP_UNLESS_CI(why);
    AudioDecoder d(speech);
    std::vector<float> x;
    d.read(x, 1 << 24);
    d.seek(0);
    PeakCache cache;
    double reported = 0.0;
    cache.build(d, [&](double s) { reported = s; return true; });
    QCOMPARE(cache.sampleCount(), qint64(x.size()));
    QVERIFY(reported > 0.0);
    float lo, hi;
    cache.envelope(0, double(x.size()), 1, &lo, &hi);
    QCOMPARE(hi, std::lround(*std::max_element(x.begin(), x.end()) * 32767.0f) / 32767.0f);
    // Cancelling stops the build.
    d.seek(0);
    QVERIFY_THROWS_EXCEPTION(Cancelled, cache.build(d, [](double) { return false; }));
}

QTEST_GUILESS_MAIN(TestPeakCache)
#include "test_peak_cache.moc"
