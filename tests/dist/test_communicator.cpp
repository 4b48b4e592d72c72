// The communicator's collectives against sums computed by hand: every rank r contributes
// values built from r, so the expected results are closed forms in the number of ranks. Each
// check runs on one process, on 2 and 3 rank threads (ThreadWorld) and, under mpiexec, on the
// MPI world.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/dist/communicator.hpp"
#include "core/dist/thread_world.hpp"
#include "tests/dist/ranks.hpp"

using lwrl::span;
using lwrl::dist::Communicator;
using lwrl::dist::ThreadWorld;
using lwrl::testing::on_every_world;

namespace {
double rank_sum(int n) { return n * (n - 1) / 2.0; }  // 0 + 1 + ... + (n - 1)

// The message of what ThreadWorld::run rethrows, or "(no error)".
std::string failure_of(int ranks, const std::function<void(Communicator&)>& f,
                       ThreadWorld::Schedule schedule = ThreadWorld::Schedule::turns) {
  try {
    ThreadWorld::run(ranks, f, schedule);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}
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
  on_every_world([](Communicator& w) {
    const int n = w.size(), r = w.rank();
    std::vector<float> f{1.f, static_cast<float>(r), 0.25f * r};
    w.allreduce_sum(span<float>(f));
    EXPECT_FLOAT_EQ(f[0], n);
    EXPECT_FLOAT_EQ(f[1], rank_sum(n));
    EXPECT_FLOAT_EQ(f[2], 0.25 * rank_sum(n));
    std::vector<double> d(1000, 1.0 + r);  // a longer buffer
    w.allreduce_sum(span<double>(d));
    for (double v : d) ASSERT_DOUBLE_EQ(v, n + rank_sum(n));
    EXPECT_DOUBLE_EQ(w.sum(2.0 * r), 2.0 * rank_sum(n));
    EXPECT_DOUBLE_EQ(w.max(-1.0 * r), 0.0);
    std::vector<float> m{2.f * r};
    w.allreduce_mean(span<float>(m));
    EXPECT_FLOAT_EQ(m[0], 2.0 * rank_sum(n) / n);
  });
}

TEST(Communicator, EveryRankReceivesTheSameBits) {
  on_every_world([](Communicator& w) {
    // Values whose float sum depends on the order of addition: all ranks must agree exactly.
    const int r = w.rank();
    std::vector<float> x(64);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = 1e-3f * (i + 1) / (r + 3.0f) + 1e4f * (r % 2);
    w.allreduce_sum(span<float>(x));
    std::vector<double> as_double(x.begin(), x.end());
    const std::vector<double> all = w.allgatherv(span<const double>(as_double));
    ASSERT_EQ(all.size(), x.size() * w.size());
    for (int k = 1; k < w.size(); ++k)
      EXPECT_EQ(std::memcmp(all.data(), all.data() + k * x.size(), x.size() * sizeof(double)), 0)
          << "rank " << k << " differs from rank 0";
  });
}

TEST(Communicator, BroadcastFromRankZero) {
  on_every_world([](Communicator& w) {
    const int r = w.rank();
    std::vector<float> x{static_cast<float>(r + 7), -1.f * r};
    w.broadcast(span<float>(x), 0);
    EXPECT_EQ(x, (std::vector<float>{7.f, 0.f}));
    std::string bytes = r == 0 ? std::string("state\0of rank 0", 15) : std::string("junk");
    w.broadcast(bytes, 0);
    EXPECT_EQ(bytes, std::string("state\0of rank 0", 15));
    std::string empty = r == 0 ? "" : "not empty";
    w.broadcast(empty, 0);
    EXPECT_TRUE(empty.empty());
  });
}

TEST(Communicator, AllgatherInRankOrder) {
  on_every_world([](Communicator& w) {
    const int n = w.size(), r = w.rank();
    const std::vector<double> g = w.allgather(10.0 + r);
    ASSERT_EQ(static_cast<int>(g.size()), n);
    for (int k = 0; k < n; ++k) EXPECT_EQ(g[k], 10.0 + k);
    // Rank k sends k + 1 values k, k, ...: the concatenation has the counts 1, 2, ..., n.
    const std::vector<double> mine(static_cast<std::size_t>(r + 1), static_cast<double>(r));
    const std::vector<double> v = w.allgatherv(span<const double>(mine));
    std::vector<double> expected;
    for (int k = 0; k < n; ++k) expected.insert(expected.end(), static_cast<std::size_t>(k + 1), k);
    EXPECT_EQ(v, expected);
    const std::vector<double> none = w.allgatherv(span<const double>());
    EXPECT_TRUE(none.empty());
  });
}

TEST(ThreadWorld, SumsInRankOrder) {
  // In float the sum depends on the order: rank order gives ((1 + 1e8) - 1e8) + 1 = 1
  // (1 + 1e8 rounds to 1e8); the reverse order ((1 + 1) - 1e8) + 1e8 = 0, pairs (1 + 1e8) +
  // (-1e8 + 1) = 0.
  const float values[] = {1.f, 1e8f, -1e8f, 1.f};
  ThreadWorld::run(4, [&](Communicator& w) {
    float x = values[w.rank()];
    w.allreduce_sum(span<float>(&x, 1));
    EXPECT_EQ(x, ((values[0] + values[1]) + values[2]) + values[3]);
    EXPECT_EQ(x, 1.f);
  });
}

TEST(ThreadWorld, RanksTakeTurnsBetweenCollectives) {
  // Only one rank runs at a time, in rank order, between two collectives.
  std::vector<int> order;
  std::atomic<int> running{0};
  ThreadWorld::run(3, [&](Communicator& w) {
    for (int round = 0; round < 2; ++round) {
      EXPECT_EQ(++running, 1);
      order.push_back(w.rank());
      --running;
      w.barrier();
    }
  });
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 0, 1, 2}));
}

