// BayBridge env: defaults from `type: bay_bridge`, vehicle conservation through queue and
// bridge at every step (against the closed-form arrivals), density bounds, clipping to bounds
// and to the queue, NaN rejection, determinism, the CFL check of the configuration, and a
// feed-forward control that tracks z(t) (well-posedness).
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "envs/bay_bridge/bay_bridge.hpp"

using namespace lwrl;

namespace {
BayBridgeConfig from_yaml(const std::string& text) {
  auto c = Config::from_string(text, "exp.yaml");
  auto b = BayBridgeConfig::read(c.section("env"));
  c.finish();
  return b;
}
std::string error_of(const std::string& text) {
  return lwrl::testing::input_error_of([&] { from_yaml(text); });
}
// Vehicles on the bridge from the densities: sum of rho_i dx (veh/mi x mi).
double on_the_bridge(const BayBridge& env) {
  double n = 0;
  for (double rho : env.densities()) n += rho * env.godunov().dx();
  return n;
}
}  // namespace

TEST(BayBridge, DefaultsFromTypeOnly) {
  const auto cfg = from_yaml("env:\n  type: bay_bridge\n");
  BayBridge env(cfg);
  EXPECT_EQ(env.spec().obs_size(), 1u);
  EXPECT_EQ(env.spec().act_size(), 1u);
  EXPECT_EQ(env.densities().size(), 20u);
  EXPECT_NEAR(env.godunov().dx(), 0.25, 1e-12);  // 5 mi / 20 cells
  // Several crossings at 60 mph (5 min each).
  EXPECT_GE(env.spec().horizon * env.spec().decision_dt_s, 3 * 300.0);
}

TEST(BayBridge, ConservesVehiclesEveryStepWithAccidentsAndRandomActions) {
  // Without noise the arrivals of a decision are known in closed form, a(t) = max(0, 7000 +
  // 1500 sin(2 pi t / 1200)) veh/h over 10 s, and every step balances exactly:
  //   a(t) x 10 s = change of the queue + change of the vehicles on the bridge + vehicles out.
  auto cfg = from_yaml(
      "env:\n  arrival_noise_vph: 0\n  accidents: {enabled: true, rate_per_h: 30}\n"
      "  road: {cell_spread: 0.1}\n");
  BayBridge env(cfg);
  std::vector<float> obs(env.spec().obs_size()), act(1);
  Rng rng(7);
  double max_rho = 0, min_rho = 1e300, arrived_total = 0;
  for (uint64_t ep = 0; ep < 40; ++ep) {
    env.reset(ep, obs);
    double queue = env.queue_veh(), road = on_the_bridge(env), out = 0;
    ASSERT_NEAR(env.metrics().vehicles_mainline, road, 1e-9 * road);
    ASSERT_EQ(env.metrics().vehicles_queue, queue);
    for (int k = 0;; ++k) {
      const double arrived =
          std::max(0.0, 7000 + 1500 * std::sin(6.283185307179586 * k * 10.0 / 1200)) * 10 / 3600;
      act[0] = static_cast<float>(rng.uniform(-2000, 14000));  // includes out-of-bound values
      const auto r = env.step(act, obs);
      for (double d : env.densities()) {
        max_rho = std::max(max_rho, d);
        min_rho = std::min(min_rho, d);
      }
      ASSERT_GE(env.queue_veh(), 0.0);
      const auto m = env.metrics();
      const double dq = env.queue_veh() - queue, dn = on_the_bridge(env) - road,
                   dout = m.vehicles_out - out;
      ASSERT_NEAR(dq + dn + dout, arrived, 1e-9 * (queue + road + arrived))
          << "episode " << ep << ", step " << k << ": queue " << dq << ", bridge " << dn
          << ", out " << dout;
      ASSERT_NEAR(m.vehicles_mainline, on_the_bridge(env), 1e-9 * road + 1e-9);
      ASSERT_EQ(m.vehicles_queue, env.queue_veh());
      queue = env.queue_veh();
      road = on_the_bridge(env);
      out = m.vehicles_out;
      arrived_total += arrived;
      if (r.done()) break;
    }
    EXPECT_GT(out, 0);
  }
  EXPECT_GT(arrived_total, 0);
  EXPECT_GE(min_rho, -1e-9);
  EXPECT_LE(max_rho, 1000 * 1.1 * (1 + 1e-9));
}

