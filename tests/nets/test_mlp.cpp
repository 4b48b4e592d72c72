// Mlp: layer sizes from the config, a small last layer, bad sizes rejected.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "nets/mlp.hpp"

using namespace lwrl;
using V = std::vector<int>;

TEST(Mlp, LayerSizesAndSmallLastLayer) {
  torch::manual_seed(0);
  Mlp mlp(5, V{32, 32}, 2, "tanh", 0.01);
  ASSERT_EQ(mlp->layers().size(), 3u);
  EXPECT_EQ(mlp->layers()[1]->weight.sizes(), (std::vector<int64_t>{32, 32}));
  // Default init is U(+-1/sqrt(fan_in)); scaled by 0.01 the last layer stays within that bound.
  EXPECT_LE(mlp->layers()[2]->weight.abs().max().item<float>(), 0.01f / std::sqrt(32.f) + 1e-7f);
  EXPECT_EQ(mlp->forward(torch::randn({4, 5})).sizes(), (std::vector<int64_t>{4, 2}));
  EXPECT_THROW(Mlp(5, V{0}, 2), InputError);
}
