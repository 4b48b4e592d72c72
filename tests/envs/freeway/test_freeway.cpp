// Freeway env: spec of the paper's I-210 setting, observation contents, reward = outflow /
// scale (from the CTM's counters), the outflow_minus_vht reward and the metrics of a one-cell
// corridor stepped by hand, metrics over the control period, seeding, config checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/config.hpp"
#include "core/error.hpp"
#include "envs/freeway/freeway.hpp"
#include "envs/scenario/builtin.hpp"

using namespace lwrl;

namespace {
FreewayConfig short_config() {
  FreewayConfig c;
  c.warmup_s = 600;
  c.duration_s = 20 * 32;
  return c;
}
}  // namespace

TEST(Freeway, SpecMatchesThePaperSetting) {
  Freeway env(FreewayConfig{}, builtin_i210e());
  const EnvSpec& s = env.spec();
  EXPECT_EQ(s.observation.shape, (std::vector<int64_t>{167, 3}));
  EXPECT_EQ(s.action.shape, (std::vector<int64_t>{29}));
  EXPECT_EQ(s.horizon, 450);  // 4 h / 32 s
  EXPECT_DOUBLE_EQ(s.decision_dt_s, 32);
  ASSERT_EQ(s.controlled_cells.size(), 29u);
  for (std::size_t a = 0; a < 29; ++a) {
    EXPECT_EQ(s.controlled_cells[a], env.scenario().on_ramps[env.metered_ramps()[a]].cell);
    EXPECT_FLOAT_EQ(s.action.low[a], 180.f);
    EXPECT_FLOAT_EQ(s.action.high[a], 1900.f);
  }
}

TEST(Freeway, ObservationRewardAndMetricsAgreeWithTheSimulator) {
  Freeway env(short_config(), builtin_i210e());
  std::vector<float> obs(env.spec().obs_size()), act(env.spec().act_size(), 400.f);
  env.reset(3, obs);
  EXPECT_DOUBLE_EQ(env.time_s(), 12 * 3600.0);
  double total_reward = 0;
  for (int k = 0; k < env.spec().horizon; ++k) {
    const double before = env.ctm().totals().exited_veh();
    const StepResult r = env.step(act, obs);
    total_reward += r.reward;
    EXPECT_NEAR(r.reward, (env.ctm().totals().exited_veh() - before) / 100.0, 1e-9);
    EXPECT_EQ(r.truncated, k + 1 == env.spec().horizon);
    EXPECT_FALSE(r.terminated);
  }
  const Ctm& ctm = env.ctm();
  const Scenario& sc = env.scenario();
  for (std::size_t i = 0; i < sc.cells.size(); ++i) {
    EXPECT_NEAR(obs[3 * i], ctm.vehicles()[i] / ctm.jam_vehicles(i), 1e-6);
    bool off = false;
    for (const OffRamp& r : sc.off_ramps) off = off || r.cell == static_cast<int>(i);
    EXPECT_EQ(obs[3 * i + 1], off ? 1.f : 0.f);
    double q = 0;
    for (std::size_t j = 0; j < sc.on_ramps.size(); ++j)
      if (sc.on_ramps[j].cell == static_cast<int>(i)) q += ctm.queues()[j];
    EXPECT_NEAR(obs[3 * i + 2], std::log1p(q), 1e-4);
    // densities(): veh/mi/lane.
    EXPECT_NEAR(env.densities()[i], ctm.vehicles()[i] / (sc.cells[i].lanes * 200 / 1609.344),
                1e-9);
  }
  const TrafficMetrics m = env.metrics();
  ASSERT_TRUE(m.valid);
  EXPECT_NEAR(m.duration_h, 20 * 32 / 3600.0, 1e-12);
  EXPECT_NEAR(m.vehicles_out, total_reward * 100, 1e-6);
  EXPECT_GT(m.vht_queue, 0);  // 400 veh/h is below most ramps' demand
  // Mainline VHT is the time integral of the vehicles on the cells: between 20 x 32 s times
  // the least and the most of them (bounded loosely by the obs, here by positivity/speed).
  EXPECT_GT(m.vht_mainline, 0);
  EXPECT_GT(m.vmt / m.vht_mainline, 10);
  EXPECT_LT(m.vmt / m.vht_mainline, 70.01);  // cannot beat the free-flow speed (<= 67 mph)
  EXPECT_GE(m.delay, -1e-9);
}

