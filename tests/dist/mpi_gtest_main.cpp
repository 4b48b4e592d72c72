// gtest main for the distributed tests: MPI is initialised when an MPI launcher started the
// program, and every rank returns the worst result of all ranks.
#include <gtest/gtest.h>

#include "core/dist/communicator.hpp"

int main(int argc, char** argv) {
  lwrl::dist::Session mpi(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  // An exception on one rank must end the job (mpiexec kills the others), not leave the other
  // ranks waiting in a collective of the failed test.
  if (lwrl::dist::world().distributed()) GTEST_FLAG_SET(catch_exceptions, false);
  const int failed = RUN_ALL_TESTS();
  return static_cast<int>(lwrl::dist::world().max(failed));
}