TEST(BayBridge, ClipsToBoundsAndQueueAndRejectsNaN) {
  const auto cfg = from_yaml("env:\n  initial_queue_min_veh: 0\n  initial_queue_max_veh: 0\n"
                             "  arrival_noise_vph: 0\n");
  BayBridge a(cfg), b(cfg);
  std::vector<float> oa(1), ob(1), act(1);
  a.reset(5, oa);
  b.reset(5, ob);
  act[0] = 1e9f;  // clipped to max_inflow_vph
  a.step(act, oa);
  act[0] = 10000.0f;
  b.step(act, ob);
  for (int i = 0; i < 20; ++i) EXPECT_DOUBLE_EQ(a.densities()[i], b.densities()[i]);
  // Queue empty at start and a huge action: everything that arrived entered (the first cell's
  // supply is far above the arrival rate), so the queue is empty again.
  EXPECT_NEAR(a.queue_veh(), 0.0, 1e-9);
  act[0] = -50.0f;  // clipped to 0: nothing enters
  const double before = a.metrics().vehicles_mainline;
  a.step(act, oa);
  EXPECT_LE(a.metrics().vehicles_mainline, before);
  act[0] = std::nanf("");
  EXPECT_THROW(a.step(act, oa), InputError);
}

TEST(BayBridge, SameSeedSameTrajectory) {
  const auto cfg = from_yaml("env:\n  accidents: {enabled: true, rate_per_h: 20}\n"
                             "  observe_densities: true\n");
  BayBridge a(cfg), b(cfg);
  std::vector<float> oa(a.spec().obs_size()), ob(b.spec().obs_size()), act(1);
  a.reset(42, oa);
  b.reset(42, ob);
  double diff = 0;
  for (int k = 0; k < cfg.horizon; ++k) {
    act[0] = static_cast<float>(3000 + 20 * k);
    const auto ra = a.step(act, oa), rb = b.step(act, ob);
    EXPECT_EQ(ra.reward, rb.reward);
    EXPECT_EQ(oa, ob);
  }
  b.reset(43, ob);
  a.reset(42, oa);
  for (int k = 0; k < 50; ++k) {
    act[0] = 5000;
    a.step(act, oa);
    b.step(act, ob);
  }
  for (int i = 0; i < 20; ++i) diff += std::abs(a.densities()[i] - b.densities()[i]);
  EXPECT_GT(diff, 0.0);  // another seed, another episode
}

TEST(BayBridge, CflViolationAndBadValuesAreInputErrors) {
  const std::string m = error_of("env:\n  substeps: 1\n  decision_dt_s: 30\n");
  EXPECT_NE(m.find("exp.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("CFL"), std::string::npos) << m;
  EXPECT_NE(m.find("dt = 30 s"), std::string::npos) << m;
  EXPECT_NE(m.find("dx = 0.25 mi"), std::string::npos) << m;
  EXPECT_NE(m.find("max wave speed = 63"), std::string::npos) << m;  // 60 mph + 5 % spread
  EXPECT_NE(error_of("env:\n  length_mi: -5\n").find("env.length_mi"), std::string::npos);
  EXPECT_NE(error_of("env:\n  accidents: {severity_min: 1.5}\n").find("env.accidents.severity_min"),
            std::string::npos);
  EXPECT_NE(error_of("env:\n  bogus: 1\n").find("unknown key"), std::string::npos);
}

TEST(BayBridge, FeedForwardTrackingBeatsConstantInflow) {
  // z(t) is reachable: admitting vf * z(t + L / vf) tracks it far better than a constant rate.
  const auto cfg = from_yaml("env:\n  road: {vf_spread: 0, capacity_spread: 0}\n");
  BayBridge env(cfg);
  std::vector<float> obs(1), act(1);
  double ff = 0, constant = 0;
  env.reset(1, obs);
  for (int k = 0;; ++k) {
    const double t_arrive = (k + 1) * 10.0 + 5.0 / 60.0 * 3600.0;
    act[0] = static_cast<float>(60.0 * env.target_density(t_arrive));
    const auto r = env.step(act, obs);
    ff += r.reward;
    if (r.done()) break;
  }
  env.reset(1, obs);
  for (;;) {
    act[0] = static_cast<float>(60.0 * 0.5 * env.critical_density());
    const auto r = env.step(act, obs);
    constant += r.reward;
    if (r.done()) break;
  }
  EXPECT_GT(ff, 0.3 * constant);  // returns are negative: ff's error is < 30 % of constant's
  EXPECT_LT(-ff / cfg.horizon, 1e-3);
}

TEST(BayBridge, WritesTimeSpaceCsv) {
  const std::string path = ::testing::TempDir() + "bay_bridge_ts.csv";
  auto cfg = from_yaml("env:\n  horizon: 12\n  time_space_csv: " + path + "\n");
  BayBridge env(cfg);
  std::vector<float> obs(1), act(1, 5000.0f);
  env.reset(0, obs);
  while (!env.step(act, obs).done()) {}
  const CsvTable t = read_csv(path);
  ASSERT_EQ(t.rows.size(), 12u);
  ASSERT_EQ(t.header.size(), 21u);
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(t.rows.back()[1 + i], env.densities()[i], 1e-6 * 1000);
  std::remove(path.c_str());
}
