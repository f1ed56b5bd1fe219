// Tests of format_inp_number: at most 20 characters, exact where the shortest
// round trip fits, and the stated precision where it does not.
#include "femesh/io/format_inp_number.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

namespace femesh {
namespace {

std::string format(double x) {
  char buf[kInpMaxNumberChars];
  return std::string(buf, format_inp_number(x, buf));
}

// Significant digits of a formatted number (leading zeros excluded).
int significant_digits(const std::string& s) {
  int digits = 0;
  bool leading = true;
  for (char c : s) {
    if (c == 'e') break;
    if (c < '0' || c > '9') continue;
    if (leading && c == '0') continue;
    leading = false;
    ++digits;
  }
  return std::max(digits, 1);
}

// Length of the shortest round-trip form with a compact exponent.
size_t shortest_compact_length(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), x);
  std::string s(buf, r.ptr);
  if (const size_t e = s.find('e'); e != std::string::npos) {
    std::string exp = s.substr(e + 1);
    const bool negative = exp[0] == '-';
    if (exp[0] == '+' || exp[0] == '-') exp.erase(0, 1);
    while (exp.size() > 1 && exp[0] == '0') exp.erase(0, 1);
    s = s.substr(0, e + 1) + (negative ? "-" : "") + exp;
  }
  return s.size();
}

double parse(const std::string& s) {
  // strtod, as CalculiX's Fortran reader and most tools do it.
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  EXPECT_EQ(*end, '\0') << s;
  return v;
}

TEST(IoInpNumber, SimpleValues) {
  EXPECT_EQ(format(0.0), "0");
  EXPECT_EQ(format(-0.0), "-0");
  EXPECT_EQ(format(1.0), "1");
  EXPECT_EQ(format(-12.5), "-12.5");
  EXPECT_EQ(format(0.1), "0.1");
  EXPECT_EQ(format(1e-5), "1e-5");
  EXPECT_EQ(format(1.5e300), "1.5e300");
  EXPECT_EQ(format(123456789.0), "123456789");
  EXPECT_EQ(format(1e22), "1e22");
}

TEST(IoInpNumber, ExtremeValuesFit) {
  for (double x :
       {std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
        std::numeric_limits<double>::min(), -std::numeric_limits<double>::min(),
        std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::denorm_min(),
        -1.2345678901234567e-300, -9.999999999999999e299, 0.1 + 0.2}) {
    const std::string s = format(x);
    EXPECT_LE(s.size(), kInpMaxNumberChars) << s;
    const double back = parse(s);
    EXPECT_LE(std::abs(back - x), 5e-13 * std::abs(x)) << s;
  }
}

// Many random doubles of every magnitude and sign: each fits in 20 characters,
// reads back exactly when the shortest round trip fits (always for
// 0.1 <= |x| < 1e16), and otherwise within half a unit of its last digit:
// relative error <= 5e-13 always (13 digits), <= 1e-15 for 0.01 <= |x| < 1e16.
TEST(IoInpNumber, RandomDoublesRoundTrip) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> mantissa(1.0, 10.0);
  std::uniform_int_distribution<int> exponent(-320, 308);
  size_t num_exact = 0, num_fallback = 0;
  double worst = 0;
  for (int i = 0; i < 400000; ++i) {
    double x = 0;
    switch (i % 4) {
      case 0:  // any bit pattern that is a finite double
        do {
          x = std::bit_cast<double>(rng());
        } while (!std::isfinite(x));
        break;
      case 1:  // any magnitude
        x = mantissa(rng) * std::pow(10.0, exponent(rng));
        break;
      case 2:  // coordinates in mm or m
        x = std::uniform_real_distribution<double>(-500.0, 500.0)(rng) *
            std::pow(10.0, -static_cast<int>(rng() % 7));
        break;
      default:  // near zero
        x = std::uniform_real_distribution<double>(-1e-3, 1e-3)(rng);
        break;
    }
    if (!std::isfinite(x)) continue;  // 9.9e308 overflows
    if (rng() % 2 == 0) x = -x;
    const std::string s = format(x);
    ASSERT_LE(s.size(), kInpMaxNumberChars) << s;
    ASSERT_EQ(s.find_first_not_of("0123456789.e-"), std::string::npos) << s;
    const double back = parse(s);
    if (shortest_compact_length(x) <= kInpMaxNumberChars) {
      ASSERT_EQ(back, x) << s;
      ++num_exact;
      continue;
    }
    ++num_fallback;
    const int p = significant_digits(s);  // trailing zeros are not shown: p may undercount
    const double bound = 0.5 * std::pow(10.0, 1 - p) + 0x1p-52;
    const double a = std::abs(x);
    const double relative = std::abs(back - x) / a;
    worst = std::max(worst, relative);
    ASSERT_LE(relative, bound) << s << " for " << x;
    ASSERT_LE(relative, 5e-13) << s << " for " << x;
    if (a >= 0.01 && a < 1e16) ASSERT_LE(relative, 1e-15) << s << " for " << x;
    if (a >= 0.1 && a < 1e16) ADD_FAILURE() << "expected exact in [0.1, 1e16): " << s;
  }
  EXPECT_GT(num_exact, 0u);
  EXPECT_GT(num_fallback, 0u);
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::printf("%zu exact, %zu rounded, worst relative error %.3g\n", num_exact, num_fallback,
              worst);
}

}  // namespace
}  // namespace femesh
