// TimeHistogram (framework/core/time_histogram.hpp): percentiles within 0.25 % of the exact
// nearest-rank ones for samples spread over five decades, the largest sample exact, fixed memory
// for any number of samples, the ends (0, NaN, above the last bin) counted, not lost.
#include "framework/core/time_histogram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

using hanav::framework::TimeHistogram;

double exact(std::vector<double> v, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

TEST(TimeHistogram, PercentilesAreWithinAQuarterPercentOfTheExactOnes) {
  std::mt19937 rng(7);
  std::lognormal_distribution<double> ms(std::log(2.0), 1.5);  // 2 ms median, long tail
  TimeHistogram h;
  std::vector<double> samples;
  for (int i = 0; i < 100000; ++i) {
    const double x = std::clamp(ms(rng), 0.002, 20000.0);
    samples.push_back(x);
    h.add(x);
  }
  EXPECT_EQ(h.count(), 100000u);
  EXPECT_EQ(h.max(), *std::max_element(samples.begin(), samples.end()));
  for (const double q : {0.0, 0.01, 0.5, 0.9, 0.99, 0.999, 1.0}) {
    const double e = exact(samples, q);
    EXPECT_NEAR(h.percentile(q), e, 0.0026 * e) << "q = " << q;
  }
}

TEST(TimeHistogram, EndsAndEmpty) {
  TimeHistogram h;
  EXPECT_EQ(h.percentile(0.5), 0.0) << "no samples";
  h.add(0.0);
  h.add(std::nan(""));
  h.add(-1.0);
  h.add(1e9);  // beyond the last bin: counted there, the max exact
  EXPECT_EQ(h.count(), 4u);
  EXPECT_LE(h.percentile(0.5), 1e-3);
  EXPECT_EQ(h.percentile(1.0), 1e9) << "the largest bin is clamped to the largest sample";
  EXPECT_EQ(h.max(), 1e9);
  EXPECT_EQ(sizeof(TimeHistogram), sizeof(std::uint64_t) * 3420 + sizeof(std::uint64_t) + sizeof(double));
  EXPECT_LE(h.percentile(std::nan("")), 1e-3) << "a NaN quantile is the smallest";
  TimeHistogram s;
  s.add(20000.0);  // 20 s: inside the last regular bin, not the overflow one
  s.add(20000.0);
  s.add(1e9);  // in the overflow bin: were 20 s there too, the median would be clamped to 1e9
  EXPECT_NEAR(s.percentile(0.5), 20000.0, 0.0026 * 20000.0);
}

}  // namespace
