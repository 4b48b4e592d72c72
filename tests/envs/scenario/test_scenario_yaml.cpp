// Scenario YAML: the documented forms load as specified (hand-computed re-gridding), a written
// scenario loads back identical, and each kind of bad input names file:line, key and the reason.
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

#include "core/error.hpp"
#include "envs/scenario/yaml_io.hpp"

using namespace lwrl;
namespace fs = std::filesystem;

namespace {

// A per-process scratch folder, removed when the test program ends.
fs::path temp_dir() {
  static const lwrl::testing::ScratchDir dir("test_scenario_yaml");
  return dir.path;
}

std::string write_file(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}


const char* kBase =
    "name: demo\n"
    "sim_dt_s: 4\n"
    "fd: {lanes: 3, capacity_vph_per_lane: 1800, free_flow_speed_kph: 90, "
    "congestion_speed_kph: 18}\n";

const char* kRamps =
    "mainline_demand_vph: {start_s: 43200, dt_s: 300, values: [4000, 4500]}\n"
    "on_ramps:\n"
    "  - name: late\n"
    "    cell: 2\n"
    "    demand_vph: {values: [300]}\n"
    "  - name: early\n"
    "    cell: 0\n"
    "    metered: false\n"
    "    queue_limit_veh: 40\n"
    "    demand_vph: {values: [200, 250]}\n"
    "off_ramps:\n"
    "  - cell: 1\n"
    "    split: {dt_s: 600, values: [0.1, 0.2]}\n";

std::string load_error(const std::string& text) {
  const std::string path = write_file("bad.yaml", text);
  return lwrl::testing::input_error_of([&] { load_scenario_yaml(path); });
}

}  // namespace

TEST(ScenarioYaml, ExplicitCellsTakeFdDefaultsAndRampsAreOrderedByCell) {
  const std::string path = write_file(
      "cells.yaml", std::string(kBase) +
                        "cells:\n"
                        "  - {length_m: 200}\n"
                        "  - {length_m: 250, lanes: 4}\n"
                        "  - {length_m: 300, jam_density_vpkm_per_lane: 150, capacity_drop: 0.05}\n" +
                        kRamps);
  const Scenario s = load_scenario_yaml(path);
  EXPECT_EQ(s.name, "demo");
  ASSERT_EQ(s.cells.size(), 3u);
  EXPECT_DOUBLE_EQ(s.length_m(), 750.0);
  EXPECT_DOUBLE_EQ(s.cells[0].lanes, 3.0);
  EXPECT_DOUBLE_EQ(s.cells[1].lanes, 4.0);
  EXPECT_DOUBLE_EQ(s.cells[0].capacity_vph_per_lane, 1800.0);
  // Triangular jam density C/vf + C/w = 1800/90 + 1800/18 = 120 veh/km/lane.
  EXPECT_DOUBLE_EQ(s.cells[0].jam_density(), 120.0);
  EXPECT_DOUBLE_EQ(s.cells[2].jam_density(), 150.0);
  EXPECT_DOUBLE_EQ(s.cells[2].capacity_drop, 0.05);
  ASSERT_EQ(s.on_ramps.size(), 2u);
  EXPECT_EQ(s.on_ramps[0].name, "early");
  EXPECT_EQ(s.on_ramps[0].cell, 0);
  EXPECT_FALSE(s.on_ramps[0].metered);
  EXPECT_DOUBLE_EQ(s.on_ramps[0].queue_limit_veh, 40.0);
  EXPECT_TRUE(std::isinf(s.on_ramps[1].queue_limit_veh));
  EXPECT_DOUBLE_EQ(s.on_ramps[1].capacity_vph, 1900.0);
  ASSERT_EQ(s.off_ramps.size(), 1u);
  EXPECT_EQ(s.off_ramps[0].name, "off_ramp_0");
  EXPECT_TRUE(std::isinf(s.off_ramps[0].capacity_vph));
  // Piecewise constant: 43200 + 300 s is the second value.
  EXPECT_DOUBLE_EQ(s.mainline_demand_vph.at(43200 + 299), 4000.0);
  EXPECT_DOUBLE_EQ(s.mainline_demand_vph.at(43200 + 300), 4500.0);
  EXPECT_DOUBLE_EQ(s.off_ramps[0].split.at(650), 0.2);
}

TEST(ScenarioYaml, LinksAreRegriddedAndRampsFindTheirLinkEnds) {
  // 1000 m -> round(5) = 5 cells of 200 m; 1100 m -> round(5.5) = 6 cells of 183.3 m;
  // 90 m -> at least one cell; `cells: 2` forces two cells of 150 m.
  const std::string path = write_file(
      "links.yaml", std::string(kBase) +
                        "cell_length_m: 200\n"
                        "links:\n"
                        "  - {length_m: 1000}\n"
                        "  - {length_m: 1100, lanes: 2}\n"
                        "  - {length_m: 100}\n"
                        "  - {length_m: 300, cells: 2}\n"
                        "mainline_demand_vph: {values: [1000]}\n"
                        "on_ramps:\n"
                        "  - {link: 1, demand_vph: {values: [100]}}\n"
                        "off_ramps:\n"
                        "  - {link: 1, split: {values: [0.1]}}\n");
  const Scenario s = load_scenario_yaml(path);
  ASSERT_EQ(s.cells.size(), 5u + 6u + 1u + 2u);
  EXPECT_NEAR(s.length_m(), 2500.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.cells[4].length_m, 200.0);
  EXPECT_DOUBLE_EQ(s.cells[5].length_m, 1100.0 / 6);
  EXPECT_DOUBLE_EQ(s.cells[5].lanes, 2.0);
  EXPECT_DOUBLE_EQ(s.cells[11].length_m, 100.0);
  EXPECT_DOUBLE_EQ(s.cells[12].length_m, 150.0);
  ASSERT_EQ(s.on_ramps.size(), 1u);
  EXPECT_EQ(s.on_ramps[0].cell, 5);   // upstream cell of link 1
  EXPECT_EQ(s.off_ramps[0].cell, 10); // downstream cell of link 1
}

TEST(ScenarioYaml, ProfileFromCsvRelativeToTheYamlFolder) {
  write_file("demand.csv", "time,main,ramp\n0,3000,100\n300,3500,150\n600,3200,120\n");
  const std::string path = write_file(
      "csv.yaml", std::string(kBase) +
                      "cells: [{length_m: 200}]\n"
                      "mainline_demand_vph: {csv: demand.csv, column: main, start_s: 3600}\n"
                      "on_ramps:\n"
                      "  - {cell: 0, demand_vph: {csv: demand.csv, column: ramp}}\n");
  const Scenario s = load_scenario_yaml(path);
  EXPECT_EQ(s.mainline_demand_vph.values, (std::vector<double>{3000, 3500, 3200}));
  EXPECT_DOUBLE_EQ(s.mainline_demand_vph.start_s, 3600.0);
  EXPECT_EQ(s.on_ramps[0].demand_vph.values, (std::vector<double>{100, 150, 120}));
}

TEST(ScenarioYaml, WriteThenLoadGivesTheSameScenario) {
  Scenario s;
  s.name = "round \"trip\"";
  s.sim_dt_s = 2.5;
  for (int i = 0; i < 7; ++i) {
    Cell c;
    c.length_m = 1000.0 / 3 + i * 0.1;
    c.lanes = 3 + i % 3;
    c.capacity_vph_per_lane = 1911.0 + 0.7 * i;
    c.free_flow_speed_kph = 67 * 1.609344;
    c.congestion_speed_kph = 19 * 1.609344;
    c.jam_density_vpkm_per_lane = i == 3 ? 131.123456789 : 0.0;
    if (i == 3) c.congestion_speed_kph = c.congestion_wave_kph();  // one diagram: they agree
    c.capacity_drop = i == 5 ? 0.07 : 0.0;
    s.cells.push_back(c);
  }
  s.mainline_demand_vph = {43200, 300, {5297, 6647.3, 7548.1e-1}};
  OnRamp a;
  a.name = "a";
  a.cell = 1;
  a.capacity_vph = 1900;
  a.lanes = 2;
  a.queue_limit_veh = 55.5;
  a.demand_vph = {0, 300, {1.0 / 7, 2.0 / 7}};
  OnRamp b = a;
  b.name = "b";
  b.cell = 6;
  b.metered = false;
  b.queue_limit_veh = std::numeric_limits<double>::infinity();
  s.on_ramps = {a, b};
  OffRamp x;
  x.name = "x";
  x.cell = 2;
  x.split = {600, 900, {0.03354, 1.0 / 3, 0}};
  OffRamp y = x;
  y.name = "y";
  y.cell = 4;
  y.capacity_vph = 1234.5;
  s.off_ramps = {x, y};
  s.day_start_s = 3600.5;
  s.initial_vehicles = {0, 1.0 / 3, 2, 0, 7.25, 0, 1e-3};

  const std::string path = (temp_dir() / "written.yaml").string();
  write_scenario_yaml(s, path);
  const Scenario r = load_scenario_yaml(path);
  EXPECT_EQ(r.name, s.name);
  EXPECT_EQ(r.day_start_s, s.day_start_s);
  EXPECT_EQ(r.initial_vehicles, s.initial_vehicles);
  EXPECT_EQ(r.sim_dt_s, s.sim_dt_s);
  ASSERT_EQ(r.cells.size(), s.cells.size());
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    EXPECT_EQ(r.cells[i].length_m, s.cells[i].length_m) << i;
    EXPECT_EQ(r.cells[i].lanes, s.cells[i].lanes) << i;
    EXPECT_EQ(r.cells[i].capacity_vph_per_lane, s.cells[i].capacity_vph_per_lane) << i;
    EXPECT_EQ(r.cells[i].free_flow_speed_kph, s.cells[i].free_flow_speed_kph) << i;
    EXPECT_EQ(r.cells[i].congestion_speed_kph, s.cells[i].congestion_speed_kph) << i;
    EXPECT_EQ(r.cells[i].jam_density_vpkm_per_lane, s.cells[i].jam_density_vpkm_per_lane) << i;
    EXPECT_EQ(r.cells[i].capacity_drop, s.cells[i].capacity_drop) << i;
  }
  auto same_profile = [](const Profile& p, const Profile& q) {
    EXPECT_EQ(p.start_s, q.start_s);
    EXPECT_EQ(p.dt_s, q.dt_s);
    EXPECT_EQ(p.values, q.values);
  };
  same_profile(r.mainline_demand_vph, s.mainline_demand_vph);
  ASSERT_EQ(r.on_ramps.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(r.on_ramps[i].name, s.on_ramps[i].name);
    EXPECT_EQ(r.on_ramps[i].cell, s.on_ramps[i].cell);
    EXPECT_EQ(r.on_ramps[i].metered, s.on_ramps[i].metered);
    EXPECT_EQ(r.on_ramps[i].capacity_vph, s.on_ramps[i].capacity_vph);
    EXPECT_EQ(r.on_ramps[i].lanes, s.on_ramps[i].lanes);
    EXPECT_EQ(r.on_ramps[i].queue_limit_veh, s.on_ramps[i].queue_limit_veh);
    same_profile(r.on_ramps[i].demand_vph, s.on_ramps[i].demand_vph);
  }
  ASSERT_EQ(r.off_ramps.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(r.off_ramps[i].name, s.off_ramps[i].name);
    EXPECT_EQ(r.off_ramps[i].cell, s.off_ramps[i].cell);
    EXPECT_EQ(r.off_ramps[i].capacity_vph, s.off_ramps[i].capacity_vph);
    same_profile(r.off_ramps[i].split, s.off_ramps[i].split);
  }
}

TEST(ScenarioYaml, UnknownKeyIsRejectedWithItsLine) {
  const std::string e = load_error(std::string(kBase) +
                                   "cells:\n"
                                   "  - {length_m: 200, lenght_m: 3}\n"
                                   "mainline_demand_vph: {values: [1]}\n");
  EXPECT_NE(e.find("bad.yaml:5: cells[0].lenght_m: unknown key"), std::string::npos) << e;
}

TEST(ScenarioYaml, BadValuesNameFileLineAndKey) {
  EXPECT_NE(load_error(std::string(kBase) + "cells:\n  - {length_m: -200}\n"
                                            "mainline_demand_vph: {values: [1]}\n")
                .find("bad.yaml:5: cells[0].length_m: expected a positive number, got \"-200\""),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kBase) + "cells:\n  - {length_m: 200, lanes: zero}\n"
                                            "mainline_demand_vph: {values: [1]}\n")
                .find("bad.yaml:5: cells[0].lanes: expected a positive number, got \"zero\""),
            std::string::npos);
  const std::string neg = load_error(std::string(kBase) + "cells: [{length_m: 200}]\n"
                                     "mainline_demand_vph: {values: [100, -5]}\n");
  EXPECT_NE(neg.find("bad.yaml:5: mainline_demand_vph.values[1]: expected a non-negative number, got "
                     "\"-5\""),
            std::string::npos)
      << neg;
  const std::string nan = load_error(std::string(kBase) + "cells: [{length_m: 200}]\n"
                                     "mainline_demand_vph: {values: [.nan]}\n");
  EXPECT_NE(nan.find("mainline_demand_vph.values[0]: expected a non-negative number, got \".nan\""),
            std::string::npos)
      << nan;
  const std::string split = load_error(std::string(kBase) + "cells: [{length_m: 200}]\n"
                                       "mainline_demand_vph: {values: [1]}\n"
                                       "off_ramps:\n  - {cell: 0, split: {values: [0.5, 1.5]}}\n");
  // -1 marks an unknown ratio; other negative numbers are refused.
  EXPECT_NE(split.find("off_ramps[0].split.values: value 1 is 1.5: expected a split ratio in "
                       "[0, 1], or -1 where unknown"),
            std::string::npos)
      << split;
  const std::string negative = load_error(std::string(kBase) + "cells: [{length_m: 200}]\n"
                                          "mainline_demand_vph: {values: [1]}\n"
                                          "off_ramps:\n  - {cell: 0, split: {values: [-0.5]}}\n");
  EXPECT_NE(negative.find("off_ramps[0].split.values: value 0 is -0.5: expected a split ratio in "
                          "[0, 1], or -1 where unknown"),
            std::string::npos)
      << negative;
  const std::string range = load_error(std::string(kBase) + "cells: [{length_m: 200}]\n"
                                       "mainline_demand_vph: {values: [1]}\n"
                                       "on_ramps:\n  - {cell: 1, demand_vph: {values: [1]}}\n");
  EXPECT_NE(range.find("bad.yaml:7: on_ramps[0].cell: expected an integer in [0, 0], got \"1\""),
            std::string::npos)
      << range;
}

