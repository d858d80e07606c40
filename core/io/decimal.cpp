#include "core/io/decimal.h"

#include <cstdint>
#include <cstring>

namespace aubs {

namespace {

constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr double kFloatMinNormal = 1.1754943508222875e-38;
constexpr double kFloatMax = 3.4028234663852886e+38;

}  // namespace

const char *parseDecimalFast(const char *p, const char *e, float &out)
{
    const bool negative = p < e && *p == '-';
    if (negative)
        ++p;
    const char *const start = p;
    std::uint64_t m = 0;
    int significant = 0;  // digits from the first non-zero one on
    for (; p < e && unsigned(*p - '0') < 10; ++p) {
        m = m * 10 + unsigned(*p - '0');
        significant += m != 0;
    }
    int decimals = 0;
    if (p < e && *p == '.') {
        const char *const fraction = ++p;
        for (; p < e && unsigned(*p - '0') < 10; ++p) {
            m = m * 10 + unsigned(*p - '0');
            significant += m != 0;
        }
        decimals = int(p - fraction);
        if (decimals == 0 && fraction - 1 == start)
            return nullptr;  // "." alone
    } else if (p == start) {
        return nullptr;  // no digits
    }
    if (significant > 15 || decimals > 22 || (p < e && (*p == 'e' || *p == 'E')))
        return nullptr;
    const double d = double(m) / kPow10[decimals];
    if (d != 0.0) {
        if (!(d >= kFloatMinNormal && d <= kFloatMax))
            return nullptr;
        // Exactly halfway between two floats: the 29 bits a float drops are 1 followed by zeros.
        std::uint64_t bits;
        std::memcpy(&bits, &d, sizeof bits);
        constexpr std::uint64_t dropped = (std::uint64_t(1) << 29) - 1, half = std::uint64_t(1) << 28;
        if ((bits & dropped) == half)
            return nullptr;
    }
    out = negative ? -float(d) : float(d);
    return p;
}

}  // namespace aubs
