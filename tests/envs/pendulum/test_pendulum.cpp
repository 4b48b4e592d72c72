// Pendulum-v1 dynamics: hand-computed steps, upright equilibrium, truncation, NaN rejection.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "envs/pendulum/pendulum.hpp"

using namespace lwrl;

TEST(Pendulum, OneStepMatchesTheEquations) {
  Pendulum env;
  std::vector<float> obs(3);
  env.reset(0, obs);
  env.set_state(0.5, -0.2);
  std::vector<float> u{1.0f};
  const auto r = env.step(u, obs);
  // cost on the old state: 0.25 + 0.1*0.04 + 0.001
  EXPECT_NEAR(r.reward, -(0.25 + 0.004 + 0.001), 1e-12);
  const double thdot = -0.2 + (15.0 * std::sin(0.5) + 3.0) * 0.05;
  EXPECT_NEAR(env.theta_dot(), thdot, 1e-12);
  EXPECT_NEAR(env.theta(), 0.5 + thdot * 0.05, 1e-12);
  EXPECT_NEAR(obs[0], std::cos(0.5 + thdot * 0.05), 1e-6);
}

TEST(Pendulum, UprightIsAnEquilibriumWithZeroCost) {
  Pendulum env;
  std::vector<float> obs(3), u{0.f};
  env.reset(1, obs);
  env.set_state(0.0, 0.0);
  for (int i = 0; i < 10; ++i) EXPECT_DOUBLE_EQ(env.step(u, obs).reward, 0.0);
}

TEST(Pendulum, TorqueIsClippedAndNaNRejected) {
  Pendulum a, b;
  std::vector<float> obs(3), big{100.f}, max{2.f}, nan{NAN};
  a.reset(3, obs);
  b.reset(3, obs);
  a.step(big, obs);
  b.step(max, obs);
  EXPECT_DOUBLE_EQ(a.theta_dot(), b.theta_dot());
  EXPECT_THROW(a.step(nan, obs), InputError);
}

TEST(Pendulum, TruncatesAfter200StepsAndIsDeterministic) {
  Pendulum a, b;
  std::vector<float> oa(3), ob(3), u{0.3f};
  a.reset(9, oa);
  b.reset(9, ob);
  int steps = 0;
  for (;;) {
    const auto r = a.step(u, oa);
    b.step(u, ob);
    ++steps;
    EXPECT_EQ(oa, ob);
    EXPECT_FALSE(r.terminated);
    if (r.truncated) break;
  }
  EXPECT_EQ(steps, 200);
}
