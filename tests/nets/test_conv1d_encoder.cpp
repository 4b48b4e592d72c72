// Conv1dEncoder: same padding keeps the cell count, and convolution commutes with shifts away
// from the zero-padded borders (translation equivariance).
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "nets/conv1d_encoder.hpp"

using namespace lwrl;
using V = std::vector<int>;

TEST(Conv1dEncoder, SamePaddingKeepsCells) {
  torch::set_num_threads(1);
  Conv1dEncoder enc(3, V{16, 16, 8}, V{5, 5, 5});
  const auto y = enc->forward(torch::randn({2, 3, 40}));
  EXPECT_EQ(y.sizes(), (std::vector<int64_t>{2, 8, 40}));
  EXPECT_EQ(enc->out_channels(), 8);
  EXPECT_EQ(enc->receptive_radius(), 6);
}

TEST(Conv1dEncoder, ShiftInShiftOutAwayFromBorders) {
  torch::set_num_threads(1);
  torch::manual_seed(3);
  Conv1dEncoder enc(3, V{6, 5, 4}, V{3, 5, 7});
  const int64_t n = 60, shift = 7, r = enc->receptive_radius();
  const auto x = torch::randn({1, 3, n});
  const auto xs = torch::roll(x, {shift}, {2});  // xs[i + shift] = x[i]
  torch::NoGradGuard ng;
  const auto y = enc->forward(x), ys = enc->forward(xs);
  // Cells whose receptive field lies inside the road in both inputs.
  const auto a = y.slice(2, r, n - r - shift);
  const auto b = ys.slice(2, r + shift, n - r);
  EXPECT_TRUE(torch::allclose(a, b, 1e-5, 1e-6)) << (a - b).abs().max().item<float>();
  // ... while at the border the zero padding breaks the symmetry.
  EXPECT_FALSE(torch::allclose(y.slice(2, 0, 1), ys.slice(2, shift, shift + 1), 1e-5, 1e-6));
}

TEST(Conv1dEncoder, RejectsBadLayerLists) {
  EXPECT_THROW(Conv1dEncoder(3, V{16, 8}, V{5}), InputError);
  EXPECT_THROW(Conv1dEncoder(3, V{16}, V{4}), InputError);  // even kernel: no same padding
  EXPECT_THROW(Conv1dEncoder(3, V{16}, V{5}, "softplus"), InputError);
}
