#include "envs/lwr/godunov.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"

namespace lwrl::lwr {

void CellParams::assign(int cells, const FundamentalDiagram& fd, double cap) {
  vf.assign(cells, fd.vf());
  w.assign(cells, fd.w());
  rho_jam.assign(cells, fd.rho_jam());
  capacity.assign(cells, cap);
}

void check_cfl(double dt, double dx, double max_wave_speed, const char* units) {
  // CFL (Courant-Friedrichs-Lewy): dt <= dx / max |F'|.
  if (dt * max_wave_speed <= dx * (1.0 + 1e-12)) return;
  std::ostringstream os;
  os << "CFL condition violated: dt = " << dt << ", dx = " << dx
     << ", max wave speed = " << max_wave_speed << (units[0] ? " (" : "") << units
     << (units[0] ? ")" : "") << ": need dt <= dx / max wave speed = " << dx / max_wave_speed;
  throw InputError(os.str());
}

Godunov::Godunov(FdShape shape, int cells, double dx, double dt, double exponent)
    : shape_(shape), n_(cells), dx_(dx), dt_(dt), p_(exponent) {
  if (cells < 1) throw InputError("Godunov: need at least one cell");
  if (!(dx > 0) || !(dt > 0)) throw InputError("Godunov: dx and dt must be positive");
  const std::size_t n = static_cast<std::size_t>(cells);
  rho_.assign(n, 0.0); dem_.assign(n, 0.0); sup_.assign(n, 0.0); qmax_.assign(n, 0.0);
  rc_.assign(n, 0.0); keep_.assign(n, 1.0); inv_keep_.assign(n, 1.0); ramp_dem_.assign(n, 0.0);
  ramp_flow_.assign(n, 0.0); off_flow_.assign(n, 0.0); flux_.assign(n + 1, 0.0);
  FundamentalDiagram fd = FundamentalDiagram::greenshields(1, 1);
  if (shape == FdShape::triangular) fd = FundamentalDiagram::triangular(dx / dt, dx / dt, 1);
  if (shape == FdShape::smooth) fd = FundamentalDiagram::smooth(dx / dt / std::max(1.0, exponent), 1, exponent);
  if (shape == FdShape::greenshields) fd = FundamentalDiagram::greenshields(dx / dt, 1);
  set_uniform(fd);
}

void Godunov::set_uniform(const FundamentalDiagram& fd) {
  const double big = std::numeric_limits<double>::infinity();
  params_.assign(n_, fd, fd.capacity() < big ? fd.capacity() : big);
  params_changed();
}

FundamentalDiagram Godunov::cell_diagram(int i) const {
  FundamentalDiagram fd = FundamentalDiagram::greenshields(params_.vf[i], params_.rho_jam[i]);
  if (shape_ == FdShape::triangular)
    fd = FundamentalDiagram::triangular(params_.vf[i], params_.w[i], params_.rho_jam[i]);
  if (shape_ == FdShape::smooth)
    fd = FundamentalDiagram::smooth(params_.vf[i], params_.rho_jam[i], p_);
  return fd.with_capacity(params_.capacity[i]);
}

void Godunov::params_changed() {
  if (params_.cells() != n_ || params_.w.size() != params_.vf.size() ||
      params_.rho_jam.size() != params_.vf.size() || params_.capacity.size() != params_.vf.size())
    throw std::logic_error("Godunov: per-cell parameter arrays must have one entry per cell");
  double speed = 0;
  for (int i = 0; i < n_; ++i) {
    const FundamentalDiagram fd = cell_diagram(i);
    speed = std::max(speed, fd.max_wave_speed());
    rc_[i] = shape_ == FdShape::greenshields ? 0.5 * params_.rho_jam[i]
             : shape_ == FdShape::triangular
                 ? params_.w[i] * params_.rho_jam[i] / (params_.vf[i] + params_.w[i])
                 : params_.rho_jam[i] * std::pow(1.0 + p_, -1.0 / p_);
    qmax_[i] = fd.capacity();
  }
  max_speed_ = speed;
  check_cfl(dt_, dx_, max_speed_);
}

void Godunov::set_split_ratio(int cell, double beta) {
  if (!(beta >= 0.0 && beta < 1.0))
    throw InputError("Godunov: split ratio must be in [0, 1), got " + std::to_string(beta));
  keep_.at(cell) = 1.0 - beta;
  inv_keep_[cell] = 1.0 / (1.0 - beta);
  has_split_ = false;
  for (double k : keep_) has_split_ = has_split_ || k != 1.0;
}

void Godunov::set_ramp_demand(int cell, double demand) {
  ramp_dem_.at(cell) = std::max(0.0, demand);
  has_ramps_ = true;
}

double Godunov::vehicles() const {
  double s = 0;
  for (double r : rho_) s += r;
  return s * dx_;
}

// D_i = min(F(min(rho, rho_c)), cap), S_i = min(F(max(rho, rho_c)), cap) for every cell.
template <FdShape S>
void Godunov::demand_supply() {
  const double* rho = rho_.data();
  const double* vf = params_.vf.data();
  const double* w = params_.w.data();
  const double* rj = params_.rho_jam.data();
  const double* rc = rc_.data();
  const double* qm = qmax_.data();
  double* d = dem_.data();
  double* s = sup_.data();
  for (int i = 0; i < n_; ++i) {
    const double r = rho[i];
    if constexpr (S == FdShape::triangular) {
      d[i] = std::min(vf[i] * r, qm[i]);
      s[i] = std::min(w[i] * (rj[i] - r), qm[i]);
    } else if constexpr (S == FdShape::greenshields) {
      const double lo = std::min(r, rc[i]), hi = std::max(r, rc[i]);
      const double k = vf[i] / rj[i];
      d[i] = std::min(k * lo * (rj[i] - lo), qm[i]);
      s[i] = std::min(k * hi * (rj[i] - hi), qm[i]);
    } else if (p_ == 2.0) {  // the default smooth diagram: no pow() in the inner loop
      const double lo = std::min(r, rc[i]) / rj[i], hi = std::max(r, rc[i]) / rj[i];
      d[i] = std::min(vf[i] * rj[i] * lo * (1.0 - lo * lo), qm[i]);
      s[i] = std::min(vf[i] * rj[i] * hi * (1.0 - hi * hi), qm[i]);
    } else {
      const double lo = std::min(r, rc[i]), hi = std::max(r, rc[i]);
      d[i] = std::min(vf[i] * lo * (1.0 - std::pow(lo / rj[i], p_)), qm[i]);
      s[i] = std::min(vf[i] * hi * (1.0 - std::pow(hi / rj[i], p_)), qm[i]);
    }
  }
}

const StepFlows& Godunov::step(double inflow_demand) {
  switch (shape_) {
    case FdShape::greenshields: demand_supply<FdShape::greenshields>(); break;
    case FdShape::triangular: demand_supply<FdShape::triangular>(); break;
    case FdShape::smooth: demand_supply<FdShape::smooth>(); break;
  }
  double* f = flux_.data();
  const double* d = dem_.data();
  const double* s = sup_.data();
  double* rho = rho_.data();
  const double c = dt_ / dx_;
  // Interface fluxes (mainline part): upstream ghost, interior, downstream ghost.
  f[0] = std::min(std::max(0.0, inflow_demand), s[0]);
  if (has_split_) {
    const double* keep = keep_.data();
    for (int k = 1; k < n_; ++k) f[k] = std::min(keep[k - 1] * d[k - 1], s[k]);
    f[n_] = std::min(keep[n_ - 1] * d[n_ - 1], exit_supply_);
  } else {
    for (int k = 1; k < n_; ++k) f[k] = std::min(d[k - 1], s[k]);
    f[n_] = std::min(d[n_ - 1], exit_supply_);
  }
  last_ = StepFlows{};
  last_.inflow = f[0];
  last_.outflow = f[n_];
  if (has_ramps_) {  // mainline priority: ramps take what supply is left
    double sum = 0;
    for (int i = 0; i < n_; ++i) {
      const double r = std::min(ramp_dem_[i], std::max(0.0, s[i] - f[i]));
      ramp_flow_[i] = r;
      sum += r;
    }
    last_.ramp_in = sum;
  }
  if (has_split_) {
    const double* inv_keep = inv_keep_.data();
    const double* r = ramp_flow_.data();
    double out = 0;
    for (int i = 0; i < n_; ++i) {
      const double q = f[i + 1] * inv_keep[i];  // total exit flow of cell i
      off_flow_[i] = q - f[i + 1];
      out += off_flow_[i];
      rho[i] += c * (f[i] + r[i] - q);
    }
    last_.ramp_out = out;
  } else if (has_ramps_) {
    const double* r = ramp_flow_.data();
    for (int i = 0; i < n_; ++i) rho[i] += c * (f[i] + r[i] - f[i + 1]);
  } else {
    for (int i = 0; i < n_; ++i) rho[i] += c * (f[i] - f[i + 1]);
  }
  return last_;
}

}  // namespace lwrl::lwr
