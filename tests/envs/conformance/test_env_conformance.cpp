// Every registered environment (env_types()) against the Env contract, in the spirit of
// Stable-Baselines3's check_env: spec shapes and bounds, reset determinism per seed,
// observations inside their box, finite rewards, actions clipped into their box and NaN
// rejected, time truncation exactly at the horizon, metrics() after an episode. The list comes
// from the registry, so a newly registered env is checked without editing this file; an env
// that is slow with its defaults gets cheaper settings in cheap_settings().
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "envs/registry.hpp"
#include "tests/support/test_support.hpp"

using namespace lwrl;

namespace {

// A 2-cell corridor with a metered on-ramp and an off-ramp: the freeway env in milliseconds.
const char* kTinyCorridor =
    "name: tiny\n"
    "cells:\n  - {length_m: 200, lanes: 3}\n  - {length_m: 200, lanes: 3}\n"
    "mainline_demand_vph: {values: [3000, 5000], dt_s: 120, start_s: 43200}\n"
    "on_ramps:\n  - {cell: 1, demand_vph: {values: [500]}}\n"
    "off_ramps:\n  - {cell: 0, split: {values: [0.1]}}\n";

const lwrl::testing::ScratchDir& scratch() {
  static const lwrl::testing::ScratchDir dir("env_conformance");
  return dir;
}

// Extra env keys per type (YAML lines under env:), for envs whose defaults take long.
const std::map<std::string, std::string>& cheap_settings() {
  static const std::map<std::string, std::string> m = [] {
    std::ofstream(scratch().file("tiny.yaml")) << kTinyCorridor;
    return std::map<std::string, std::string>{
        {"freeway",
         "  scenario: " + scratch().file("tiny.yaml") + "\n  warmup_s: 64\n  duration_s: 640\n"},
        {"corridors", "  corridors:\n    - {scenario: " + scratch().file("tiny.yaml") +
                          ", warmup_s: 64}\n    - {scenario: " + scratch().file("tiny.yaml") +
                          ", warmup_s: 128}\n"
                          "  duration_s: 640\n  demand_scale: [0.8, 1.2]\n"}};
  }();
  return m;
}

EnvFactory factory_of(const std::string& type) {
  std::string text = "env:\n  type: " + type + "\n";
  const auto it = cheap_settings().find(type);
  if (it != cheap_settings().end()) text += it->second;
  const Config c = Config::from_string(text, type + ".yaml");
  EnvFactory f = make_env_factory(c.section("env"), scratch().path.string());
  c.finish();
  return f;
}

bool all_finite(const std::vector<float>& v) {
  for (float x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

std::vector<float> random_action(const Box& a, Rng& rng) {
  std::vector<float> x(a.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = static_cast<float>(rng.uniform(a.low[i], a.high[i]));
  return x;
}

// One episode with random actions from `action_seed`; the concatenated observations and
// rewards, for comparisons.
struct Episode {
  std::vector<float> obs;
  std::vector<double> rewards;
};
Episode run_episode(Env& env, uint64_t seed, uint64_t action_seed) {
  const EnvSpec& s = env.spec();
  Episode e;
  std::vector<float> obs(s.obs_size());
  env.reset(seed, obs);
  e.obs = obs;
  Rng rng(action_seed);
  for (int k = 0; k < s.horizon; ++k) {
    const StepResult r = env.step(random_action(s.action, rng), obs);
    e.obs.insert(e.obs.end(), obs.begin(), obs.end());
    e.rewards.push_back(r.reward);
    if (r.done()) break;
  }
  return e;
}

class EnvConformance : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(EnvConformanceSetup, CheapSettingsNameRegisteredEnvs) {
  const auto types = env_types();
  EXPECT_FALSE(types.empty());
  for (const auto& [type, text] : cheap_settings())
    EXPECT_NE(std::find(types.begin(), types.end(), type), types.end()) << type;
}

TEST_P(EnvConformance, SpecShapesAndBounds) {
  const auto env = factory_of(GetParam())();
  const EnvSpec& s = env->spec();
  EXPECT_FALSE(s.name.empty());
  EXPECT_GT(s.horizon, 0);
  EXPECT_GT(s.decision_dt_s, 0);
  for (const Box* b : {&s.observation, &s.action}) {
    std::size_t n = 1;
    for (int64_t d : b->shape) {
      EXPECT_GT(d, 0) << b->describe();
      n *= static_cast<std::size_t>(d);
    }
    EXPECT_EQ(b->size(), n) << b->describe();
    ASSERT_EQ(b->low.size(), n) << b->describe();
    ASSERT_EQ(b->high.size(), n) << b->describe();
    for (std::size_t i = 0; i < n; ++i)
      EXPECT_LE(b->low[i], b->high[i]) << b->describe() << " " << i;
  }
  EXPECT_GT(s.act_size(), 0u);
  for (std::size_t i = 0; i < s.act_size(); ++i) {  // a bounded action box: step() clips into it
    EXPECT_TRUE(std::isfinite(s.action.low[i]) && std::isfinite(s.action.high[i])) << i;
    EXPECT_LT(s.action.low[i], s.action.high[i]) << i;
  }
  // The cell each action element acts on: one per action element, a valid cell (the first
  // axis of a [cells x features] observation, else an element of the observation).
  if (!s.controlled_cells.empty()) {
    ASSERT_EQ(s.controlled_cells.size(), s.act_size());
    const int64_t cells = s.observation.shape.size() == 2 ? s.observation.shape[0]
                                                          : static_cast<int64_t>(s.obs_size());
    for (int c : s.controlled_cells) EXPECT_TRUE(c >= 0 && c < cells) << c;
  }
}

TEST_P(EnvConformance, StepsStayFiniteInsideTheBoxAndTruncateAtTheHorizon) {
  const auto env = factory_of(GetParam())();
  const EnvSpec& s = env->spec();
  std::vector<float> obs(s.obs_size());
  for (uint64_t seed : {0u, 1u}) {
    env->reset(seed, obs);
    ASSERT_TRUE(all_finite(obs));
    ASSERT_TRUE(s.observation.contains(obs)) << "reset(" << seed << ")";
    Rng rng(seed + 100);
    int k = 0;
    for (;;) {
      const StepResult r = env->step(random_action(s.action, rng), obs);
      ++k;
      ASSERT_TRUE(std::isfinite(r.reward)) << "step " << k;
      ASSERT_TRUE(all_finite(obs)) << "step " << k;
      ASSERT_TRUE(s.observation.contains(obs)) << "step " << k;
      for (double d : env->densities()) ASSERT_TRUE(std::isfinite(d) && d >= -1e-9) << d;
      if (r.terminated) break;  // a terminal state may come before the time limit
      ASSERT_EQ(r.truncated, k == s.horizon) << "step " << k << " of " << s.horizon;
      if (r.truncated) break;
    }
    EXPECT_LE(k, s.horizon);
    const TrafficMetrics m = env->metrics();
    if (!m.valid) continue;  // not a traffic env
    for (double v : {m.vht_mainline, m.vht_queue, m.vmt, m.vehicles_out, m.vehicles_mainline,
                     m.vehicles_queue})
      EXPECT_TRUE(std::isfinite(v) && v >= -1e-9) << v;
    // Delay = VHT - distance / v_f: the CTM's VHT sums the vehicles at each step's start and its
    // distance the mid-step flows, so on a filling network the difference may dip just below 0.
    EXPECT_TRUE(std::isfinite(m.delay) && m.delay >= -0.01 * m.vht()) << m.delay;
    EXPECT_NEAR(m.duration_h, k * s.decision_dt_s / 3600, 1e-9);
    EXPECT_GT(m.vht(), 0);
  }
}

TEST_P(EnvConformance, ResetIsDeterministicPerSeed) {
  const EnvFactory f = factory_of(GetParam());
  const auto a = f(), b = f();
  const Episode first = run_episode(*a, 7, 3);
  EXPECT_EQ(run_episode(*b, 7, 3).obs, first.obs);  // another instance
  run_episode(*a, 8, 4);                            // another episode in between
  const Episode again = run_episode(*a, 7, 3);      // the same instance, reset again
  EXPECT_EQ(again.obs, first.obs);
  EXPECT_EQ(again.rewards, first.rewards);
}

TEST_P(EnvConformance, ActionsAreClippedIntoTheBoxAndNaNIsRejected) {
  const EnvFactory f = factory_of(GetParam());
  const auto a = f(), b = f();
  const Box& box = a->spec().action;
  std::vector<float> oa(a->spec().obs_size()), ob(oa.size());
  a->reset(5, oa);
  b->reset(5, ob);
  std::vector<float> beyond(box.size()), at_bound(box.size());
  for (std::size_t i = 0; i < box.size(); ++i) {
    const bool up = i % 2 == 0;
    const float span_i = box.high[i] - box.low[i];
    beyond[i] = up ? box.high[i] + 10 * span_i : box.low[i] - 10 * span_i;
    at_bound[i] = up ? box.high[i] : box.low[i];
  }
  const StepResult ra = a->step(beyond, oa), rb = b->step(at_bound, ob);
  EXPECT_EQ(ra.reward, rb.reward);
  EXPECT_EQ(oa, ob);
  std::vector<float> nan_action(box.size(), 0.5f * (box.low[0] + box.high[0]));
  nan_action[box.size() - 1] = std::nanf("");
  EXPECT_THROW(a->step(nan_action, oa), InputError);
}

INSTANTIATE_TEST_SUITE_P(Registered, EnvConformance, ::testing::ValuesIn(env_types()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });
