// The CTM's inputs have one validator and one definition of the wave speeds: the congested
// wave speed is w = C / (k_jam - C / vf) wherever it is used (the CFL check of the scenario
// readers and of the Ctm, the Ctm's receiving flow); a jam density and a wave speed that
// disagree are an error; a metering vector must give one rate per on-ramp.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "envs/ctm/ctm.hpp"
#include "envs/scenario/validate.hpp"
#include "envs/scenario/yaml_io.hpp"

using namespace lwrl;

namespace {
// 1 km, 1 lane, C 1800 veh/h, vf 90 km/h; the jam density 1800/90 + 1800/w for a wave speed w.
Cell cell_with_wave(double w_kph) {
  Cell c;
  c.length_m = 1000;
  c.lanes = 1;
  c.capacity_vph_per_lane = 1800;
  c.free_flow_speed_kph = 90;
  c.congestion_speed_kph = w_kph;
  c.jam_density_vpkm_per_lane = 1800.0 / 90 + 1800.0 / w_kph;
  return c;
}

Scenario one_cell(const Cell& c, double dt_s) {
  Scenario s;
  s.name = "one";
  s.sim_dt_s = dt_s;
  s.cells = {c};
  s.mainline_demand_vph.values = {0};
  return s;
}

std::string what_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string yaml_error(const std::string& fd) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("lwrl_wave_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << "name: t\nsim_dt_s: 4\n" << fd
                      << "cells:\n  - {length_m: 500}\nmainline_demand_vph: {dt_s: 300, values: [100]}\n";
  const std::string e = what_of([&] { load_scenario_yaml(path.string()); });
  std::filesystem::remove(path);
  return e;
}
}  // namespace

TEST(WaveSpeed, OneDefinitionFromTheJamDensity) {
  const Cell c = cell_with_wave(20);
  EXPECT_NEAR(c.congestion_wave_kph(), 20, 1e-9);
  Cell triangular = c;
  triangular.jam_density_vpkm_per_lane = 0;  // k_jam = C/vf + C/w: the same diagram
  EXPECT_NEAR(triangular.congestion_wave_kph(), 20, 1e-9);
}

TEST(WaveSpeed, CflUsesTheCongestedWaveOfTheJamDensity) {
  // w = 300 km/h > vf: in dt = 10 s the wave moves 833 m (fine on 1000 m), in 15 s 1250 m.
  const Cell c = cell_with_wave(300);
  EXPECT_EQ(cell_problem(c, 10), "");
  const std::string p = cell_problem(c, 15);
  EXPECT_NE(p.find("CFL"), std::string::npos) << p;
  EXPECT_NE(p.find("congestion wave"), std::string::npos) << p;
  // The Ctm applies the same check, word for word.
  const std::string e = what_of([&] { Ctm ctm(one_cell(c, 15)); });
  EXPECT_NE(e.find(p), std::string::npos) << e;
  EXPECT_EQ(what_of([&] { Ctm ctm(one_cell(c, 10)); }), "");
}

TEST(WaveSpeed, DisagreeingJamDensityAndWaveSpeedAreAnError) {
  Cell c = cell_with_wave(20);
  c.congestion_speed_kph = 30;  // the jam density says 20 km/h
  const std::string p = cell_problem(c, 4);
  EXPECT_NE(p.find("disagree"), std::string::npos) << p;
  EXPECT_NE(what_of([&] { Ctm ctm(one_cell(c, 4)); }).find("disagree"), std::string::npos);
}

TEST(WaveSpeed, YamlJamDensityAloneDefinesTheWaveSpeed) {
  // C 1800, vf 90: k_c = 20; k_jam 110 gives w = 1800 / 90 = 20 km/h.
  const auto path = std::filesystem::temp_directory_path() /
                    ("lwrl_wave_ok_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << "name: t\nsim_dt_s: 4\n"
                      << "fd: {capacity_vph_per_lane: 1800, free_flow_speed_kph: 90, "
                         "jam_density_vpkm_per_lane: 110}\n"
                      << "cells:\n  - {length_m: 500}\nmainline_demand_vph: {dt_s: 300, values: [100]}\n";
  const Scenario s = load_scenario_yaml(path.string());
  std::filesystem::remove(path);
  EXPECT_NEAR(s.cells[0].congestion_speed_kph, 20, 1e-9);
  EXPECT_NEAR(s.cells[0].congestion_wave_kph(), 20, 1e-9);
}

TEST(WaveSpeed, YamlWithBothThatDisagreeNamesFileLineAndKey) {
  const std::string e = yaml_error(
      "fd: {capacity_vph_per_lane: 1800, free_flow_speed_kph: 90, jam_density_vpkm_per_lane: 110,\n"
      "     congestion_speed_kph: 30}\n");
  EXPECT_NE(e.find(".yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("congestion_speed_kph"), std::string::npos) << e;
  EXPECT_NE(e.find("disagrees"), std::string::npos) << e;
  // Values that agree are fine.
  EXPECT_EQ(yaml_error("fd: {capacity_vph_per_lane: 1800, free_flow_speed_kph: 90, "
                       "jam_density_vpkm_per_lane: 110, congestion_speed_kph: 20}\n"),
            "");
}

TEST(CtmMetering, ARateVectorOfTheWrongLengthIsRejected) {
  Scenario s = one_cell(cell_with_wave(20), 4);
  for (int j = 0; j < 2; ++j) {
    OnRamp r;
    r.name = "r" + std::to_string(j);
    r.cell = 0;
    r.demand_vph.values = {300};
    s.on_ramps.push_back(r);
  }
  Ctm ctm(s);
  const std::vector<double> one{100}, two{100, 100}, three{1, 2, 3};
  const std::string e = what_of([&] { ctm.step(0, one); });
  EXPECT_NE(e.find("1 metering rates for 2 on-ramps"), std::string::npos) << e;
  EXPECT_NE(what_of([&] { ctm.step(0, three); }), "");
  EXPECT_EQ(what_of([&] { ctm.step(0, two); }), "");
  EXPECT_EQ(what_of([&] { ctm.step(0, {}); }), "");  // none: no metering
}
