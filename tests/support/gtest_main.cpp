// gtest main of the test programs: a program in which a test was skipped (missing data) exits
// with the skip code, so ctest does not count it as passed (gtest_exit.hpp). A program that holds
// several test files runs one of them with --lwrl_test_file=NAME (gtest_file_filter.hpp).
#include <gtest/gtest.h>

#include "tests/support/gtest_exit.hpp"
#include "tests/support/gtest_file_filter.hpp"

int main(int argc, char** argv) {
  const std::string file = lwrl::testing::take_test_file_flag(&argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (!lwrl::testing::select_test_file(file)) return 1;
  const int failed = RUN_ALL_TESTS();
  return lwrl::testing::exit_code(failed != 0, lwrl::testing::some_test_skipped());
}
