#pragma once
// R ranks in one process, one thread each: the Communicator of distributed training without
// MPI, so that the distributed code paths (sharded batches, summed gradients, broadcast state)
// run in every test run. The collectives mean what the MPI ones mean: sums are reduced in
// rank order (0, 1, ..., R-1) and every rank receives the same bits.
//
// The rank threads take turns. A rank runs until it enters a collective and then hands the
// turn to the next rank; the last rank to arrive completes the collective for all of them and
// rank 0 runs again. Only one rank runs at any time, so the state that MPI ranks hold once per
// process but threads share (LibTorch's default generator and thread count, the log) is used
// in one fixed order, and a run is as deterministic as R processes.
//
// Schedule::concurrent lets the ranks run side by side between collectives instead, for
// training on several cores in one process (`lwrl train` without mpirun). The collectives
// are the same, so the numbers equal those of the turn-taking schedule and of R MPI
// processes, provided the ranks touch no shared state outside collectives; the trainer
// builds its networks under one lock (LibTorch's default generator) and each rank thread sets
// its own LibTorch thread count.
//
// Failures end the whole world, as MPI_Abort ends a job: a rank that throws (or calls abort())
// makes every other rank leave its collective, and run() rethrows the first exception. Ranks
// that call different collectives, pass buffers of different lengths, or return while others
// wait in a collective are reported the same way instead of hanging.
#include <functional>

#include "core/dist/communicator.hpp"

namespace lwrl::dist {

class ThreadWorld {
 public:
  enum class Schedule { turns, concurrent };
  // Runs rank_main(comm) on `ranks` threads (comm.rank() = 0 .. ranks-1) and returns when
  // every rank has finished; rethrows the first failure.
  static void run(int ranks, const std::function<void(Communicator&)>& rank_main,
                  Schedule schedule = Schedule::turns);
};

}  // namespace lwrl::dist
