// Godunov solver: exact conservation (vehicles change by inflow - outflow) and densities in
// [0, rho_jam] over 10^5 steps with random boundary actions, ramps and accidents; the CFL check.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "envs/lwr/accidents.hpp"
#include "envs/lwr/godunov.hpp"

using namespace lwrl;
using namespace lwrl::lwr;

namespace {
void conservation_run(const FundamentalDiagram& fd, uint64_t seed) {
  const int cells = 30;
  const double dx = 0.25, dt = 0.9 * dx / fd.max_wave_speed();  // mi, h
  Godunov g(fd.shape(), cells, dx, dt, fd.exponent());
  g.set_uniform(fd);
  for (int i = 2; i < cells; i += 5) g.set_split_ratio(i, 0.05 + 0.05 * (i % 3));
  Rng rng(seed);
  for (int i = 0; i < cells; ++i) g.density()[i] = rng.uniform(0, fd.rho_jam());
  CellParams base = g.params();
  AccidentConfig ac;
  ac.enabled = true;
  ac.rate_per_h = 20;
  Accidents acc(ac);
  const double q = fd.capacity();
  const double v0 = g.vehicles();
  double net = 0;  // sum of (in - out) dt
  double minr = 1e300, maxr = -1e300;
  for (int n = 0; n < 100000; ++n) {
    if (acc.advance(n * dt * 3600, dt * 3600, cells, rng)) acc.apply(base, g);
    for (int i = 1; i < cells; i += 3) g.set_ramp_demand(i, rng.uniform(0, 0.5 * q));
    g.set_exit_supply(rng.uniform() < 0.2 ? std::numeric_limits<double>::infinity()
                                          : rng.uniform(0, 1.2 * q));
    const StepFlows& f = g.step(rng.uniform(0, 1.5 * q));
    net += (f.inflow + f.ramp_in - f.outflow - f.ramp_out) * dt;
    for (double r : g.density()) { minr = std::min(minr, r); maxr = std::max(maxr, r); }
  }
  // Rounding only: relative to the vehicles that passed through.
  EXPECT_NEAR(g.vehicles(), v0 + net, 1e-9 * (v0 + 1e5 * q * dt));
  EXPECT_GE(minr, -1e-9 * fd.rho_jam());
  EXPECT_LE(maxr, fd.rho_jam() * (1 + 1e-9));
  EXPECT_GT(maxr, 0.5 * fd.rho_jam());  // the run did visit congestion
}
}  // namespace

TEST(Godunov, ConservesVehiclesTriangular) {
  conservation_run(FundamentalDiagram::triangular(60, 20, 1000).with_capacity(10000), 1);
}
TEST(Godunov, ConservesVehiclesGreenshields) {
  conservation_run(FundamentalDiagram::greenshields(60, 1000), 2);
}
TEST(Godunov, ConservesVehiclesSmooth) {
  conservation_run(FundamentalDiagram::smooth(60, 1000, 2), 3);
}

TEST(Godunov, RampAndSplitFlowsFollowTheModel) {
  // Hand-computed: triangular vf = 1, w = 1, rho_jam = 1 (capacity 0.5 at rho_c = 0.5).
  Godunov g(FdShape::triangular, 2, 1.0, 0.5);
  g.set_uniform(FundamentalDiagram::triangular(1, 1, 1));
  g.density()[0] = 0.4;  // D = 0.4, S = 0.5
  g.density()[1] = 0.7;  // D = 0.5, S = 0.3
  g.set_split_ratio(0, 0.25);
  g.set_ramp_demand(1, 0.2);
  const StepFlows& f = g.step(1.0);
  // f0 = min(1, 0.5) = 0.5; f1 = min(0.75 * 0.4, 0.3) = 0.3 -> exit of cell 0 = 0.4, off 0.1;
  // ramp into cell 1: min(0.2, 0.3 - 0.3) = 0; outflow = min(0.5, inf) = 0.5.
  EXPECT_DOUBLE_EQ(f.inflow, 0.5);
  EXPECT_DOUBLE_EQ(f.ramp_out, 0.1);
  EXPECT_DOUBLE_EQ(f.ramp_in, 0.0);
  EXPECT_DOUBLE_EQ(f.outflow, 0.5);
  EXPECT_DOUBLE_EQ(g.density()[0], 0.4 + 0.5 * (0.5 - 0.4));
  EXPECT_DOUBLE_EQ(g.density()[1], 0.7 + 0.5 * (0.3 - 0.5));
}

TEST(Godunov, CflViolationNamesDtDxAndSpeed) {
  try {
    Godunov g(FdShape::greenshields, 10, 0.25, 0.01);
    g.set_uniform(FundamentalDiagram::greenshields(60, 1000));  // 0.01 h * 60 mph > 0.25 mi
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("CFL"), std::string::npos) << m;
    EXPECT_NE(m.find("dt = 0.01"), std::string::npos) << m;
    EXPECT_NE(m.find("dx = 0.25"), std::string::npos) << m;
    EXPECT_NE(m.find("max wave speed = 60"), std::string::npos) << m;
  }
}

TEST(Godunov, BadSplitRatioIsInputError) {
  Godunov g(FdShape::greenshields, 3, 1.0, 0.5);
  EXPECT_THROW(g.set_split_ratio(1, 1.0), InputError);
  EXPECT_THROW(g.set_split_ratio(1, -0.1), InputError);
}
