// generate_corridor (envs/scenario/generator.hpp): determinism, validity (the scenario checks,
// the YAML loader's checks and the CTM's), the documented ranges, vehicle conservation over an
// unmetered day, a spread from free-flowing to congested days over seeds, peak_load's meaning
// (below 1 no cell reaches critical density, above 1 a queue), and resolve_scenario's
// generated:<seed>.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "envs/ctm/ctm.hpp"
#include "envs/scenario/builtin.hpp"
#include "envs/scenario/generator.hpp"
#include "envs/scenario/validate.hpp"
#include "envs/scenario/yaml_io.hpp"
#include "tests/support/test_support.hpp"

using namespace lwrl;

namespace {

constexpr int kSeeds = 50;

void expect_same_profile(const Profile& a, const Profile& b, const std::string& what) {
  EXPECT_EQ(a.start_s, b.start_s) << what;
  EXPECT_EQ(a.dt_s, b.dt_s) << what;
  EXPECT_EQ(a.values, b.values) << what;
}

// Every field, exactly.
void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.sim_dt_s, b.sim_dt_s);
  EXPECT_EQ(a.day_start_s, b.day_start_s);
  EXPECT_EQ(a.initial_vehicles, b.initial_vehicles);
  ASSERT_EQ(a.cells.size(), b.cells.size());
  for (std::size_t i = 0; i < a.cells.size(); ++i) {
    const Cell &x = a.cells[i], &y = b.cells[i];
    EXPECT_EQ(x.length_m, y.length_m) << i;
    EXPECT_EQ(x.lanes, y.lanes) << i;
    EXPECT_EQ(x.capacity_vph_per_lane, y.capacity_vph_per_lane) << i;
    EXPECT_EQ(x.free_flow_speed_kph, y.free_flow_speed_kph) << i;
    EXPECT_EQ(x.congestion_speed_kph, y.congestion_speed_kph) << i;
    EXPECT_EQ(x.jam_density_vpkm_per_lane, y.jam_density_vpkm_per_lane) << i;
    EXPECT_EQ(x.capacity_drop, y.capacity_drop) << i;
  }
  expect_same_profile(a.mainline_demand_vph, b.mainline_demand_vph, "mainline");
  ASSERT_EQ(a.on_ramps.size(), b.on_ramps.size());
  for (std::size_t j = 0; j < a.on_ramps.size(); ++j) {
    const OnRamp &x = a.on_ramps[j], &y = b.on_ramps[j];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.cell, y.cell);
    EXPECT_EQ(x.metered, y.metered);
    EXPECT_EQ(x.capacity_vph, y.capacity_vph);
    EXPECT_EQ(x.lanes, y.lanes);
    EXPECT_EQ(x.queue_limit_veh, y.queue_limit_veh);
    EXPECT_EQ(x.exits.size(), y.exits.size());
    expect_same_profile(x.demand_vph, y.demand_vph, x.name);
  }
  ASSERT_EQ(a.off_ramps.size(), b.off_ramps.size());
  for (std::size_t j = 0; j < a.off_ramps.size(); ++j) {
    const OffRamp &x = a.off_ramps[j], &y = b.off_ramps[j];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.cell, y.cell);
    EXPECT_EQ(x.capacity_vph, y.capacity_vph);
    expect_same_profile(x.split, y.split, x.name);
  }
}

// One unmetered CTM day from day_start to 17:00 and what the tests look at.
struct Day {
  double entered = 0, on_road = 0, in_queues = 0, exited = 0, spilled = 0;
  bool finite = true;
  double worst_ratio = 0;          // max over cells and time of n / n_crit, whole day
  double longest_congested_s = 0;  // max over cells of the time with n > 1.2 n_crit, 12-16 h
};

Day simulate_day(const Scenario& s) {
  Ctm ctm(s);
  Day d;
  const std::size_t N = ctm.num_cells();
  std::vector<double> congested_s(N, 0.0);
  for (double t = s.day_start_s; t < 17 * 3600.0 - 1e-9; t += ctm.dt()) {
    ctm.step(t, {});
    const double now = t + ctm.dt();
    const auto n = ctm.vehicles();
    for (std::size_t i = 0; i < N; ++i) {
      if (!std::isfinite(n[i])) d.finite = false;
      const double r = n[i] / ctm.critical_vehicles(i);
      d.worst_ratio = std::max(d.worst_ratio, r);
      if (now > 12 * 3600.0 && now <= 16 * 3600.0 && r > 1.2) congested_s[i] += ctm.dt();
    }
  }
  const CtmTotals& tot = ctm.totals();
  d.entered = tot.entered_veh;
  d.spilled = tot.spilled_veh;
  d.exited = tot.exited_veh();
  d.on_road = ctm.vehicles_on_cells();
  d.in_queues = ctm.vehicles_in_queues();
  d.finite = d.finite && std::isfinite(d.entered) && std::isfinite(d.exited) &&
             std::isfinite(d.in_queues) && std::isfinite(tot.veh_s_mainline);
  d.longest_congested_s = *std::max_element(congested_s.begin(), congested_s.end());
  return d;
}

