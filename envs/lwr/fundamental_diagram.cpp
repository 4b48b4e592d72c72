#include "envs/lwr/fundamental_diagram.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace lwrl::lwr {

FdShape fd_shape_from_name(const std::string& name) {
  if (name == "greenshields") return FdShape::greenshields;
  if (name == "triangular") return FdShape::triangular;
  if (name == "smooth") return FdShape::smooth;
  throw InputError("fundamental diagram: expected greenshields, triangular or smooth, got \"" +
                   name + "\"");
}

std::string fd_shape_name(FdShape s) {
  switch (s) {
    case FdShape::greenshields: return "greenshields";
    case FdShape::triangular: return "triangular";
    case FdShape::smooth: return "smooth";
  }
  return "?";
}

FundamentalDiagram FundamentalDiagram::greenshields(double vf, double rho_jam) {
  FundamentalDiagram f;
  f.shape_ = FdShape::greenshields;
  f.vf_ = vf; f.rho_jam_ = rho_jam; f.p_ = 1; f.w_ = vf;
  return f;
}

FundamentalDiagram FundamentalDiagram::triangular(double vf, double w, double rho_jam) {
  FundamentalDiagram f;
  f.shape_ = FdShape::triangular;
  f.vf_ = vf; f.w_ = w; f.rho_jam_ = rho_jam;
  return f;
}

FundamentalDiagram FundamentalDiagram::smooth(double vf, double rho_jam, double exponent) {
  FundamentalDiagram f;
  f.shape_ = FdShape::smooth;
  f.vf_ = vf; f.rho_jam_ = rho_jam; f.p_ = exponent; f.w_ = exponent * vf;
  return f;
}

FundamentalDiagram FundamentalDiagram::with_capacity(double cap) const {
  FundamentalDiagram f = *this;
  f.cap_ = cap;
  return f;
}

double FundamentalDiagram::shape_flux(double rho) const {
  switch (shape_) {
    case FdShape::greenshields: return vf_ * rho * (1.0 - rho / rho_jam_);
    case FdShape::triangular: return std::min(vf_ * rho, w_ * (rho_jam_ - rho));
    case FdShape::smooth: return vf_ * rho * (1.0 - std::pow(rho / rho_jam_, p_));
  }
  return 0;
}

double FundamentalDiagram::shape_critical() const {
  switch (shape_) {
    case FdShape::greenshields: return 0.5 * rho_jam_;
    case FdShape::triangular: return w_ * rho_jam_ / (vf_ + w_);
    case FdShape::smooth: return rho_jam_ * std::pow(1.0 + p_, -1.0 / p_);  // F' = 0
  }
  return 0;
}

double FundamentalDiagram::capacity() const {
  return std::min(cap_, shape_flux(shape_critical()));
}

double FundamentalDiagram::flux(double rho) const { return std::min(shape_flux(rho), cap_); }

double FundamentalDiagram::dflux(double rho) const {
  if (shape_flux(rho) > cap_) return 0.0;  // on the plateau
  switch (shape_) {
    case FdShape::greenshields: return vf_ * (1.0 - 2.0 * rho / rho_jam_);
    case FdShape::triangular: return rho < shape_critical() ? vf_ : -w_;
    case FdShape::smooth: return vf_ * (1.0 - (1.0 + p_) * std::pow(rho / rho_jam_, p_));
  }
  return 0;
}

double FundamentalDiagram::critical_density() const {
  const double rc = shape_critical();
  if (cap_ >= shape_flux(rc)) return rc;
  switch (shape_) {
    case FdShape::greenshields:  // vf rho (1 - rho/rj) = cap, free-flow root
      return 0.5 * rho_jam_ * (1.0 - std::sqrt(std::max(0.0, 1.0 - 4.0 * cap_ / (vf_ * rho_jam_))));
    case FdShape::triangular: return cap_ / vf_;
    case FdShape::smooth: {  // F is increasing on [0, rc]: bisection
      double lo = 0, hi = rc;
      for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (shape_flux(mid) < cap_ ? lo : hi) = mid;
      }
      return hi;
    }
  }
  return rc;
}

double FundamentalDiagram::demand(double rho) const {
  return std::min(shape_flux(std::min(rho, shape_critical())), cap_);
}

double FundamentalDiagram::supply(double rho) const {
  return std::min(shape_flux(std::max(rho, shape_critical())), cap_);
}

double FundamentalDiagram::max_wave_speed() const {
  // |F'| is largest at rho = 0 (vf) or rho = rho_jam (w, or p vf for the smooth diagram).
  switch (shape_) {
    case FdShape::greenshields: return vf_;
    case FdShape::triangular: return std::max(vf_, w_);
    case FdShape::smooth: return std::max(vf_, p_ * vf_);
  }
  return vf_;
}

}  // namespace lwrl::lwr