TEST(ScenarioYaml, PhysicsAndCflViolations) {
  // 90 km/h * 4 s = 100 m > 90 m cell.
  const std::string cfl = load_error(std::string(kBase) + "cells:\n  - {length_m: 200}\n"
                                     "  - {length_m: 90}\n"
                                     "mainline_demand_vph: {values: [1]}\n");
  EXPECT_NE(cfl.find("bad.yaml:6: cells[1]: CFL violated: at 90 km/h a vehicle moves 100 m in "
                     "sim_dt_s = 4 s, more than the cell length 90 m"),
            std::string::npos)
      << cfl;
  // Critical density 1800/90 = 20 veh/km/lane; a jam density of 15 is below it.
  const std::string jam = load_error(std::string(kBase) +
                                     "cells:\n  - {length_m: 200, jam_density_vpkm_per_lane: 15}\n"
                                     "mainline_demand_vph: {values: [1]}\n");
  EXPECT_NE(jam.find("bad.yaml:5: cells[0]: jam density 15 veh/km/lane is not above the critical "
                     "density C/vf = 20 veh/km/lane"),
            std::string::npos)
      << jam;
  const std::string drop = load_error(std::string(kBase) +
                                      "cells:\n  - {length_m: 200, capacity_drop: 1}\n"
                                      "mainline_demand_vph: {values: [1]}\n");
  EXPECT_NE(drop.find("cells[0].capacity_drop: expected a number in [0, 1), got \"1\""),
            std::string::npos)
      << drop;
}

TEST(ScenarioYaml, StructuralErrors) {
  EXPECT_NE(load_error(std::string(kBase) + "mainline_demand_vph: {values: [1]}\n")
                .find("cells: missing mainline (give cells or links)"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kBase) + "cells: [{length_m: 200}]\n"
                                            "links: [{length_m: 200}]\n"
                                            "mainline_demand_vph: {values: [1]}\n")
                .find("bad.yaml:5: links: give either cells or links, not both"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kBase) + "cells: [{length_m: 200}]\n")
                .find("mainline_demand_vph: missing required section"),
            std::string::npos);
  EXPECT_NE(load_error(std::string(kBase) + "cells: [{length_m: 200}]\n"
                                            "mainline_demand_vph: {dt_s: 300}\n")
                .find("mainline_demand_vph: missing values (a list) or csv"),
            std::string::npos);
  write_file("short.csv", "a,b\n1,2\n");
  const std::string col = load_error(std::string(kBase) + "cells: [{length_m: 200}]\n"
                                     "mainline_demand_vph: {csv: short.csv, column: c}\n");
  EXPECT_NE(col.find("mainline_demand_vph.column: no column \"c\" in "), std::string::npos) << col;
  EXPECT_NE(col.find("short.csv (columns: a, b)"), std::string::npos) << col;
  write_file("neg.csv", "a\n1\n-2\n");
  const std::string negcsv = load_error(std::string(kBase) + "cells: [{length_m: 200}]\n"
                                        "mainline_demand_vph: {csv: neg.csv, column: a}\n");
  EXPECT_NE(negcsv.find("neg.csv: column \"a\" value 1 is -2, expected a non-negative number"),
            std::string::npos)
      << negcsv;
  EXPECT_NE(load_error("cells: [\n").find("bad.yaml:"), std::string::npos);
  EXPECT_NE(lwrl::testing::input_error_of([] { load_scenario_yaml("/nonexistent/x.yaml"); })
                .find("/nonexistent/x.yaml: cannot open file"),
            std::string::npos);
}

