#pragma once
// Running mean and variance of a vector quantity, merged batch by batch with the parallel
// algorithm of Chan, Golub and LeVeque (1979): exact, in any batch order, and mergeable across
// processes (which MPI uses).
#include <cstddef>
#include <vector>

#include "core/span.hpp"

namespace lwrl {

class RunningMeanStd {
 public:
  explicit RunningMeanStd(std::size_t dim = 1) : mean_(dim, 0.0), m2_(dim, 0.0) {}
  std::size_t dim() const { return mean_.size(); }
  double count() const { return count_; }
  const std::vector<double>& mean() const { return mean_; }
  std::vector<double> var() const;  // population variance (1 before any data)

  // Adds `rows` samples stored row-major in x (rows x dim).
  void update(span<const float> x, std::size_t rows);
  // Merges statistics (count, mean, M2) gathered elsewhere.
  void merge(double count, const std::vector<double>& mean, const std::vector<double>& m2);
  const std::vector<double>& m2() const { return m2_; }

  // (x - mean) / sqrt(var + eps), clipped to [-clip, clip], in place on rows x dim.
  void normalize(span<float> x, double clip = 10.0, double eps = 1e-8) const;

 private:
  std::vector<double> mean_, m2_;
  double count_ = 0.0;
};

}  // namespace lwrl
