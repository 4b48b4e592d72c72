// Riemann problems for the Godunov scheme against their analytic entropy solutions
// (LeVeque 2002, ch. 11): shocks at the Rankine-Hugoniot speed and rarefaction fans, for the
// Greenshields and triangular diagrams; the L1 error must shrink under grid refinement.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <vector>

#include "envs/lwr/godunov.hpp"

using namespace lwrl::lwr;

namespace {
constexpr double kX0 = 0.5;  // the initial discontinuity, on a domain [0, 1]

// L1 error at time ~t_end of the Godunov solution with `cells` cells; `exact(xi)` is the
// self-similar solution rho((x - x0) / t).
double l1_error(const FundamentalDiagram& fd, double rho_l, double rho_r, int cells,
                double t_end, const std::function<double(double)>& exact) {
  const double dx = 1.0 / cells, dt = 0.8 * dx / fd.max_wave_speed();
  Godunov g(fd.shape(), cells, dx, dt);
  g.set_uniform(fd);
  auto rho = g.density();
  for (int i = 0; i < cells; ++i) rho[i] = (i + 0.5) * dx < kX0 ? rho_l : rho_r;
  g.set_exit_supply(fd.supply(rho_r));  // downstream ghost cell in state rho_r
  const int steps = static_cast<int>(std::lround(t_end / dt));
  for (int n = 0; n < steps; ++n) g.step(fd.demand(rho_l));  // upstream ghost in state rho_l
  const double t = steps * dt;
  double err = 0;
  for (int i = 0; i < cells; ++i) {
    // Cell average of the exact solution by the midpoint rule on 20 sub-points.
    double avg = 0;
    for (int k = 0; k < 20; ++k) avg += exact(((i + (k + 0.5) / 20.0) * dx - kX0) / t);
    err += std::abs(rho[i] - avg / 20.0) * dx;
  }
  return err;
}

// Observed orders log2(e(N) / e(2N)) for N = 100, 200, 400, 800.
std::vector<double> orders(const FundamentalDiagram& fd, double l, double r, double t,
                           const std::function<double(double)>& exact) {
  std::vector<double> e;
  for (int n = 100; n <= 1600; n *= 2) e.push_back(l1_error(fd, l, r, n, t, exact));
  std::vector<double> o;
  for (std::size_t k = 0; k + 1 < e.size(); ++k) {
    EXPECT_LT(e[k + 1], e[k]) << "L1 error must shrink when the grid is refined";
    o.push_back(std::log2(e[k] / e[k + 1]));
  }
  EXPECT_LT(e.back(), 0.01 * std::abs(l - r));
  std::cout << "L1 errors N=100..1600:";
  for (double x : e) std::cout << ' ' << x;
  std::cout << "  orders:";
  for (double x : o) std::cout << ' ' << x;
  std::cout << '\n';
  return o;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}
}  // namespace

TEST(Riemann, GreenshieldsShockFirstOrder) {
  const auto fd = FundamentalDiagram::greenshields(1, 1);
  const double l = 0.1, r = 0.6;
  const double s = (fd.flux(r) - fd.flux(l)) / (r - l);  // Rankine-Hugoniot: vf (1 - l - r)
  EXPECT_NEAR(s, 0.3, 1e-12);
  const auto o = orders(fd, l, r, 0.8, [&](double xi) { return xi < s ? l : r; });
  EXPECT_GT(mean(o), 0.85);
  EXPECT_LT(mean(o), 1.3);
}

TEST(Riemann, GreenshieldsRarefactionFan) {
  const auto fd = FundamentalDiagram::greenshields(1, 1);
  const double l = 0.8, r = 0.2;  // transonic fan from F'(l) = -0.6 to F'(r) = 0.6
  auto exact = [&](double xi) {
    if (xi <= fd.dflux(l)) return l;
    if (xi >= fd.dflux(r)) return r;
    return 0.5 * (1.0 - xi);  // F'(rho) = xi
  };
  const auto o = orders(fd, l, r, 0.6, exact);
  EXPECT_GT(mean(o), 0.7);
}

TEST(Riemann, TriangularShockFirstOrder) {
  const auto fd = FundamentalDiagram::triangular(1, 0.5, 1);  // rho_c = 1/3
  const double l = 0.2, r = 0.7;
  const double s = (fd.flux(r) - fd.flux(l)) / (r - l);  // (0.15 - 0.2) / 0.5 = -0.1
  EXPECT_NEAR(s, -0.1, 1e-12);
  const auto o = orders(fd, l, r, 1.5, [&](double xi) { return xi < s ? l : r; });
  EXPECT_GT(mean(o), 0.85);
  EXPECT_LT(mean(o), 1.3);
}

TEST(Riemann, TriangularRarefactionFan) {
  // From a congested left state to a free-flow right state the triangular diagram's fan is two
  // contact waves at -w and vf with the critical state in between.
  const auto fd = FundamentalDiagram::triangular(1, 0.5, 1);
  const double l = 0.8, r = 0.1, rc = fd.critical_density();
  auto exact = [&](double xi) { return xi < -0.5 ? l : (xi < 1.0 ? rc : r); };
  const auto o = orders(fd, l, r, 0.35, exact);
  // Contact discontinuities of a linearly degenerate flux smear like sqrt(dx t) under a
  // first-order scheme, so the observed L1 order here is about 1/2, not 1.
  EXPECT_GT(o.back(), 0.4);
  EXPECT_GT(mean(o), 0.3);
}