bool congested(const Day& d) { return d.longest_congested_s >= 15 * 60; }
bool free_flowing(const Day& d) { return d.worst_ratio <= 1 + 1e-9; }

}  // namespace

TEST(Generator, SameSeedSameScenarioOtherSeedsDiffer) {
  expect_same(generate_corridor(3), generate_corridor(3));
  expect_same(generate_corridor(12345678901234ull), generate_corridor(12345678901234ull));
  // Any two of seeds 0..9 differ in their grid or their demand.
  for (uint64_t a = 0; a < 10; ++a)
    for (uint64_t b = a + 1; b < 10; ++b) {
      const Scenario x = generate_corridor(a), y = generate_corridor(b);
      EXPECT_TRUE(x.cells.size() != y.cells.size() || x.cells[0].length_m != y.cells[0].length_m ||
                  x.mainline_demand_vph.values != y.mainline_demand_vph.values)
          << a << " vs " << b;
      EXPECT_NE(x.name, y.name);
    }
  EXPECT_EQ(generate_corridor(42).name, "generated_42");
}

TEST(Generator, EveryCorridorPassesTheScenarioYamlAndCtmChecks) {
  lwrl::testing::ScratchDir dir("test_generator");
  for (uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scenario s = generate_corridor(seed);
    for (std::size_t i = 0; i < s.cells.size(); ++i)
      EXPECT_EQ(cell_problem(s.cells[i], s.sim_dt_s), "") << "cell " << i;
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(profile_problem(s.mainline_demand_vph, 0, inf, "mainline demand"), "");
    for (const OnRamp& r : s.on_ramps) EXPECT_EQ(profile_problem(r.demand_vph, 0, inf, r.name), "");
    for (const OffRamp& r : s.off_ramps) EXPECT_EQ(profile_problem(r.split, 0, 1, r.name), "");
    EXPECT_NO_THROW(Ctm ctm(s));
    // The YAML loader re-checks everything (ramp cells, ordering, names, CFL) in its own code.
    const std::string path = dir.file("g" + std::to_string(seed) + ".yaml");
    write_scenario_yaml(s, path);
    EXPECT_NO_THROW(load_scenario_yaml(path));
  }
}

