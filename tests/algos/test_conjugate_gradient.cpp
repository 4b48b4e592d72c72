// Conjugate gradient on analytic SPD systems: solves to tolerance in at most n iterations.
#include <gtest/gtest.h>

#include "algos/conjugate_gradient.hpp"

using namespace lwrl;

TEST(ConjugateGradient, SolvesRandomSpdSystemsInAtMostNIterations) {
  torch::manual_seed(3);
  for (int n : {1, 2, 5, 12}) {
    const auto opts = torch::dtype(torch::kFloat64);
    const torch::Tensor M = torch::randn({n, n}, opts);
    const torch::Tensor A = M.matmul(M.t()) + 0.5 * torch::eye(n, opts);  // SPD
    const torch::Tensor b = torch::randn({n}, opts);
    int products = 0;
    const torch::Tensor x = conjugate_gradient(
        [&](const torch::Tensor& v) { ++products; return A.matmul(v); }, b, n, 1e-24);
    EXPECT_LE(products, n);
    const torch::Tensor exact = torch::linalg_solve(A, b.unsqueeze(1)).squeeze(1);
    EXPECT_LT((x - exact).abs().max().item<double>(), 1e-8 * (1 + exact.abs().max().item<double>()))
        << "n = " << n;
  }
}

TEST(ConjugateGradient, DiagonalSystemHandComputed) {
  const torch::Tensor d = torch::tensor({2.0, 4.0}, torch::kFloat64);
  const torch::Tensor b = torch::tensor({1.0, 1.0}, torch::kFloat64);
  const torch::Tensor x = conjugate_gradient([&](const torch::Tensor& v) { return d * v; }, b, 2);
  EXPECT_NEAR(x[0].item<double>(), 0.5, 1e-12);
  EXPECT_NEAR(x[1].item<double>(), 0.25, 1e-12);
}

TEST(ConjugateGradient, ZeroRightHandSideGivesZero) {
  const torch::Tensor b = torch::zeros({3}, torch::kFloat64);
  int products = 0;
  const torch::Tensor x =
      conjugate_gradient([&](const torch::Tensor& v) { ++products; return v; }, b, 10);
  EXPECT_EQ(products, 0);
  EXPECT_EQ(x.abs().sum().item<double>(), 0.0);
}
