#pragma once
// The exit code of a gtest program for ctest: 1 when a test failed, 77 (SKIP_RETURN_CODE in
// cmake/lwrl.cmake; automake's code for "skipped") when none failed but some called
// GTEST_SKIP(), so that ctest lists the program as skipped rather than passed; 0 otherwise.
#include <gtest/gtest.h>

namespace lwrl::testing {

constexpr int kSkippedExitCode = 77;

inline int exit_code(bool failed, bool skipped) {
  return failed ? 1 : skipped ? kSkippedExitCode : 0;
}

inline bool some_test_skipped() {
  return ::testing::UnitTest::GetInstance()->skipped_test_count() > 0;
}

}  // namespace lwrl::testing
