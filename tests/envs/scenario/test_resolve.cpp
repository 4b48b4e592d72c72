// resolve_scenario: the built-in name, YAML and XML paths relative to a base folder, and a clear
// error for anything else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/error.hpp"
#include "envs/scenario/builtin.hpp"

using namespace lwrl;
namespace fs = std::filesystem;

TEST(ResolveScenario, BuiltinName) {
  const Scenario a = resolve_scenario("i210e");
  const Scenario b = builtin_i210e();
  EXPECT_EQ(a.cells.size(), b.cells.size());
  EXPECT_EQ(a.on_ramps.size(), b.on_ramps.size());
}

TEST(ResolveScenario, YamlRelativeToBaseDir) {
  const fs::path d = fs::temp_directory_path() / ("lwrl_test_resolve_" + std::to_string(::getpid()));
  fs::create_directories(d / "sub");
  std::ofstream(d / "sub" / "two.yaml")
      << "cells: [{length_m: 200}, {length_m: 300}]\nmainline_demand_vph: {values: [100]}\n";
  const Scenario s = resolve_scenario("sub/two.yaml", d.string());
  EXPECT_EQ(s.cells.size(), 2u);
  EXPECT_DOUBLE_EQ(s.length_m(), 500.0);
  EXPECT_EQ(s.name, "two");
  struct Cleanup {
    fs::path p;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(p, ec);
    }
  } cleanup{d};
  // An .xml goes to the importer (its own error for a missing file).
  try {
    resolve_scenario("missing.xml", d.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.xml: cannot open file"), std::string::npos)
        << e.what();
  }
}

TEST(ResolveScenario, UnknownNameIsAnInputError) {
  try {
    resolve_scenario("i210w");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "scenario \"i210w\": expected the built-in name i210e, generated:<seed>, a "
              ".yaml/.yml scenario file or a BeATS .xml file");
  }
}