TEST(Generator, ParametersStayInsideTheDocumentedRanges) {
  const GeneratorOptions o;
  std::vector<double> dts;
  for (uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scenario s = generate_corridor(seed);
    const std::size_t N = s.cells.size();
    EXPECT_EQ(s.sim_dt_s, 4.0);
    EXPECT_EQ(s.day_start_s, 11 * 3600.0);
    EXPECT_TRUE(s.initial_vehicles.empty());
    EXPECT_GE(s.length_m(), 5000 - 1e-6);
    EXPECT_LE(s.length_m(), 25000 + 1e-6);
    int changes = 0;
    for (std::size_t i = 0; i < N; ++i) {
      const Cell& c = s.cells[i];
      EXPECT_GE(c.length_m, 150 - 1e-9);
      EXPECT_LE(c.length_m, 300 + 1e-9);
      EXPECT_GE(c.length_m, c.free_flow_speed_kph / 3.6 * s.sim_dt_s);  // CFL
      EXPECT_GE(c.lanes, 2);
      EXPECT_LE(c.lanes, 6);
      EXPECT_EQ(c.lanes, std::round(c.lanes));
      EXPECT_GE(c.free_flow_speed_kph, 95);
      EXPECT_LE(c.free_flow_speed_kph, 115);
      EXPECT_GE(c.capacity_vph_per_lane, 1800);
      EXPECT_LE(c.capacity_vph_per_lane, 2200);
      EXPECT_GE(c.congestion_speed_kph, 18);
      EXPECT_LE(c.congestion_speed_kph, 32);
      EXPECT_GE(c.capacity_drop, 0);
      EXPECT_LE(c.capacity_drop, 0.1);
      if (i > 0) {
        EXPECT_LE(std::abs(c.lanes - s.cells[i - 1].lanes), 1.0);
        changes += c.lanes != s.cells[i - 1].lanes;
      }
    }
    EXPECT_LE(changes, 3);
    // Ramps: ordered, inside the mainline, spaced 0.8-3 km (+- one cell of rounding), at least
    // one metered; off-ramps upstream of their interchange's merge.
    ASSERT_FALSE(s.on_ramps.empty());
    int metered = 0;
    const double L = s.cells[0].length_m;
    for (std::size_t j = 0; j < s.on_ramps.size(); ++j) {
      const OnRamp& r = s.on_ramps[j];
      EXPECT_GE(r.cell, 0);
      EXPECT_LT(r.cell, static_cast<int>(N) - 1);
      if (j > 0) {
        const double gap_m = (r.cell - s.on_ramps[j - 1].cell) * L;
        EXPECT_GE(gap_m, 800 - L - 1e-6);
        EXPECT_LE(gap_m, 3000 + L + 1e-6);
      }
      metered += r.metered;
      EXPECT_TRUE(r.lanes == 1 || r.lanes == 2);
      EXPECT_GE(r.capacity_vph, 600 * r.lanes - 1e-9);
      EXPECT_LE(r.capacity_vph, 900 * r.lanes + 1e-9);
      EXPECT_TRUE(std::isinf(r.queue_limit_veh));
      double peak = 0;
      for (double v : r.demand_vph.values) peak = std::max(peak, v);
      EXPECT_LE(peak, 0.9 * r.capacity_vph * (1 + 1e-9)) << r.name;
      EXPECT_GT(peak, 0) << r.name;
    }
    EXPECT_GE(metered, 1);
    for (std::size_t j = 0; j < s.off_ramps.size(); ++j) {
      const OffRamp& r = s.off_ramps[j];
      EXPECT_GE(r.cell, 0);
      if (j > 0) {
        EXPECT_GT(r.cell, s.off_ramps[j - 1].cell);
      }
      EXPECT_TRUE(std::isinf(r.capacity_vph));
      for (double v : r.split.values) {
        EXPECT_GE(v, 0.03);
        EXPECT_LE(v, 0.15);
      }
    }
    // Profiles: 5 or 15 min steps, one grid, covering 11:00 to 18:00.
    const Profile& m = s.mainline_demand_vph;
    EXPECT_TRUE(m.dt_s == 300 || m.dt_s == 900);
    dts.push_back(m.dt_s);
    EXPECT_EQ(m.start_s, 11 * 3600.0);
    EXPECT_GE(m.start_s + m.dt_s * m.values.size(), 18 * 3600.0);
    for (const OnRamp& r : s.on_ramps) {
      EXPECT_EQ(r.demand_vph.dt_s, m.dt_s);
      EXPECT_EQ(r.demand_vph.values.size(), m.values.size());
    }
    // The afternoon peak: the mainline's busiest step between 12:30 and 16:30, and its
    // demand then above its demand at 11:00 (off-peak base <= 0.8 of the peak).
    const std::size_t peak_k = static_cast<std::size_t>(
        std::max_element(m.values.begin(), m.values.end()) - m.values.begin());
    const double peak_h = (m.start_s + (peak_k + 0.5) * m.dt_s) / 3600;
    EXPECT_GE(peak_h, 12.5);
    EXPECT_LE(peak_h, 16.5);
    EXPECT_GE(m.values[peak_k] / m.values[0], 1.05);
    EXPECT_GE(peak_load(s), 0.85 - 1e-6);
    EXPECT_LE(peak_load(s), 1.25 + 1e-9);
  }
  // Both step lengths occur.
  EXPECT_NE(std::count(dts.begin(), dts.end(), 300.0), 0);
  EXPECT_NE(std::count(dts.begin(), dts.end(), 900.0), 0);
}

TEST(Generator, UnmeteredDaysConserveVehiclesAndRangeFromFreeFlowToCongested) {
  int n_congested = 0, n_free = 0;
  for (uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scenario s = generate_corridor(seed);
    const Day d = simulate_day(s);
    ASSERT_TRUE(d.finite);
    EXPECT_EQ(d.spilled, 0.0);  // unbounded ramp queues
    // entered = on the road + in the queues + exited (the network starts empty).
    EXPECT_NEAR(d.entered, d.on_road + d.in_queues + d.exited, 1e-9 * d.entered + 1e-6);
    EXPECT_GT(d.exited, 0);
    n_congested += congested(d);
    n_free += free_flowing(d);
    // peak_load decides the day: below 1 no cell reaches critical density (free-flow sweep).
    if (peak_load(s) < 0.99) {
      EXPECT_TRUE(free_flowing(d)) << "peak load " << peak_load(s);
    }
    if (peak_load(s) > 1.1) {
      EXPECT_TRUE(congested(d)) << "peak load " << peak_load(s);
    }
  }
  std::printf("generated corridors 0..%d without metering: %d congested (a cell above 1.2 x "
              "critical density for >= 15 min in 12:00-16:00), %d never above critical\n",
              kSeeds - 1, n_congested, n_free);
  EXPECT_GE(n_congested, 0.2 * kSeeds);
  EXPECT_LE(n_congested, 0.8 * kSeeds);
  EXPECT_GE(n_free, 0.2 * kSeeds);
  EXPECT_LE(n_free, 0.8 * kSeeds);
}

