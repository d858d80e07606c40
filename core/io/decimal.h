#pragma once
// A fast path for the decimals that blend-shape files are made of ("0.0", "0.098689795",
// "-1.25"): the same float std::from_chars gives (correctly rounded), about a third faster,
// because float files parse ~60 million such cells per dataset. Why it is exact:
// - at most 15 significant digits, so the digits m are exact in a double, and at most 22
//   decimals, so 10^k is exact too; m / 10^k is then one correctly rounded double division;
// - rounding that double to float gives the correctly rounded float unless the double is exactly
//   halfway between two floats (then the true value may lie on either side): that case, and
//   anything else (exponents, inf, nan, '+', more digits, results outside float's normal
//   range), returns nullptr and the caller uses std::from_chars.

namespace aubs {

// Parses [-]digits[.digits] at the start of [p, e); returns the end of the number, or nullptr
// when the fast path does not apply (out is then unspecified).
const char *parseDecimalFast(const char *p, const char *e, float &out);

}  // namespace aubs
