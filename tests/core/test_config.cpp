// Config: each kind of bad input gives an error naming file, line and key path. The schema
// below is the test's own (a few keys of each kind, read with Config's real getters); the
// project's readers (experiment, env, policy, baseline, train and eval sections) are tested on
// the real experiment files in tests/experiments/test_section_readers.cpp.
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"

#include "core/config.hpp"

using namespace lwrl;

namespace {
using lwrl::testing::input_error_of;

struct Schema {
  double step_size;
  int iterations;
  std::string name;
  std::vector<int> hidden;
  bool normalize;
  static Schema read(const Config& c) {
    Schema a;
    a.step_size = c.require<double>("step_size", positive());
    a.iterations = c.get<int>("iterations", 10, at_least(1));
    a.name = c.choice("name", "trpo", {"trpo", "ppo"});
    a.hidden = c.get<std::vector<int>>("hidden", {32, 32}, at_least(1));
    a.normalize = c.get<bool>("normalize", true);
    return a;
  }
};

Schema load(const std::string& text, std::vector<std::string> sets = {}) {
  auto c = Config::from_string(text, "i210e.yaml", sets);
  auto a = Schema::read(c.section("algo"));
  c.finish();
  return a;
}
}  // namespace

TEST(Config, ReadsValuesAndDefaults) {
  auto a = load("algo:\n  step_size: 0.01\n  name: ppo\n");
  EXPECT_DOUBLE_EQ(a.step_size, 0.01);
  EXPECT_EQ(a.iterations, 10);
  EXPECT_EQ(a.name, "ppo");
  EXPECT_EQ(a.hidden, (std::vector<int>{32, 32}));
}

TEST(Config, WrongTypeNamesFileLineAndKey) {
  EXPECT_EQ(input_error_of([] { load("# comment\nalgo:\n  step_size: abc\n"); }),
            "i210e.yaml:3: algo.step_size: expected a positive number, got \"abc\"");
}

TEST(Config, OutOfRange) {
  EXPECT_EQ(input_error_of([] { load("algo:\n  step_size: -1\n"); }),
            "i210e.yaml:2: algo.step_size: expected a positive number, got \"-1\"");
  EXPECT_EQ(input_error_of([] { load("algo:\n  step_size: 1\n  iterations: 0\n"); }),
            "i210e.yaml:3: algo.iterations: expected an integer >= 1, got \"0\"");
}

TEST(Config, IntegerExpected) {
  EXPECT_EQ(input_error_of([] { load("algo:\n  step_size: 1\n  iterations: 2.5\n"); }),
            "i210e.yaml:3: algo.iterations: expected an integer >= 1, got \"2.5\"");
}

TEST(Config, MissingRequiredKey) {
  EXPECT_EQ(input_error_of([] { load("algo:\n  iterations: 3\n"); }),
            "i210e.yaml:2: algo.step_size: missing required key (expected a positive number)");
  EXPECT_EQ(input_error_of([] { load("env: {}\n"); }),
            "i210e.yaml:1: algo: missing required section");
}

TEST(Config, UnknownKey) {
  EXPECT_EQ(input_error_of([] { load("algo:\n  step_size: 1\n  stepsize: 2\n"); }),
            "i210e.yaml:3: algo.stepsize: unknown key");
  EXPECT_EQ(input_error_of([] { load("algo:\n  step_size: 1\nextra: 2\n"); }),
            "i210e.yaml:3: extra: unknown key");
}

TEST(Config, BadChoiceAndBadList) {
  EXPECT_EQ(input_error_of([] { load("algo:\n  step_size: 1\n  name: sac\n"); }),
            "i210e.yaml:3: algo.name: expected one of trpo, ppo, got \"sac\"");
  EXPECT_EQ(input_error_of([] { load("algo:\n  step_size: 1\n  hidden: [32, x]\n"); }),
            "i210e.yaml:3: algo.hidden[1]: expected an integer >= 1, got \"x\"");
  EXPECT_EQ(input_error_of([] { load("algo:\n  step_size: 1\n  hidden: 32\n"); }),
            "i210e.yaml:3: algo.hidden: expected a list of integers, got \"32\"");
}

TEST(Config, SyntaxErrorNamesLine) {
  const std::string e = input_error_of([] { load("algo:\n  step_size: [1\n"); });
  EXPECT_NE(e.find("i210e.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(Config, OverridesApplyAndAreNamedInErrors) {
  auto a = load("algo:\n  step_size: 1\n", {"algo.iterations=7", "algo.hidden=[8]"});
  EXPECT_EQ(a.iterations, 7);
  EXPECT_EQ(a.hidden, (std::vector<int>{8}));
  EXPECT_EQ(input_error_of([] { load("algo:\n  step_size: 1\n", {"algo.iterations=many"}); }),
            "i210e.yaml (--set): algo.iterations: expected an integer >= 1, got \"many\"");
  EXPECT_EQ(input_error_of([] { load("algo:\n  step_size: 1\n", {"algo.itrs=3"}); }),
            "i210e.yaml (--set): algo.itrs: unknown key");
  EXPECT_EQ(input_error_of([] { load("algo:\n  step_size: 1\n", {"noequals"}); }),
            "i210e.yaml (--set): expected key=value, got \"noequals\"");
}

TEST(Config, ResolvedHoldsEveryDefaultAndReloads) {
  auto c = Config::from_string("algo:\n  step_size: 0.5\n", "x.yaml");
  Schema::read(c.section("algo"));
  c.finish();
  const std::string text = c.resolved_yaml();
  auto again = Config::from_string(text, "resolved.yaml");
  auto a = Schema::read(again.section("algo"));
  again.finish();
  EXPECT_DOUBLE_EQ(a.step_size, 0.5);
  EXPECT_EQ(a.iterations, 10);
  EXPECT_NE(text.find("iterations: 10"), std::string::npos) << text;
}

TEST(Config, MissingFile) {
  EXPECT_EQ(input_error_of([] { Config::load_file("/nonexistent/exp.yaml"); }),
            "/nonexistent/exp.yaml: cannot open file");
}
