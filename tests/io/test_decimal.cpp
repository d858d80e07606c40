// parseDecimalFast against std::from_chars: the same float and the same end for every string the
// fast path takes, over random decimals of every length and exactly-halfway values (where a
// careless double-then-float conversion rounds the wrong way), and nullptr where it must defer.

#include "core/io/decimal.h"

#include <QTest>
#include <charconv>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

using namespace aubs;

namespace {

// Compares one string; counts what the fast path took.
bool sameAsFromChars(const std::string &s, int &taken)
{
    float fast = 0, slow = 0;
    const char *end = parseDecimalFast(s.data(), s.data() + s.size(), fast);
    if (!end)
        return true;
    ++taken;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), slow);
    if (r.ec != std::errc() || r.ptr != end || std::memcmp(&fast, &slow, sizeof fast) != 0) {
        qWarning("'%s': fast %.9g, from_chars %.9g", s.c_str(), double(fast), double(slow));
        return false;
    }
    return true;
}

}  // namespace

class TestDecimal : public QObject {
    Q_OBJECT
private slots:
    void typicalCells()
    {
        for (const char *s : {"0.0", "0", "1", "-0.0", "0.10259274", "0.098689795", "0.00086793816", "-1.25", "123.", ".5",
                              "0.1234567890123", "4.9999999"}) {
            int taken = 0;
            QVERIFY2(sameAsFromChars(s, taken), s);
            QCOMPARE(taken, 1);
        }
        float v = 1;
        QCOMPARE(parseDecimalFast("0.0,1", "0.0,1" + 5, v), "0.0,1" + 3);
        QCOMPARE(v, 0.0f);
    }

    void defersWhatItCannotDoExactly()
    {
        float v;
        for (const char *s : {"", "-", ".", "+1", "1e-05", "1E3", "inf", "nan", "0.1234567890123456",  // 16 digits
                              "1e400", "16777217",  // exactly halfway between the floats 16777216 and 16777218
                              "0.000000000000000000000000000000000000001"}) {  // below float's normal range
            QVERIFY2(parseDecimalFast(s, s + std::strlen(s), v) == nullptr, s);
        }
    }

    void randomDecimalsMatch()
    {
        std::mt19937_64 rng(52);
        std::uniform_int_distribution<int> decimals(0, 20);
        int taken = 0;
        for (int i = 0; i < 300000; ++i) {
            std::string s = std::to_string(rng() >> (rng() % 64));
            const int k = decimals(rng);
            if (k > 0) {
                while (int(s.size()) <= k)
                    s.insert(0, "0");
                s.insert(s.size() - size_t(k), ".");
            }
            if (i % 3 == 0)
                s.insert(0, "-");
            QVERIFY(sameAsFromChars(s, taken));
        }
        QVERIFY(taken > 100000);  // the test exercises the fast path, not only the deferrals
    }

    void halfwayValuesMatch()
    {
        // Values exactly between two neighbouring floats, and their closest decimals of 9 to 15
        // significant digits: the double they give may be the midpoint itself.
        std::mt19937 rng(24);
        int taken = 0;
        char buffer[64];
        for (int i = 0; i < 200000; ++i) {
            const float f = std::ldexp(float(rng() | 1u), -int(rng() % 60));
            const double mid = (double(f) + double(std::nextafter(f, INFINITY))) / 2;
            const int digits = 9 + i % 7;
            std::snprintf(buffer, sizeof buffer, "%.*f", std::max(0, digits - 1 - int(std::floor(std::log10(mid)))), mid);
            QVERIFY(sameAsFromChars(buffer, taken));
        }
        QVERIFY(taken > 1000);
    }
};

QTEST_GUILESS_MAIN(TestDecimal)
#include "test_decimal.moc"
