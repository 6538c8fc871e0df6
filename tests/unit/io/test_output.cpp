// CSV number formatting: appendNumber must write exactly what printf("%.10g") writes.
#include <gtest/gtest.h>

#include <charconv>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

#include "fixtures.hpp"
#include "rnsim/io/output.hpp"

namespace {
std::string reference(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
std::string fast(double v) {
  std::string s;
  rnsim::appendNumber(s, v);
  return s;
}
}  // namespace

TEST(Output, AppendNumberIsPrintfTenDigitsOnSpecialValues) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double v : {0.0, -0.0, 1.0, -1.0, 0.5, 1500.0, 1e10, 9999999999.0, 99999999995.0, 9999999999.5, 1e-4,
                   0.99999999995, 0.000123456789012, 1e-5, 123456789012345.0, 1e300, 1e-300, 5e-324, 1.7e308,
                   2.5e-310, 0.1, 0.2, 0.3, 1.0 / 3.0, 2.0 / 3.0, 12345678905.0, 1.0000000005, 180.0 / M_PI, inf,
                   -inf, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_EQ(fast(v), reference(v)) << v;
}

// Random doubles over the whole exponent range, values with few digits, and values a hair
// from the rounding ties of the 10th digit (where a fast path could go wrong).
TEST(Output, AppendNumberIsPrintfTenDigitsOnMillionsOfValues) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> mant(1.0, 10.0), expo(-330, 310);
  std::uniform_int_distribution<long long> digits(1, 99999999999LL);
  long checked = 0;
  for (int i = 0; i < 1000000; ++i) {
    const double v = (i % 2 ? -1 : 1) * mant(rng) * std::pow(10.0, std::floor(expo(rng)));
    ASSERT_EQ(fast(v), reference(v)) << i;
    ++checked;
  }
  for (int i = 0; i < 500000; ++i) {  // 11-digit decimals (ties at the 10th digit) and neighbours
    const double base = static_cast<double>(digits(rng)) * std::pow(10.0, static_cast<int>(rng() % 30) - 15);
    for (double v : {base, std::nextafter(base, 0.0), std::nextafter(base, 1e308)}) {
      ASSERT_EQ(fast(v), reference(v)) << v;
      ++checked;
    }
  }
  for (int i = 0; i < 200000; ++i) {  // bit patterns: every kind of double
    const unsigned long long bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    ASSERT_EQ(fast(v), reference(v)) << bits;
    ++checked;
  }
  EXPECT_EQ(checked, 1000000 + 1500000 + 200000);
}

// Defect 6 of the foundation issue: the report's columns stay aligned for phase and
// controller names longer than the default widths.
TEST(Output, ReportColumnsAlignForLongNames) {
  using namespace rnsim;
  Plan plan;
  plan.name = "long";
  plan.model = rnsim_test::paperModel();
  SimResult r;
  PhaseReport a, b;
  a.name = "approach_the_target";
  a.controller = "split_ptp";
  b.name = "II";
  b.controller = "a_very_long_controller_name";
  r.phases = {a, b};
  const std::string text = formatReport(plan, r);
  std::vector<std::string> lines;
  for (size_t p = 0, q; (q = text.find('\n', p)) != std::string::npos; p = q + 1) lines.push_back(text.substr(p, q - p));
  ASSERT_GE(lines.size(), 5u);
  const size_t col = lines[1].find("t [s]");  // header line (after the title)
  ASSERT_NE(col, std::string::npos);
  EXPECT_EQ(lines[3].find("0-0"), col) << lines[3];
  EXPECT_EQ(lines[4].find("0-0"), col) << lines[4];
  EXPECT_EQ(lines[1].find("controller"), lines[4].find("a_very_long_controller_name"));
}