TEST(Freeway, SameSeedSameEpisodeOtherSeedOtherDemand) {
  Freeway a(short_config(), builtin_i210e()), b(short_config(), builtin_i210e());
  std::vector<float> oa(a.spec().obs_size()), ob(oa.size()), act(a.spec().act_size(), 1900.f);
  a.reset(11, oa);
  b.reset(11, ob);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(a.step(act, oa).reward, b.step(act, ob).reward);
    EXPECT_EQ(oa, ob);
  }
  b.reset(12, ob);
  a.reset(11, oa);
  EXPECT_NE(oa, ob);
  FreewayConfig quiet = short_config();
  quiet.demand_noise = 0;
  Freeway c(quiet, builtin_i210e()), d(quiet, builtin_i210e());
  c.reset(1, oa);
  d.reset(2, ob);
  EXPECT_EQ(oa, ob);
}

TEST(Freeway, ConfigDefaultsAndErrors) {
  const Config cfg = Config::from_string(
      "type: freeway\nreward: outflow_minus_vht\nr_min_vph: 240\ndemand_noise: 0\n", "env.yaml");
  const FreewayConfig c = FreewayConfig::read(cfg);
  cfg.finish();
  EXPECT_EQ(c.scenario, "i210e");
  EXPECT_EQ(c.reward, "outflow_minus_vht");
  EXPECT_EQ(c.r_min_vph, std::vector<double>{240});
  EXPECT_DOUBLE_EQ(c.decision_dt_s, 32);
  EXPECT_TRUE(std::isnan(c.warmup_s));  // from the scenario's day start
  Freeway env(c, builtin_i210e());
  // The built-in corridor has no day start: the 30 min warm-up from an empty network.
  EXPECT_DOUBLE_EQ(env.warmup_s(), 1800);
  EXPECT_EQ(env.initial_state_note(),
            "control period from 12:00:00: the network is simulated unmetered from 11:30:00 (the "
            "scenario gives no day start), from an empty network");
  EXPECT_FLOAT_EQ(env.spec().action.low[0], 240.f);
  EXPECT_THROW(FreewayConfig::read(Config::from_string("reward: speed\n")), InputError);
  EXPECT_THROW(FreewayConfig::read(Config::from_string("decision_dt_s: -3\n")), InputError);
  FreewayConfig odd;
  odd.decision_dt_s = 30;  // not a multiple of 4 s
  EXPECT_THROW(Freeway(odd, builtin_i210e()), InputError);
  FreewayConfig wrong;
  wrong.r_max_vph = {900, 900};
  EXPECT_THROW(Freeway(wrong, builtin_i210e()), InputError);
  Freeway ok(short_config(), builtin_i210e());
  std::vector<float> obs(ok.spec().obs_size()), act(ok.spec().act_size(), 500.f);
  ok.reset(0, obs);
  act[3] = std::nanf("");
  EXPECT_THROW(ok.step(act, obs), InputError);
}

namespace {
// One cell of 1 km, 1 lane (C = 2000 veh/h, vf = 100 km/h, w = 25 km/h), simulated every 10 s,
// fed only by a metered on-ramp (720 veh/h, ramp capacity 900 veh/h) and drained by an
// off-ramp that takes half of the cell's outflow. Per 10 s step: 2 vehicles arrive at the
// ramp, the ramp sends min(queue, 2.5, rate x 10 s), the cell sends vf dt / L = 5/18 of its
// vehicles (supplies never bind: the cell stays far below its critical 20 vehicles).
Scenario one_cell_with_a_metered_ramp() {
  Scenario s;
  s.name = "one_cell";
  s.sim_dt_s = 10;
  Cell c;
  c.length_m = 1000;
  c.lanes = 1;
  c.capacity_vph_per_lane = 2000;
  c.free_flow_speed_kph = 100;
  c.congestion_speed_kph = 25;
  s.cells = {c};
  s.mainline_demand_vph.values = {0};
  OnRamp on;
  on.name = "on";
  on.capacity_vph = 900;
  on.demand_vph.values = {720};
  s.on_ramps = {on};
  OffRamp off;
  off.name = "off";
  off.split.values = {0.5};
  s.off_ramps = {off};
  return s;
}
FreewayConfig two_decisions_of_20_s(const std::string& reward) {
  FreewayConfig c;
  c.start_s = 0;
  c.warmup_s = 0;
  c.decision_dt_s = 20;
  c.duration_s = 40;
  c.demand_noise = 0;
  c.reward = reward;
  c.reward_scale = 2;
  c.vht_weight = 90;
  return c;
}
}  // namespace

