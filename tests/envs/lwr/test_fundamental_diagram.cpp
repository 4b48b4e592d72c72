// Fundamental diagrams: F' against finite differences, the critical density maximises F, the
// supply/demand Godunov flux against its definition min/max of F over [l, r] (Lebacque 1996).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "envs/lwr/fundamental_diagram.hpp"

using namespace lwrl::lwr;

namespace {
std::vector<FundamentalDiagram> diagrams() {
  return {FundamentalDiagram::greenshields(60, 1000),
          FundamentalDiagram::triangular(60, 20, 1000),
          FundamentalDiagram::smooth(60, 1000, 2.5),
          FundamentalDiagram::greenshields(60, 1000).with_capacity(9000),
          FundamentalDiagram::triangular(60, 20, 1000).with_capacity(10000),
          FundamentalDiagram::smooth(60, 1000, 2.5).with_capacity(8000)};
}
}  // namespace

TEST(FundamentalDiagram, DerivativeMatchesFiniteDifferences) {
  for (const auto& fd : diagrams()) {
    const double h = 1e-4;
    for (double rho = 3.7; rho < 1000 - 1; rho += 7.3) {
      const double fdiff = (fd.flux(rho + h) - fd.flux(rho - h)) / (2 * h);
      // Skip the kinks of the triangular / capped diagrams.
      if (std::abs(fd.flux(rho + 1) - 2 * fd.flux(rho) + fd.flux(rho - 1)) > 1.0 &&
          fd.shape() != FdShape::greenshields && fd.shape() != FdShape::smooth)
        continue;
      if (std::abs(fd.flux(rho) - fd.capacity()) < 1.0) continue;
      EXPECT_NEAR(fd.dflux(rho), fdiff, 1e-3 * (1 + std::abs(fdiff))) << fd_shape_name(fd.shape())
                                                                      << " rho=" << rho;
    }
  }
}

TEST(FundamentalDiagram, CriticalDensityMaximisesFluxAndEnds) {
  for (const auto& fd : diagrams()) {
    double best = 0, arg = 0;
    for (int k = 0; k <= 100000; ++k) {
      const double rho = fd.rho_jam() * k / 100000.0;
      if (fd.flux(rho) > best + 1e-9) { best = fd.flux(rho); arg = rho; }
    }
    EXPECT_NEAR(fd.capacity(), best, 1e-6 * best);
    EXPECT_NEAR(fd.critical_density(), arg, 0.02);
    EXPECT_NEAR(fd.flux(0), 0, 1e-12);
    EXPECT_NEAR(fd.flux(fd.rho_jam()), 0, 1e-9);
    // Max wave speed bounds |F'| everywhere.
    for (double rho = 0; rho <= fd.rho_jam(); rho += 1)
      EXPECT_LE(std::abs(fd.dflux(rho)), fd.max_wave_speed() * (1 + 1e-12));
  }
}

TEST(FundamentalDiagram, DemandSupplyMonotoneAndMinIsFlux) {
  for (const auto& fd : diagrams()) {
    double prev_d = -1, prev_s = 1e300;
    for (double rho = 0; rho <= fd.rho_jam(); rho += 2.5) {
      const double d = fd.demand(rho), s = fd.supply(rho);
      EXPECT_GE(d, prev_d - 1e-9);
      EXPECT_LE(s, prev_s + 1e-9);
      EXPECT_NEAR(std::min(d, s), fd.flux(rho), 1e-9);
      prev_d = d; prev_s = s;
    }
  }
}

TEST(FundamentalDiagram, GodunovFluxIsMinOrMaxOverInterval) {
  // G(l, r) = min_{[l, r]} F when l <= r, max_{[r, l]} F when l > r.
  for (const auto& fd : diagrams()) {
    for (double l = 0; l <= 1000; l += 62.5) {
      for (double r = 0; r <= 1000; r += 62.5) {
        double ext = fd.flux(l);
        const double a = std::min(l, r), b = std::max(l, r);
        for (int k = 0; k <= 2000; ++k) {
          const double f = fd.flux(a + (b - a) * k / 2000.0);
          ext = l <= r ? std::min(ext, f) : std::max(ext, f);
        }
        // The sampled extremum is within Lipschitz constant x half a sample step of the true one.
        EXPECT_NEAR(godunov_flux(fd, l, r), ext, 1e-9 + fd.max_wave_speed() * (b - a) / 4000.0)
            << fd_shape_name(fd.shape()) << " l=" << l << " r=" << r;
      }
    }
  }
}
