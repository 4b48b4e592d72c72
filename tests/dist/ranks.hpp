#pragma once
// The worlds a distributed test runs on. Started by an MPI launcher with several ranks: the
// MPI world (each process one rank). Otherwise: one process (dist::local()) and then
// ThreadWorld's rank threads, so every test exercises the distributed code paths in every
// test run, with or without MPI.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "core/dist/communicator.hpp"
#include "core/dist/thread_world.hpp"

namespace lwrl::testing {

using RankCheck = std::function<void(dist::Communicator&)>;

inline void on_rank_threads(int ranks, const RankCheck& check) {
  dist::ThreadWorld::run(ranks, [&](dist::Communicator& c) {
    SCOPED_TRACE("rank " + std::to_string(c.rank()) + " of " + std::to_string(ranks) +
                 " rank threads");
    check(c);
  });
}

inline void on_every_world(const RankCheck& check, const std::vector<int>& thread_ranks = {2, 3}) {
  dist::Communicator& world = dist::world();
  if (world.distributed()) return check(world);
  check(dist::local());
  for (int n : thread_ranks) on_rank_threads(n, check);
}

}  // namespace lwrl::testing