// The experiments' reward, outflow_minus_vht = (vehicles out - vht_weight x vehicle-hours on
// the cells and in the queues) / reward_scale per decision, against the CTM stepped by hand.
//   Decision 1 (rate 360 veh/h = 1 vehicle per step), from the empty network:
//     step 1: queue 0, cell 0 -> nothing leaves; queue 2 - 1 = 1, cell 1
//     step 2: 10 s x (1 + 1) = 20 veh.s; 5/18 leaves; queue 1 + 2 - 1 = 2, cell 31/18
//     reward = (5/18 - 90 x 20 / 3600) / 2 = -1/9
//   Decision 2 (rate 720 veh/h = 2 vehicles per step):
//     step 3: 10 s x (2 + 31/18) veh.s; 5/18 x 31/18 = 155/324 leaves; cell 1051/324
//     step 4: 10 s x (2 + 1051/324) veh.s; 5/18 x 1051/324 = 5255/5832 leaves
//     outflow 8045/5832, 29050/324 veh.s, reward = (8045/5832 - 90 x 29050/324 / 3600) / 2
TEST(Freeway, OutflowMinusVhtRewardIsTheHandComputedOne) {
  const double out1 = 5.0 / 18, vs1 = 20, out2 = 8045.0 / 5832, vs2 = 29050.0 / 324;
  for (const std::string reward : {"outflow_minus_vht", "outflow"}) {
    SCOPED_TRACE(reward);
    const double w = reward == "outflow" ? 0.0 : 90.0 / 3600;  // per vehicle-second
    Freeway env(two_decisions_of_20_s(reward), one_cell_with_a_metered_ramp());
    ASSERT_EQ(env.spec().horizon, 2);
    std::vector<float> obs(env.spec().obs_size());
    env.reset(0, obs);
    std::vector<float> rate{360.f};
    const StepResult r1 = env.step(rate, obs);
    EXPECT_NEAR(r1.reward, (out1 - w * vs1) / 2, 1e-12);
    if (w > 0) EXPECT_NEAR(r1.reward, -1.0 / 9, 1e-12);
    EXPECT_FALSE(r1.truncated);
    rate[0] = 720.f;
    const StepResult r2 = env.step(rate, obs);
    EXPECT_NEAR(r2.reward, (out2 - w * vs2) / 2, 1e-12);
    EXPECT_TRUE(r2.truncated);
    // The episode's metrics are the same hand-computed totals (vehicle-hours, vehicles out).
    const TrafficMetrics m = env.metrics();
    EXPECT_NEAR(m.vehicles_out, out1 + out2, 1e-12);
    EXPECT_NEAR(m.vht(), (vs1 + vs2) / 3600, 1e-12);
  }
}

// The day starts where the scenario starts it: a reset simulates from day_start_s (from its
// initial vehicles) to the control period, the same as stepping the CTM there by hand.
TEST(Freeway, WarmUpFromTheScenarioDayStartAndInitialVehicles) {
  Scenario s = builtin_i210e();
  s.day_start_s = 9 * 3600;
  s.initial_vehicles.assign(s.cells.size(), 0.0);
  for (std::size_t i = 0; i < s.cells.size(); i += 3) s.initial_vehicles[i] = 5;
  FreewayConfig c;
  c.demand_noise = 0;
  c.duration_s = 32;
  Freeway env(c, s);
  EXPECT_DOUBLE_EQ(env.warmup_s(), 3 * 3600);
  EXPECT_TRUE(env.starts_from_initial_vehicles());
  EXPECT_EQ(env.initial_state_note(),
            "control period from 12:00:00: the network is simulated unmetered from 09:00:00 (the "
            "scenario's initial densities), from the scenario's initial densities");
  std::vector<float> obs(env.spec().obs_size());
  env.reset(0, obs);
  Ctm ctm(s);
  ctm.reset();
  ctm.set_state(s.initial_vehicles, std::vector<double>(s.on_ramps.size(), 0.0));
  double t = s.day_start_s;
  for (int k = 0; k < 3 * 3600 / 4; ++k, t += 4) ctm.step(t, {});
  for (std::size_t i = 0; i < s.cells.size(); ++i)
    EXPECT_DOUBLE_EQ(env.ctm().vehicles()[i], ctm.vehicles()[i]) << i;
  EXPECT_DOUBLE_EQ(env.time_s(), 12 * 3600);
  // An explicit warmup_s wins: that long from an empty network.
  c.warmup_s = 600;
  Freeway fixed(c, s);
  EXPECT_DOUBLE_EQ(fixed.warmup_s(), 600);
  EXPECT_FALSE(fixed.starts_from_initial_vehicles());
}

TEST(Freeway, LongestQueueIsTheLargestRampQueueAtADecision) {
  Freeway env(short_config(), builtin_i210e());
  std::vector<float> obs(env.spec().obs_size()), act(env.spec().act_size(), 200.f);
  env.reset(4, obs);
  double longest = 0;
  for (int k = 0; k < env.spec().horizon; ++k) {
    env.step(act, obs);
    for (double q : env.ctm().queues()) longest = std::max(longest, q);
  }
  EXPECT_GT(longest, 10.0);  // metered at 200 veh/h, the queues grow
  EXPECT_DOUBLE_EQ(env.metrics().max_queue_veh, longest);
  env.reset(4, obs);  // a new day starts from no longest queue
  EXPECT_DOUBLE_EQ(env.metrics().max_queue_veh, 0.0);
}
