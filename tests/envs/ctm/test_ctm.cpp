// Ctm: hand-computed single-cell and merge steps (docs/ctm.md), split ratios, queue
// bounds, capacity drop, spill-back, vehicle conservation over a day on i210e, input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "envs/ctm/ctm.hpp"
#include "envs/scenario/builtin.hpp"
#include "tests/support/scenario_builders.hpp"

using namespace lwrl;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// 1 km, 1 lane, C 1800 veh/h, vf 90 km/h, w 30 km/h, dt 10 s: per step the capacity is 5 veh,
// vf dt / L = 0.25, w dt / L = 1/12, jam = 1800/90 + 1800/30 = 80 veh.
Cell hand_cell() { return lwrl::testing::triangular_cell(1000, 1800, 90, 30); }

Profile constant(double v) { return lwrl::testing::constant_profile(v); }

Scenario hand_scenario(int cells) {
  Scenario s;
  s.name = "hand";
  s.sim_dt_s = 10;
  s.cells.assign(cells, hand_cell());
  s.mainline_demand_vph = constant(0);
  return s;
}
}  // namespace

TEST(Ctm, SingleCellFillsTowardsTheFreeFlowDensity) {
  // Inflow 900 veh/h = 2.5 veh per step, outflow 0.25 n: n_k = 10 (1 - 0.75^k) exactly.
  Scenario s = hand_scenario(1);
  s.mainline_demand_vph = constant(900);
  Ctm ctm(s);
  for (int k = 1; k <= 30; ++k) {
    ctm.step(0, {});
    EXPECT_NEAR(ctm.vehicles()[0], 10 * (1 - std::pow(0.75, k)), 1e-12) << "step " << k;
  }
  // Steady outflow approaches the demand, 900 veh/h.
  EXPECT_NEAR(ctm.cell_outflow_vph()[0], 900, 900 * std::pow(0.75, 29) + 1e-9);
}

TEST(Ctm, MergeByHandProportionalNodeModel) {
  // Cell 0 holds 40 veh (sending min(0.25*40, 5) = 5), cell 1 holds 50 (receiving
  // min((80-50)/12, 5) = 2.5), the ramp at cell 1 has 10 queued and is metered at 720 veh/h
  // (2 veh per step). Demand 5 + 2 = 7 into supply 2.5: both are divided by 7/2.5 = 2.8.
  Scenario s = hand_scenario(2);
  OnRamp r;
  r.cell = 1;
  r.capacity_vph = 1800;
  r.demand_vph = constant(0);
  s.on_ramps.push_back(r);
  Ctm ctm(s);
  const std::vector<double> n{40, 50}, q{10};
  ctm.set_state(n, q);
  const std::vector<double> rate{720};
  ctm.step(0, rate);
  EXPECT_NEAR(ctm.vehicles()[0], 40 - 5 / 2.8, 1e-12);
  EXPECT_NEAR(ctm.vehicles()[1], 50 + 2.5 - 5, 1e-12);  // cell 1 sends min(12.5, 5) to the exit
  EXPECT_NEAR(ctm.queues()[0], 10 - 2 / 2.8, 1e-12);
  EXPECT_NEAR(ctm.on_ramp_flow_vph()[0], 2 / 2.8 * 360, 1e-9);
  EXPECT_NEAR(ctm.totals().exited_end_veh, 5, 1e-12);
  // Unmetered (+inf): the ramp sends min(queue, capacity) = 5; 5 + 5 into 2.5, ratio 4.
  ctm.set_state(n, q);
  const std::vector<double> open{kInf};
  ctm.step(0, open);
  EXPECT_NEAR(ctm.vehicles()[0], 40 - 5 / 4.0, 1e-12);
  EXPECT_NEAR(ctm.queues()[0], 10 - 5 / 4.0, 1e-12);
}

TEST(Ctm, CapacityDropLowersTheSendingOfACongestedCell) {
  Scenario s = hand_scenario(2);
  s.cells[0].capacity_drop = 0.1;
  Ctm ctm(s);
  // Cell 0 above critical (20 veh): sends 0.9 x 5 = 4.5; cell 1 empty receives 5.
  ctm.set_state(std::vector<double>{30, 0}, std::vector<double>{});
  ctm.step(0, {});
  EXPECT_NEAR(ctm.vehicles()[1], 4.5, 1e-12);
  // Below critical: sends 0.25 x 16 = 4 (no drop).
  ctm.set_state(std::vector<double>{16, 0}, std::vector<double>{});
  ctm.step(0, {});
  EXPECT_NEAR(ctm.vehicles()[1], 4.0, 1e-12);
}

