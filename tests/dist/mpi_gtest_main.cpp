// gtest main for the distributed tests: MPI is initialised when an MPI launcher started the
// program, and every rank returns the worst result of all ranks (a failure anywhere fails
// every rank; a skip anywhere, with no failure, is the skip code of gtest_exit.hpp). A program
// that holds several test files runs one of them with --lwrl_test_file=NAME
// (gtest_file_filter.hpp).
#include <gtest/gtest.h>

#include "core/dist/communicator.hpp"
#include "tests/support/gtest_exit.hpp"
#include "tests/support/gtest_file_filter.hpp"

int main(int argc, char** argv) {
  lwrl::dist::Session mpi(&argc, &argv);
  const std::string file = lwrl::testing::take_test_file_flag(&argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (!lwrl::testing::select_test_file(file)) return 1;
  lwrl::dist::Communicator& world = lwrl::dist::world();
  // An exception on one rank must end the job (mpiexec kills the others), not leave the other
  // ranks waiting in a collective of the failed test.
  if (world.distributed()) GTEST_FLAG_SET(catch_exceptions, false);
  const int failed = RUN_ALL_TESTS();
  return lwrl::testing::exit_code(world.max(failed != 0) > 0,
                                  world.max(lwrl::testing::some_test_skipped()) > 0);
}