// ---- Vehicle types, HOV cells and lane choices -------------------------------------------

namespace {

// Three mainline cells (lines 4-6 after kBase) and two vehicle types.
std::string multi_base() {
  return std::string(kBase) +
         "cells: [{length_m: 200}, {length_m: 200}, {length_m: 250}]\n"
         "mainline_demand_vph: {values: [1000]}\n"
         "vehicle_types: [sov, hov2]\n";
}

void same_profile(const Profile& p, const Profile& q, const std::string& what) {
  EXPECT_EQ(p.start_s, q.start_s) << what;
  EXPECT_EQ(p.dt_s, q.dt_s) << what;
  ASSERT_EQ(p.values.size(), q.values.size()) << what;
  for (std::size_t k = 0; k < p.values.size(); ++k) {
    if (std::isnan(q.values[k])) EXPECT_TRUE(std::isnan(p.values[k])) << what << " value " << k;
    else EXPECT_EQ(p.values[k], q.values[k]) << what << " value " << k;
  }
}

void same_fd(const Cell& a, const Cell& b, const std::string& what) {
  EXPECT_EQ(a.length_m, b.length_m) << what;
  EXPECT_EQ(a.lanes, b.lanes) << what;
  EXPECT_EQ(a.capacity_vph_per_lane, b.capacity_vph_per_lane) << what;
  EXPECT_EQ(a.free_flow_speed_kph, b.free_flow_speed_kph) << what;
  EXPECT_EQ(a.congestion_speed_kph, b.congestion_speed_kph) << what;
  EXPECT_EQ(a.jam_density_vpkm_per_lane, b.jam_density_vpkm_per_lane) << what;
  EXPECT_EQ(a.capacity_drop, b.capacity_drop) << what;
}

}  // namespace

TEST(ScenarioYaml, MultiClassKeysLoadAsDocumented) {
  const std::string path = write_file(
      "multi.yaml",
      multi_base() +
          "mainline_demand_by_type_vph:\n"
          "  - {values: [900]}\n"
          "  - {values: [100]}\n"
          "on_ramps:\n"
          "  - {name: late, cell: 2, demand_vph: {values: [300]},\n"
          "     demand_by_type_vph: [{values: [250]}, {values: [50]}]}\n"
          "  - {name: early, cell: 1, demand_vph: {values: [200]}}\n"
          "hov_cells:\n"
          "  - {beside: 1, lanes: 1, initial_vehicles: 2.5}\n"
          "  - {beside: 2, lanes: 1, capacity_vph_per_lane: 1600}\n"
          "lane_choices:\n"
          "  - {node: 1, input: general, type: hov2, to_hov: {values: [0.4]}}\n"
          "  - {node: 2, input: hov, type: sov, to_hov: {dt_s: 600, values: [0.5, -1]}}\n"
          "  - {node: 2, input: late, type: hov2, to_hov: {values: [-1]}}\n");
  const Scenario s = load_scenario_yaml(path);
  EXPECT_EQ(s.vehicle_types, (std::vector<std::string>{"sov", "hov2"}));
  ASSERT_EQ(s.mainline_demand_by_type_vph.size(), 2u);
  EXPECT_EQ(s.mainline_demand_by_type_vph[1].values, std::vector<double>{100});
  // Sorted by cell: early (cell 1) is on-ramp 0, late (cell 2) on-ramp 1 with its mix.
  ASSERT_EQ(s.on_ramps.size(), 2u);
  EXPECT_EQ(s.on_ramps[1].name, "late");
  EXPECT_TRUE(s.on_ramps[0].demand_by_type_vph.empty());
  ASSERT_EQ(s.on_ramps[1].demand_by_type_vph.size(), 2u);
  EXPECT_EQ(s.on_ramps[1].demand_by_type_vph[0].values, std::vector<double>{250});
  EXPECT_EQ(s.on_ramps[1].demand_by_type_vph[1].values, std::vector<double>{50});
  // HOV cells: the length of the cell beside, the fd: defaults where a key is absent.
  ASSERT_EQ(s.hov_cells.size(), 2u);
  EXPECT_EQ(s.hov_cells[0].beside, 1);
  EXPECT_EQ(s.hov_cells[0].cell.length_m, 200.0);
  EXPECT_EQ(s.hov_cells[1].cell.length_m, 250.0);
  EXPECT_EQ(s.hov_cells[0].cell.lanes, 1.0);
  EXPECT_EQ(s.hov_cells[0].cell.capacity_vph_per_lane, 1800.0);
  EXPECT_EQ(s.hov_cells[1].cell.capacity_vph_per_lane, 1600.0);
  EXPECT_EQ(s.hov_cells[1].cell.free_flow_speed_kph, 90.0);
  EXPECT_EQ(s.hov_cells[1].cell.congestion_speed_kph, 18.0);
  EXPECT_EQ(s.hov_cells[0].initial_vehicles, 2.5);
  EXPECT_EQ(s.hov_cells[1].initial_vehicles, 0.0);
  ASSERT_EQ(s.lane_choices.size(), 3u);
  EXPECT_EQ(s.lane_choices[0].node, 1);
  EXPECT_EQ(s.lane_choices[0].input, LaneChoice::kFromGeneral);
  EXPECT_EQ(s.lane_choices[0].type, 1);
  EXPECT_EQ(s.lane_choices[0].to_hov.values, std::vector<double>{0.4});
  EXPECT_EQ(s.lane_choices[1].input, LaneChoice::kFromHov);
  EXPECT_EQ(s.lane_choices[1].type, 0);
  EXPECT_EQ(s.lane_choices[1].to_hov.dt_s, 600.0);
  ASSERT_EQ(s.lane_choices[1].to_hov.values.size(), 2u);
  EXPECT_EQ(s.lane_choices[1].to_hov.values[0], 0.5);
  EXPECT_TRUE(std::isnan(s.lane_choices[1].to_hov.values[1]));  // -1: unknown
  EXPECT_EQ(s.lane_choices[2].input, 1);  // "late", listed first, is on-ramp 1 once sorted
  EXPECT_TRUE(std::isnan(s.lane_choices[2].to_hov.values[0]));
}

