// The communicator's collectives against sums computed by hand: every rank r contributes
// values built from r, so the expected results are closed forms in the number of ranks.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "core/dist/communicator.hpp"

using lwrl::span;
using lwrl::dist::Communicator;

namespace {
Communicator& w() { return lwrl::dist::world(); }
double rank_sum(int n) { return n * (n - 1) / 2.0; }  // 0 + 1 + ... + (n - 1)
}  // namespace

TEST(Communicator, LocalIsOneRankAndCollectivesAreIdentities) {
  Communicator& c = lwrl::dist::local();
  EXPECT_EQ(c.rank(), 0);
  EXPECT_EQ(c.size(), 1);
  std::vector<float> x{1.5f, -2.f};
  c.allreduce_sum(span<float>(x));
  EXPECT_EQ(x, (std::vector<float>{1.5f, -2.f}));
  EXPECT_EQ(c.allgather(3.0), std::vector<double>{3.0});
}

TEST(Communicator, AllreduceSumOfRankValues) {
  const int n = w().size(), r = w().rank();
  std::vector<float> f{1.f, static_cast<float>(r), 0.25f * r};
  w().allreduce_sum(span<float>(f));
  EXPECT_FLOAT_EQ(f[0], n);
  EXPECT_FLOAT_EQ(f[1], rank_sum(n));
  EXPECT_FLOAT_EQ(f[2], 0.25 * rank_sum(n));
  std::vector<double> d(1000, 1.0 + r);  // a longer buffer
  w().allreduce_sum(span<double>(d));
  for (double v : d) ASSERT_DOUBLE_EQ(v, n + rank_sum(n));
  EXPECT_DOUBLE_EQ(w().sum(2.0 * r), 2.0 * rank_sum(n));
  EXPECT_DOUBLE_EQ(w().max(-1.0 * r), 0.0);
  std::vector<float> m{2.f * r};
  w().allreduce_mean(span<float>(m));
  EXPECT_FLOAT_EQ(m[0], 2.0 * rank_sum(n) / n);
}

TEST(Communicator, EveryRankReceivesTheSameBits) {
  // Values whose float sum depends on the order of addition: all ranks must agree exactly.
  const int r = w().rank();
  std::vector<float> x(64);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 1e-3f * (i + 1) / (r + 3.0f) + 1e4f * (r % 2);
  w().allreduce_sum(span<float>(x));
  std::vector<double> as_double(x.begin(), x.end());
  const std::vector<double> all = w().allgatherv(span<const double>(as_double));
  ASSERT_EQ(all.size(), x.size() * w().size());
  for (int k = 1; k < w().size(); ++k)
    EXPECT_EQ(std::memcmp(all.data(), all.data() + k * x.size(), x.size() * sizeof(double)), 0)
        << "rank " << k << " differs from rank 0";
}

TEST(Communicator, BroadcastFromRankZero) {
  const int r = w().rank();
  std::vector<float> x{static_cast<float>(r + 7), -1.f * r};
  w().broadcast(span<float>(x), 0);
  EXPECT_EQ(x, (std::vector<float>{7.f, 0.f}));
  std::string bytes = r == 0 ? std::string("state\0of rank 0", 15) : std::string("junk");
  w().broadcast(bytes, 0);
  EXPECT_EQ(bytes, std::string("state\0of rank 0", 15));
  std::string empty = r == 0 ? "" : "not empty";
  w().broadcast(empty, 0);
  EXPECT_TRUE(empty.empty());
}

TEST(Communicator, AllgatherInRankOrder) {
  const int n = w().size(), r = w().rank();
  const std::vector<double> g = w().allgather(10.0 + r);
  ASSERT_EQ(static_cast<int>(g.size()), n);
  for (int k = 0; k < n; ++k) EXPECT_EQ(g[k], 10.0 + k);
  // Rank k sends k + 1 values k, k, ...: the concatenation has the counts 1, 2, ..., n.
  const std::vector<double> mine(static_cast<std::size_t>(r + 1), static_cast<double>(r));
  const std::vector<double> v = w().allgatherv(span<const double>(mine));
  std::vector<double> expected;
  for (int k = 0; k < n; ++k) expected.insert(expected.end(), static_cast<std::size_t>(k + 1), k);
  EXPECT_EQ(v, expected);
  const std::vector<double> none = w().allgatherv(span<const double>());
  EXPECT_TRUE(none.empty());
}
