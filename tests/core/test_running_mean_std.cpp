// RunningMeanStd against a two-pass mean and variance over the same data.
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "core/running_mean_std.hpp"

using namespace lwrl;

TEST(RunningMeanStd, MatchesTwoPassStatisticsOverUnevenBatches) {
  Rng rng(7);
  const std::size_t dim = 3;
  std::vector<float> all;
  RunningMeanStd rms(dim);
  for (std::size_t rows : {1u, 5u, 17u, 2u, 100u}) {
    std::vector<float> batch(rows * dim);
    for (std::size_t i = 0; i < batch.size(); ++i)
      batch[i] = static_cast<float>(rng.normal(3.0 * (i % dim), 1.0 + i % dim));
    rms.update(batch, rows);
    all.insert(all.end(), batch.begin(), batch.end());
  }
  const std::size_t n = all.size() / dim;
  EXPECT_DOUBLE_EQ(rms.count(), static_cast<double>(n));
  for (std::size_t j = 0; j < dim; ++j) {
    double mean = 0;
    for (std::size_t r = 0; r < n; ++r) mean += all[r * dim + j];
    mean /= n;
    double var = 0;
    for (std::size_t r = 0; r < n; ++r) var += (all[r * dim + j] - mean) * (all[r * dim + j] - mean);
    var /= n;
    EXPECT_NEAR(rms.mean()[j], mean, 1e-9);
    EXPECT_NEAR(rms.var()[j], var, 1e-9);
  }
}

TEST(RunningMeanStd, NormalizeCentresAndScales) {
  RunningMeanStd rms(1);
  std::vector<float> x{1, 3};  // mean 2, var 1
  rms.update(x, 2);
  std::vector<float> y{2, 3, 100};
  rms.normalize(y, 5.0, 0.0);
  EXPECT_FLOAT_EQ(y[0], 0.0f);
  EXPECT_FLOAT_EQ(y[1], 1.0f);
  EXPECT_FLOAT_EQ(y[2], 5.0f);  // clipped
}

TEST(RunningMeanStd, VarianceIsOneBeforeData) {
  RunningMeanStd rms(2);
  EXPECT_EQ(rms.var(), (std::vector<double>{1.0, 1.0}));
}
