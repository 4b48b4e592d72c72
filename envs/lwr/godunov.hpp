#pragma once
// Godunov scheme for the LWR model on a 1-D domain of `cells` cells with two ghost cells
// (paper appendix A; LeVeque 2002, ch. 12):
//   rho_i^{n+1} = rho_i^n + dt/dx (f_{i-1/2} + r_i - q_i),   f = min(D(left), S(right)),
// where the upstream ghost cell carries the inflow demand (the boundary action), the downstream
// ghost cell a supply (infinite = free outflow, finite = a supply-limited exit), r_i is the
// admitted on-ramp inflow of cell i and q_i its total exit flow, of which a split ratio beta_i
// leaves by an off-ramp at the cell's downstream end (CTM diverge: f_{i+1/2} = min((1-beta_i)
// D_i, S_{i+1}), q_i = f_{i+1/2} / (1 - beta_i)). On-ramps merge with mainline priority:
// r_i = min(ramp demand, S_i - f_{i-1/2}), so no cell ever receives more than its supply.
// Parameters are per cell and may change between steps (accidents, randomisation); call
// params_changed() after editing them. step() allocates nothing.
#include <limits>
#include <vector>

#include "core/span.hpp"
#include "envs/lwr/fundamental_diagram.hpp"

namespace lwrl::lwr {

// Per-cell fundamental-diagram parameters (the shape and the smooth exponent are global).
struct CellParams {
  std::vector<double> vf, w, rho_jam, capacity;  // capacity: cap on F (inf = none)
  void assign(int cells, const FundamentalDiagram& fd, double cap);
  int cells() const { return static_cast<int>(vf.size()); }
};

// Throws InputError "CFL condition violated: dt = ..., dx = ..., max wave speed = ..." when
// dt * max_wave_speed > dx. `units` names the units of dt/dx/speed in the message.
void check_cfl(double dt, double dx, double max_wave_speed, const char* units = "");

// Flows of the last step (rates, in flow units: veh per unit time).
struct StepFlows {
  double inflow = 0;    // admitted at the upstream boundary
  double outflow = 0;   // through the downstream boundary
  double ramp_in = 0;   // sum of admitted on-ramp inflows
  double ramp_out = 0;  // sum of off-ramp outflows
};

class Godunov {
 public:
  Godunov(FdShape shape, int cells, double dx, double dt, double exponent = 2.0);

  int cells() const { return n_; }
  double dx() const { return dx_; }
  double dt() const { return dt_; }
  FdShape shape() const { return shape_; }

  // Per-cell parameters; edit, then params_changed() (recomputes derived values, checks CFL).
  CellParams& params() { return params_; }
  const CellParams& params() const { return params_; }
  void set_uniform(const FundamentalDiagram& fd);  // same diagram (incl. its cap) in every cell
  void params_changed();
  double max_wave_speed() const { return max_speed_; }
  FundamentalDiagram cell_diagram(int i) const;

  // Boundary and source terms.
  void set_exit_supply(double s) { exit_supply_ = s; }  // infinity: free outflow
  double exit_supply() const { return exit_supply_; }
  // Off-ramp split ratio beta_i in [0, 1) at the downstream end of cell i.
  void set_split_ratio(int cell, double beta);
  // On-ramp demand (flow) into cell i; admitted as far as the cell's supply allows.
  void set_ramp_demand(int cell, double demand);
  span<const double> ramp_flows() const { return ramp_flow_; }     // admitted, last step
  span<const double> offramp_flows() const { return off_flow_; }   // last step

  span<double> density() { return rho_; }
  span<const double> density() const { return rho_; }
  // Interface fluxes f_{i-1/2}, i = 0..cells (mainline, after the off-ramp split), last step.
  span<const double> fluxes() const { return flux_; }
  double vehicles() const;  // sum rho_i dx

  // One time step with upstream inflow demand `inflow_demand` (>= 0).
  const StepFlows& step(double inflow_demand);
  const StepFlows& last() const { return last_; }

 private:
  template <FdShape S> void demand_supply();
  FdShape shape_;
  int n_;
  double dx_, dt_, p_;
  CellParams params_;
  std::vector<double> rho_, dem_, sup_, qmax_, rc_, keep_, inv_keep_, ramp_dem_, ramp_flow_,
      off_flow_, flux_;
  bool has_split_ = false, has_ramps_ = false;
  double exit_supply_ = std::numeric_limits<double>::infinity();
  double max_speed_ = 0;
  StepFlows last_;
};

}  // namespace lwrl::lwr