TEST(ScenarioYaml, MultiClassWriteThenLoadGivesTheSameScenario) {
  Scenario s;
  s.name = "multi";
  s.sim_dt_s = 4;
  for (int i = 0; i < 6; ++i) {
    Cell c;
    c.length_m = 200 + 10.0 / 3 * i;
    c.lanes = 3 + i % 2;
    c.capacity_vph_per_lane = 1900.0 + i / 7.0;
    s.cells.push_back(c);
  }
  s.mainline_demand_vph = {43200, 300, {5000, 5500.5}};
  s.vehicle_types = {"sov", "hov \"2+\""};  // a name the writer must quote
  s.mainline_demand_by_type_vph = {{43200, 300, {4000, 4400.25}}, {43200, 900, {1000.0 / 3}}};
  OnRamp a;
  a.name = "a";
  a.cell = 2;
  a.demand_vph = {0, 300, {300}};
  OnRamp b = a;
  b.name = "b";
  b.cell = 4;
  b.demand_vph = {0, 300, {400, 450}};
  b.demand_by_type_vph = {{0, 300, {350, 1.0 / 7}}, {60, 600, {50}}};
  s.on_ramps = {a, b};
  OffRamp x;
  x.name = "x";
  x.cell = 3;
  x.split = {0, 300, {0.1}};
  s.off_ramps = {x};
  s.initial_vehicles = {1, 2, 3, 4, 5, 6};
  s.day_start_s = 39600;
  for (int beside : {1, 2, 4}) {
    HovCell h;
    h.beside = beside;
    h.cell = s.cells[static_cast<std::size_t>(beside)];
    h.cell.lanes = 1;
    h.cell.capacity_vph_per_lane = 1700.0 + beside / 3.0;
    h.cell.free_flow_speed_kph = 96.5606;
    if (beside == 2) {
      h.cell.jam_density_vpkm_per_lane = 123.456;
      h.cell.congestion_speed_kph = h.cell.congestion_wave_kph();  // they agree
    }
    if (beside == 4) h.cell.capacity_drop = 0.04;
    h.initial_vehicles = beside == 1 ? 0.0 : beside / 3.0;
    s.hov_cells.push_back(h);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  LaneChoice g{1, LaneChoice::kFromGeneral, 0, {43200, 300, {0.1, 1.0 / 3}}};
  LaneChoice h{2, LaneChoice::kFromHov, 1, {43200, 300, {nan, 0.25, nan}}};
  LaneChoice r{4, 1, 1, {0, 600, {1.0 / 7, 1}}};  // from on-ramp b
  s.lane_choices = {g, h, r};

  const std::string path = (temp_dir() / "multi_written.yaml").string();
  write_scenario_yaml(s, path);
  const Scenario t = load_scenario_yaml(path);
  EXPECT_EQ(t.name, s.name);
  EXPECT_EQ(t.sim_dt_s, s.sim_dt_s);
  EXPECT_EQ(t.day_start_s, s.day_start_s);
  EXPECT_EQ(t.initial_vehicles, s.initial_vehicles);
  ASSERT_EQ(t.cells.size(), s.cells.size());
  for (std::size_t i = 0; i < s.cells.size(); ++i)
    same_fd(t.cells[i], s.cells[i], "cell " + std::to_string(i));
  same_profile(t.mainline_demand_vph, s.mainline_demand_vph, "mainline");
  EXPECT_EQ(t.vehicle_types, s.vehicle_types);
  ASSERT_EQ(t.mainline_demand_by_type_vph.size(), 2u);
  for (std::size_t c = 0; c < 2; ++c)
    same_profile(t.mainline_demand_by_type_vph[c], s.mainline_demand_by_type_vph[c],
                 "mainline type " + std::to_string(c));
  ASSERT_EQ(t.on_ramps.size(), 2u);
  for (std::size_t j = 0; j < 2; ++j) {
    EXPECT_EQ(t.on_ramps[j].name, s.on_ramps[j].name);
    EXPECT_EQ(t.on_ramps[j].cell, s.on_ramps[j].cell);
    same_profile(t.on_ramps[j].demand_vph, s.on_ramps[j].demand_vph, "ramp " + s.on_ramps[j].name);
    ASSERT_EQ(t.on_ramps[j].demand_by_type_vph.size(), s.on_ramps[j].demand_by_type_vph.size());
    for (std::size_t c = 0; c < s.on_ramps[j].demand_by_type_vph.size(); ++c)
      same_profile(t.on_ramps[j].demand_by_type_vph[c], s.on_ramps[j].demand_by_type_vph[c],
                   "ramp " + s.on_ramps[j].name + " type " + std::to_string(c));
  }
  ASSERT_EQ(t.off_ramps.size(), 1u);
  same_profile(t.off_ramps[0].split, s.off_ramps[0].split, "off-ramp");
  ASSERT_EQ(t.hov_cells.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(t.hov_cells[k].beside, s.hov_cells[k].beside) << k;
    same_fd(t.hov_cells[k].cell, s.hov_cells[k].cell, "HOV cell " + std::to_string(k));
    EXPECT_EQ(t.hov_cells[k].initial_vehicles, s.hov_cells[k].initial_vehicles) << k;
  }
  ASSERT_EQ(t.lane_choices.size(), 3u);
  for (std::size_t q = 0; q < 3; ++q) {
    EXPECT_EQ(t.lane_choices[q].node, s.lane_choices[q].node) << q;
    EXPECT_EQ(t.lane_choices[q].input, s.lane_choices[q].input) << q;
    EXPECT_EQ(t.lane_choices[q].type, s.lane_choices[q].type) << q;
    same_profile(t.lane_choices[q].to_hov, s.lane_choices[q].to_hov,
                 "lane choice " + std::to_string(q));
  }
  // The file names inputs and types, and an unknown ratio is -1, as off-ramp splits are.
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("{node: 2, input: hov, type: \"hov \\\"2+\\\"\", to_hov: {start_s: 43200, "
                      "dt_s: 300, values: [-1, 0.25, -1]}}"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("{node: 4, input: \"b\", type:"), std::string::npos) << text;

  // What has no name in the file is refused rather than written wrongly.
  s.lane_choices[2].input = 7;
  const std::string e = lwrl::testing::input_error_of([&] { write_scenario_yaml(s, path); });
  EXPECT_NE(e.find("lane choice 2: input 7 is neither general, hov nor an on-ramp"),
            std::string::npos)
      << e;
}

TEST(ScenarioYaml, MultiClassBadInputNamesFileLineAndKey) {
  const std::string ramp = "on_ramps:\n  - {name: r1, cell: 1, demand_vph: {values: [100]}}\n";
  const std::string hov = "hov_cells: [{beside: 1, lanes: 1}]\n";
  auto expect = [](const std::string& e, const std::string& want) {
    EXPECT_NE(e.find(want), std::string::npos) << "expected: " << want << "\ngot: " << e;
  };
  // Unknown vehicle type name (line 11: the lane choice).
  expect(load_error(multi_base() + ramp + hov +
                    "lane_choices:\n  - {node: 1, input: general, type: bus, to_hov: {values: [0.5]}}\n"),
         "bad.yaml:11: lane_choices[0].type: unknown vehicle type \"bus\": expected one of "
         "vehicle_types (sov, hov2)");
  // Unknown on-ramp name.
  expect(load_error(multi_base() + ramp + hov +
                    "lane_choices:\n  - {node: 1, input: r2, type: sov, to_hov: {values: [0.5]}}\n"),
         "bad.yaml:11: lane_choices[0].input: unknown on-ramp \"r2\": expected general, hov or the "
         "name of an on-ramp (r1)");
  // With two types a lane choice must say which.
  expect(load_error(multi_base() + hov +
                    "lane_choices:\n  - {node: 1, input: general, to_hov: {values: [0.5]}}\n"),
         "lane_choices[0].type: missing required key (expected a vehicle type: sov, hov2)");
  // By-type lists: one profile per vehicle type.
  expect(load_error(multi_base() + "mainline_demand_by_type_vph: [{values: [1]}]\n"),
         "bad.yaml:7: mainline_demand_by_type_vph: has 1 profiles, expected one per vehicle type "
         "(2 in vehicle_types: sov, hov2)");
  expect(load_error(multi_base() +
                    "on_ramps:\n  - {cell: 1, demand_vph: {values: [100]},\n"
                    "     demand_by_type_vph: [{values: [1]}, {values: [2]}, {values: [3]}]}\n"),
         "bad.yaml:9: on_ramps[0].demand_by_type_vph: has 3 profiles, expected one per vehicle "
         "type (2 in vehicle_types: sov, hov2)");
  expect(load_error(std::string(kBase) + "cells: [{length_m: 200}]\n"
                    "mainline_demand_vph: {values: [1000]}\n"
                    "mainline_demand_by_type_vph: [{values: [1]}]\n"),
         "mainline_demand_by_type_vph: has 1 profiles, expected one per vehicle type "
         "(vehicle_types names none)");
  expect(load_error(multi_base() + "mainline_demand_by_type_vph: [{values: [1]}, {values: [-1]}]\n"),
         "mainline_demand_by_type_vph[1].values[0]: expected a non-negative number, got \"-1\"");
  expect(load_error(std::string(kBase) + "cells: [{length_m: 200}]\n"
                    "mainline_demand_vph: {values: [1000]}\n"
                    "vehicle_types: [a, b, a]\n"),
         "bad.yaml:6: vehicle_types: \"a\" is given twice (names 0 and 2): expected distinct names");
  // HOV cells: beside a mainline cell (0..2), in increasing order, one per cell.
  expect(load_error(multi_base() + "hov_cells: [{beside: 3}]\n"),
         "bad.yaml:7: hov_cells[0].beside: expected an integer in [0, 2], got \"3\"");
  expect(load_error(multi_base() + "hov_cells: [{beside: -1}]\n"),
         "hov_cells[0].beside: expected an integer in [0, 2], got \"-1\"");
  expect(load_error(multi_base() + "hov_cells:\n  - {beside: 2}\n  - {beside: 1}\n"),
         "bad.yaml:9: hov_cells[1].beside: is 1, expected more than the previous HOV cell's 2");
  expect(load_error(multi_base() + "hov_cells:\n  - {beside: 1}\n  - {beside: 1}\n"),
         "hov_cells[1].beside: is 1, expected more than the previous HOV cell's 1");
  // Its diagram is checked like a mainline cell's (CFL: 200 km/h * 4 s = 222 m > 200 m).
  expect(load_error(multi_base() + "hov_cells: [{beside: 0, free_flow_speed_kph: 200}]\n"),
         "bad.yaml:7: hov_cells[0]: CFL violated");
  expect(load_error(multi_base() + "hov_cells: [{beside: 0, length_m: 200}]\n"),
         "hov_cells[0].length_m: unknown key");
  // to_hov: ratios in [0, 1], or -1 where unknown.
  expect(load_error(multi_base() + hov +
                    "lane_choices:\n  - {node: 1, input: general, type: sov, to_hov: {values: [0.5, 1.5]}}\n"),
         "bad.yaml:9: lane_choices[0].to_hov.values: value 1 is 1.5: expected a split ratio in "
         "[0, 1], or -1 where unknown");
  expect(load_error(multi_base() + hov +
                    "lane_choices:\n  - {node: 1, input: hov, type: sov, to_hov: {values: [-0.2]}}\n"),
         "lane_choices[0].to_hov.values: value 0 is -0.2: expected a split ratio in [0, 1], or -1 "
         "where unknown");
  expect(load_error(multi_base() + hov +
                    "lane_choices:\n  - {node: 4, input: hov, type: sov, to_hov: {values: [0]}}\n"),
         "lane_choices[0].node: expected an integer in [0, 3], got \"4\"");
  // An on-ramp named like a keyword makes the input ambiguous.
  expect(load_error(multi_base() +
                    "on_ramps:\n  - {name: hov, cell: 1, demand_vph: {values: [100]}}\n" + hov +
                    "lane_choices:\n  - {node: 1, input: hov, type: sov, to_hov: {values: [0]}}\n"),
         "lane_choices[0].input: \"hov\" is ambiguous: an on-ramp has that name too");
}