TEST(ThreadWorld, ConcurrentRanksRunSideBySideAndSumInRankOrder) {
  // Each rank waits, outside any collective, until every rank has started: with turns this
  // would never end; side by side it does (the wait gives up after 10 s so a failure cannot hang).
  std::atomic<int> started{0};
  const float values[] = {1.f, 1e8f, -1e8f, 1.f};
  ThreadWorld::run(
      4,
      [&](Communicator& w) {
        ++started;
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (started.load() < 4 && std::chrono::steady_clock::now() < until)
          std::this_thread::yield();
        EXPECT_EQ(started.load(), 4) << "rank " << w.rank() << " ran alone";
        float x = values[w.rank()];
        w.allreduce_sum(span<float>(&x, 1));
        EXPECT_EQ(x, 1.f);  // ((1 + 1e8) - 1e8) + 1, the rank order
        EXPECT_EQ(w.allgather(w.rank()), (std::vector<double>{0, 1, 2, 3}));
      },
      ThreadWorld::Schedule::concurrent);
  EXPECT_EQ(failure_of(2, [](Communicator& w) {
              if (w.rank() == 1) throw std::runtime_error("rank 1 broke");
              w.barrier();
            }, ThreadWorld::Schedule::concurrent),
            "rank 1 broke");
}

TEST(ThreadWorld, AnExceptionOnOneRankEndsEveryRank) {
  EXPECT_EQ(failure_of(3, [](Communicator& w) {
              w.barrier();
              if (w.rank() == 1) throw std::runtime_error("rank 1 broke");
              w.barrier();  // ranks 0 and 2 wait here and are released
            }),
            "rank 1 broke");
  const std::string aborted = failure_of(2, [](Communicator& w) {
    if (w.rank() == 1) w.abort("gave up", 3);
    w.barrier();
  });
  EXPECT_NE(aborted.find("rank 1 aborted (code 3): gave up"), std::string::npos) << aborted;
}

TEST(ThreadWorld, MismatchedCollectivesAreErrorsNotHangs) {
  EXPECT_EQ(failure_of(2, [](Communicator& w) {
              if (w.rank() == 0) w.barrier();
              else w.allgather(1.0);
            }),
            "ThreadWorld: rank 1 entered allgather while rank 0 is in barrier");
  EXPECT_EQ(failure_of(2, [](Communicator& w) {
              std::vector<float> x(static_cast<std::size_t>(w.rank() + 1));
              w.allreduce_sum(span<float>(x));
            }),
            "ThreadWorld: rank 1 passed 2 elements to allreduce_sum(float), rank 0 passed 1");
  EXPECT_EQ(failure_of(2, [](Communicator& w) { if (w.rank() == 1) w.barrier(); }),
            "ThreadWorld: rank 1 entered barrier after rank 0 returned");
  EXPECT_EQ(failure_of(2, [](Communicator& w) { if (w.rank() == 0) w.barrier(); }),
            "rank 1 returned while rank 0 waits in barrier");
}
