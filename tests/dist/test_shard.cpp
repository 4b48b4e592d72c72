// A rank's share of the batch (core/torch/shard.hpp) against the same computation on the whole
// batch in one process: global rows, means, standardisation, variance and summed gradients.
// Each check runs on one process, on 2 and 3 rank threads and, under mpiexec, on the MPI world.
#include <gtest/gtest.h>

#include "core/torch/shard.hpp"
#include "tests/dist/ranks.hpp"

using namespace lwrl;
using lwrl::testing::on_every_world;

namespace {
constexpr int64_t kT = 5, kSlotsPerRank = 3;

struct RankRows {
  Shard shard;
  torch::Tensor global, local;  // a known per-row quantity: all rows, and this rank's rows
};

RankRows make_setup(dist::Communicator& w) {
  const int64_t n_total = kSlotsPerRank * w.size();
  RankRows s;
  s.shard = Shard::of_batch(w, kT, kSlotsPerRank, n_total, kSlotsPerRank * w.rank());
  s.global = torch::sin(torch::arange(kT * n_total, torch::kFloat32) * 0.7) * 3.0 + 1.0;
  s.local = s.shard.distributed() ? s.global.index_select(0, s.shard.global_index) : s.global;
  return s;
}
}  // namespace

TEST(Shard, GlobalRowsAreTimeMajorSlotsOfThisRank) {
  on_every_world([](dist::Communicator& w) {
    const RankRows s = make_setup(w);
    EXPECT_EQ(s.shard.global_rows, kT * kSlotsPerRank * w.size());
    if (!s.shard.distributed()) return;
    const int64_t n_total = kSlotsPerRank * w.size();
    ASSERT_EQ(s.shard.global_index.numel(), kT * kSlotsPerRank);
    for (int64_t t = 0; t < kT; ++t)
      for (int64_t i = 0; i < kSlotsPerRank; ++i)
        EXPECT_EQ(s.shard.global_index[t * kSlotsPerRank + i].item<int64_t>(),
                  t * n_total + kSlotsPerRank * w.rank() + i);
  });
}

TEST(Shard, SelectAndEveryKthPartitionTheGlobalRows) {
  on_every_world([](dist::Communicator& w) {
    const RankRows s = make_setup(w);
    // Every global row of a minibatch is held by exactly one rank.
    const torch::Tensor idx =
        torch::tensor({0, 7, 3, 14, 2, 9}, torch::kLong) % s.shard.global_rows;
    const torch::Tensor mine = s.shard.select(idx);
    EXPECT_EQ(static_cast<int64_t>(s.shard.total(static_cast<double>(mine.numel()))), idx.numel());
    if (s.shard.distributed())  // the local rows point at the right global rows, in order
      for (int64_t k = 0; k < mine.numel(); ++k) {
        const int64_t g = s.shard.global_index[mine[k].item<int64_t>()].item<int64_t>();
        EXPECT_TRUE((idx == g).any().item<bool>());
      }
    int64_t count = 0;
    const torch::Tensor kth = s.shard.every_kth(4, &count);
    EXPECT_EQ(count, (s.shard.global_rows + 3) / 4);
    EXPECT_EQ(static_cast<int64_t>(s.shard.total(static_cast<double>(kth.numel()))), count);
    EXPECT_NEAR(s.shard.total(s.shard.mean(s.local.index_select(0, kth), count).item<double>()),
                s.global.index_select(0, torch::arange(0, s.shard.global_rows, 4))
                    .mean()
                    .item<double>(),
                1e-5);
  });
}

TEST(Shard, MeansVarianceAndStandardisationAreThoseOfTheWholeBatch) {
  on_every_world([](dist::Communicator& w) {
    const RankRows s = make_setup(w);
    EXPECT_NEAR(s.shard.total(s.shard.mean(s.local).item<double>()), s.global.mean().item<double>(),
                1e-5);
    EXPECT_NEAR(s.shard.variance(s.local), s.global.var().item<double>(), 1e-4);
    const torch::Tensor z = s.shard.standardize(s.local, s.shard.global_rows);
    const torch::Tensor zg = (s.global - s.global.mean()) / (s.global.std() + 1e-8);
    const torch::Tensor expected =
        s.shard.distributed() ? zg.index_select(0, s.shard.global_index) : zg;
    EXPECT_LT((z - expected).abs().max().item<double>(), 1e-5);
  });
}

TEST(Shard, SummedGradientIsTheGradientOfTheBatchMeanPlusOnceTheRegulariser) {
  on_every_world([](dist::Communicator& comm) {
    const RankRows s = make_setup(comm);
    torch::Tensor theta = torch::full({2}, 0.5, torch::requires_grad());
    // L = mean_rows(theta0 q + theta1 q^2) + theta . theta
    //   ->  dL/dtheta = (mean q, mean q^2) + 2 theta
    const torch::Tensor loss =
        s.shard.mean(theta[0] * s.local + theta[1] * s.local.pow(2)) +
        s.shard.once((theta * theta).sum());
    loss.backward();
    s.shard.sum_gradients({theta});
    EXPECT_NEAR(theta.grad()[0].item<double>(), s.global.mean().item<double>() + 1.0, 1e-5);
    EXPECT_NEAR(theta.grad()[1].item<double>(), s.global.pow(2).mean().item<double>() + 1.0, 1e-4);
    // A parameter without a gradient on this rank counts as zero.
    torch::Tensor unused = torch::zeros({3}, torch::requires_grad());
    s.shard.sum_gradients({unused});
    if (s.shard.distributed()) {
      EXPECT_EQ(unused.grad().abs().sum().item<double>(), 0.0);
    }
  });
}

TEST(Shard, SumOverRanksAndBroadcastOfTensors) {
  on_every_world([](dist::Communicator& w) {
    const torch::Tensor t = torch::tensor({1.0, 2.0 * w.rank()}, torch::kFloat64);
    const torch::Tensor s = sum_over_ranks(w, t);
    EXPECT_DOUBLE_EQ(s[0].item<double>(), w.size());
    EXPECT_DOUBLE_EQ(s[1].item<double>(), w.size() * (w.size() - 1.0));
    EXPECT_DOUBLE_EQ(t[1].item<double>(), 2.0 * w.rank());  // the input is untouched
    torch::Tensor b = torch::full({4}, static_cast<float>(w.rank() + 1));
    broadcast_tensor(w, b);
    EXPECT_EQ(b.sum().item<float>(), 4.f);
    EXPECT_THROW(sum_over_ranks(w, torch::ones({2}, torch::kLong)), std::invalid_argument);
  });
}