TEST(Ctm, SplitRatiosAreRespected) {
  Scenario s = hand_scenario(3);
  s.mainline_demand_vph = constant(1500);
  OffRamp off;
  off.cell = 1;
  off.split.dt_s = 600;
  off.split.values = {0.3, 0.1};  // 0.3 for 10 minutes, then 0.1
  s.off_ramps.push_back(off);
  Ctm ctm(s);
  double t = 0;
  for (int k = 0; k < 120; ++k, t += 10) {
    ctm.step(t, {});
    const double beta = t < 600 ? 0.3 : 0.1;
    const double out1 = ctm.cell_outflow_vph()[1];
    if (out1 > 0) {
      EXPECT_NEAR(ctm.off_ramp_flow_vph()[0] / out1, beta, 1e-12) << "t " << t;
    }
  }
  // An off-ramp at capacity holds back the whole outflow of its cell (FIFO): off flow = cap.
  s.off_ramps[0].capacity_vph = 180;
  Ctm limited(s);
  limited.set_state(std::vector<double>{0, 20, 0}, std::vector<double>{});
  limited.step(0, {});
  // Cell 1 sends 5; 0.3 x 5 = 1.5 > 0.5 (180 veh/h): divided by 3 -> 5/3, of which 0.5 exits.
  EXPECT_NEAR(limited.off_ramp_flow_vph()[0], 180, 1e-9);
  EXPECT_NEAR(limited.vehicles()[2], 5.0 / 3 * 0.7, 1e-12);
}

TEST(Ctm, BoundedQueueSpillsBackTheExcess) {
  Scenario s = hand_scenario(1);
  OnRamp r;
  r.cell = 0;
  r.queue_limit_veh = 5;
  r.demand_vph = constant(3600);  // 10 veh per step
  s.on_ramps.push_back(r);
  Ctm ctm(s);
  const std::vector<double> closed{0};
  for (int k = 0; k < 10; ++k) ctm.step(0, closed);
  EXPECT_DOUBLE_EQ(ctm.queues()[0], 5);
  EXPECT_NEAR(ctm.totals().spilled_veh, 100 - 5, 1e-9);
  EXPECT_NEAR(ctm.totals().entered_veh, 5, 1e-9);
}

TEST(Ctm, ConservationAndBoundsOverADayOnI210e) {
  const Scenario s = builtin_i210e();
  Ctm ctm(s);
  Rng rng(7);
  std::vector<double> rate(ctm.num_on_ramps());
  const double t0 = 10 * 3600, t1 = 22 * 3600;
  for (double t = t0; t < t1; t += ctm.dt()) {
    if (std::fmod(t - t0, 32) == 0)
      for (double& r : rate) {
        const double u = rng.uniform();
        r = u < 0.2 ? 0.0 : u > 0.8 ? kInf : rng.uniform(0, 1900);
      }
    ctm.step(t, rate);
    for (double q : ctm.queues()) ASSERT_GE(q, 0) << "t " << t;
    for (std::size_t i = 0; i < ctm.num_cells(); ++i) {
      ASSERT_GE(ctm.vehicles()[i], -1e-9) << "cell " << i;
      ASSERT_LE(ctm.vehicles()[i], ctm.jam_vehicles(i) + 1e-9) << "cell " << i;
    }
  }
  const CtmTotals& tot = ctm.totals();
  const double stored = ctm.vehicles_on_cells() + ctm.vehicles_in_queues();
  std::printf("day: entered %.3f, exited %.3f (end %.3f, off-ramps %.3f), stored %.3f\n",
              tot.entered_veh, tot.exited_veh(), tot.exited_end_veh, tot.exited_offramp_veh,
              stored);
  EXPECT_GT(tot.entered_veh, 1e5);
  EXPECT_NEAR(tot.entered_veh, tot.exited_veh() + stored, 1e-9 * tot.entered_veh);
  EXPECT_DOUBLE_EQ(tot.spilled_veh, 0);  // unbounded queues
}

TEST(Ctm, RejectsPhysicallyMeaninglessScenarios) {
  auto expect_error = [](Scenario s, const std::string& needle) {
    try {
      Ctm ctm(s);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("'hand'"), std::string::npos) << e.what();
    }
  };
  Scenario s = hand_scenario(4);
  s.cells[2].length_m = -1;
  expect_error(s, "cell 2");
  s = hand_scenario(4);
  s.cells[3].length_m = 100;  // 90 km/h x 10 s = 250 m > 100 m
  expect_error(s, "CFL");
  s = hand_scenario(4);
  s.cells[1].jam_density_vpkm_per_lane = 15;  // below critical 20
  expect_error(s, "cell 1");
  s = hand_scenario(4);
  s.cells[0].lanes = 0;
  expect_error(s, "lanes");
  s = hand_scenario(4);
  OffRamp off;
  off.cell = 1;
  off.split = constant(1.5);
  s.off_ramps.push_back(off);
  expect_error(s, "off-ramp 0");
  s = hand_scenario(4);
  OnRamp on;
  on.cell = 9;
  s.on_ramps.push_back(on);
  expect_error(s, "on-ramp 0");
  s = hand_scenario(4);
  s.mainline_demand_vph = constant(std::nan(""));
  expect_error(s, "mainline demand");
}
