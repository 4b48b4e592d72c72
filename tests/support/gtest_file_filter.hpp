#pragma once
// One test program holds the suites of several test files (lwrl_test_suite in cmake/lwrl.cmake:
// one link and one unity build per folder instead of one per file); ctest keeps one entry per
// file, named after it, that runs the program with --lwrl_test_file=<file name>. Only the tests
// defined in that file run (TestInfo::file()), intersected with any --gtest_filter given too.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace lwrl::testing {

// gtest's filter syntax, "POS1:POS2-NEG1:NEG2", with '*' and '?' wildcards.
inline bool glob_match(const char* pattern, const char* name) {
  if (*pattern == '\0') return *name == '\0';
  if (*pattern == '*') return glob_match(pattern + 1, name) || (*name && glob_match(pattern, name + 1));
  if (*name == '\0') return false;
  return (*pattern == '?' || *pattern == *name) && glob_match(pattern + 1, name + 1);
}

inline bool any_pattern_matches(const std::string& patterns, const std::string& name) {
  std::size_t start = 0;
  while (start <= patterns.size()) {
    std::size_t end = patterns.find(':', start);
    if (end == std::string::npos) end = patterns.size();
    if (glob_match(patterns.substr(start, end - start).c_str(), name.c_str())) return true;
    start = end + 1;
  }
  return false;
}

inline bool filter_matches(const std::string& filter, const std::string& name) {
  const std::size_t dash = filter.find('-');
  const std::string positive = dash == std::string::npos ? filter : filter.substr(0, dash);
  const std::string negative = dash == std::string::npos ? "" : filter.substr(dash + 1);
  return any_pattern_matches(positive.empty() ? "*" : positive, name) &&
         !(!negative.empty() && any_pattern_matches(negative, name));
}

inline std::string base_name(const char* path) {
  const char* slash = std::strrchr(path, '/');
  return slash ? slash + 1 : path;
}

// Takes --lwrl_test_file=NAME out of argv (call before InitGoogleTest); "" when absent.
inline std::string take_test_file_flag(int* argc, char** argv) {
  static const char kFlag[] = "--lwrl_test_file=";
  std::string file;
  int out = 1;
  for (int i = 1; i < *argc; ++i) {
    if (std::strncmp(argv[i], kFlag, sizeof(kFlag) - 1) == 0)
      file = argv[i] + sizeof(kFlag) - 1;
    else
      argv[out++] = argv[i];
  }
  *argc = out;
  argv[out] = nullptr;
  return file;
}

// Restricts the run to the tests defined in `file` (call after InitGoogleTest). False, with a
// message, when the program defines no test in that file (a misspelt name must not pass).
inline bool select_test_file(const std::string& file) {
  if (file.empty()) return true;
  const std::string user_filter = GTEST_FLAG_GET(filter);
  const ::testing::UnitTest& unit = *::testing::UnitTest::GetInstance();
  std::vector<std::string> names;
  bool defined = false;
  for (int s = 0; s < unit.total_test_suite_count(); ++s) {
    const ::testing::TestSuite& suite = *unit.GetTestSuite(s);
    for (int t = 0; t < suite.total_test_count(); ++t) {
      const ::testing::TestInfo& info = *suite.GetTestInfo(t);
      if (base_name(info.file()) != file) continue;
      defined = true;
      const std::string name = std::string(suite.name()) + "." + info.name();
      if (filter_matches(user_filter, name)) names.push_back(name);
    }
  }
  if (!defined) {
    std::fprintf(stderr, "--lwrl_test_file=%s: this program defines no test in that file\n",
                 file.c_str());
    return false;
  }
  // No test left after the user's filter: a pattern that matches no test name.
  std::string filter = names.empty() ? std::string("-*") : std::string();
  for (const std::string& n : names) filter += (filter.empty() ? "" : ":") + n;
  GTEST_FLAG_SET(filter, filter);
  return true;
}

}  // namespace lwrl::testing