// Every source at its cap: the mainline's peak over the cells before the first merge at
// max_mainline_use of their capacity, every ramp's peak at max_ramp_use of its capacity.
bool all_sources_capped(const Scenario& s, const GeneratorOptions& o) {
  double head = 0;
  for (std::size_t k = 0; k < s.mainline_demand_vph.values.size(); ++k) {
    const double t = s.mainline_demand_vph.start_s + (k + 0.5) * s.mainline_demand_vph.dt_s;
    double q = s.mainline_demand_vph.values[k];
    for (int i = 0; i < s.on_ramps.front().cell; ++i) {
      head = std::max(head, q / (s.cells[i].lanes * s.cells[i].capacity_vph_per_lane));
      for (const OffRamp& f : s.off_ramps)
        if (f.cell == i) q *= 1 - f.split.at(t);
    }
  }
  bool capped = std::abs(head - o.max_mainline_use) < 1e-9;
  for (const OnRamp& r : s.on_ramps) {
    const double peak = *std::max_element(r.demand_vph.values.begin(), r.demand_vph.values.end());
    capped = capped && std::abs(peak - o.max_ramp_use * r.capacity_vph) < 1e-9 * peak;
  }
  return capped;
}

TEST(Generator, PeakLoadOptionSetsFreeFlowOrQueue) {
  GeneratorOptions light, heavy;
  light.peak_load = {0.9, 0.9};
  heavy.peak_load = {1.15, 1.15};
  int reached = 0;
  for (uint64_t seed = 100; seed < 120; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scenario a = generate_corridor(seed, light), b = generate_corridor(seed, heavy);
    EXPECT_NEAR(peak_load(a), 0.9, 1e-9);
    EXPECT_TRUE(free_flowing(simulate_day(a)));
    // The target, or below it with every source at its cap.
    const double pl = peak_load(b);
    EXPECT_LE(pl, 1.15 + 1e-9);
    if (std::abs(pl - 1.15) < 1e-9) {
      ++reached;
      EXPECT_TRUE(congested(simulate_day(b)));
    } else {
      EXPECT_TRUE(all_sources_capped(b, heavy)) << "peak load " << pl;
    }
  }
  EXPECT_GE(reached, 14);  // most corridors can be loaded to 1.15
}

TEST(Generator, PeakLoadOfAHandComputedCorridor) {
  // Two cells of 2 lanes x 2000 veh/h; mainline 3000, a ramp of 600 into cell 1 and an off-ramp
  // of 10 % from cell 0: cell 0 carries 3000 / 4000, cell 1 (0.9 x 3000 + 600) / 4000 = 0.825.
  Scenario s;
  Cell c;
  c.lanes = 2;
  c.capacity_vph_per_lane = 2000;
  s.cells = {c, c};
  s.mainline_demand_vph = {0, 300, {1000, 3000}};
  OnRamp r;
  r.cell = 1;
  r.demand_vph = {0, 300, {600, 300}};
  s.on_ramps = {r};
  OffRamp f;
  f.cell = 0;
  f.split = {0, 300, {0.1}};
  s.off_ramps = {f};
  EXPECT_NEAR(peak_load(s), std::max((0.9 * 1000 + 600) / 4000, (0.9 * 3000 + 300) / 4000), 1e-12);
}

TEST(Generator, BadOptionsAreInputErrors) {
  GeneratorOptions o;
  o.length_km = {10, 5};
  EXPECT_NE(lwrl::testing::input_error_of([&] { generate_corridor(1, o); }).find("length_km"),
            std::string::npos);
  o = {};
  o.lanes_min = 0;
  EXPECT_NE(lwrl::testing::input_error_of([&] { generate_corridor(1, o); }).find("lanes_min"),
            std::string::npos);
}

TEST(Generator, ResolveScenarioGeneratedSeed) {
  expect_same(resolve_scenario("generated:7"), generate_corridor(7));
  expect_same(resolve_scenario("generated:0", "/nonexistent"), generate_corridor(0));
  for (const std::string bad : {"generated:x", "generated:-1", "generated:", "generated:7x",
                                "generated: 7", "generated:1e3", "generated:+3",
                                "generated:99999999999999999999999"}) {
    const std::string e = lwrl::testing::input_error_of([&] { resolve_scenario(bad); });
    EXPECT_EQ(e, "scenario \"" + bad + "\": expected generated:<seed> with the seed a "
                 "non-negative integer below 2^64 (generated:7)");
  }
}
