// gtest main of the test programs: a program in which a test was skipped (missing data) exits
// with the skip code, so ctest does not count it as passed (gtest_exit.hpp).
#include <gtest/gtest.h>

#include "tests/support/gtest_exit.hpp"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const int failed = RUN_ALL_TESTS();
  return lwrl::testing::exit_code(failed != 0, lwrl::testing::some_test_skipped());
}
