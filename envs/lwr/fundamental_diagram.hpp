#pragma once
// Fundamental diagrams F(rho) of the LWR model (paper appendix A; LeVeque 2002, ch. 11):
// Greenshields, triangular and a smooth concave "generalised Greenshields" one, each optionally
// capped at a capacity (a flat top, which is how accidents lower the maximum flow).
// Unit-agnostic: the envs use density in veh/mi (all lanes), flow in veh/h, speeds in mph.
#include <limits>
#include <string>

namespace lwrl::lwr {

enum class FdShape { greenshields, triangular, smooth };
FdShape fd_shape_from_name(const std::string& name);  // "greenshields" | "triangular" | "smooth"
std::string fd_shape_name(FdShape s);

class FundamentalDiagram {
 public:
  // F = vf rho (1 - rho/rho_jam).
  static FundamentalDiagram greenshields(double vf, double rho_jam);
  // F = min(vf rho, w (rho_jam - rho)).
  static FundamentalDiagram triangular(double vf, double w, double rho_jam);
  // F = vf rho (1 - (rho/rho_jam)^p), p >= 1: concave, smooth, p = 1 is Greenshields.
  static FundamentalDiagram smooth(double vf, double rho_jam, double exponent);
  // The same diagram with F capped at `cap` (F becomes min(F, cap)); cap >= max F changes nothing.
  FundamentalDiagram with_capacity(double cap) const;

  FdShape shape() const { return shape_; }
  double vf() const { return vf_; }
  double w() const { return w_; }
  double rho_jam() const { return rho_jam_; }
  double exponent() const { return p_; }

  double flux(double rho) const;
  double dflux(double rho) const;          // F'(rho) (0 on a capacity plateau)
  double critical_density() const;         // smallest rho with F(rho) = capacity()
  double capacity() const;                 // max F
  // Supply/demand form of the Godunov flux (Lebacque 1996; Daganzo 1994):
  // D(rho) = F(min(rho, rho_c)) (non-decreasing), S(rho) = F(max(rho, rho_c)) (non-increasing).
  double demand(double rho) const;
  double supply(double rho) const;
  double max_wave_speed() const;           // max |F'| over [0, rho_jam] (for the CFL condition)

 private:
  double shape_flux(double rho) const;     // F without the cap
  double shape_critical() const;           // argmax of F without the cap
  FdShape shape_ = FdShape::greenshields;
  double vf_ = 1, w_ = 1, rho_jam_ = 1, p_ = 1;
  double cap_ = std::numeric_limits<double>::infinity();
};

// Godunov flux G(l, r) = min(D(l), S(r)) for a concave F (Lebacque 1996).
inline double godunov_flux(const FundamentalDiagram& fd, double rho_l, double rho_r) {
  const double d = fd.demand(rho_l), s = fd.supply(rho_r);
  return d < s ? d : s;
}

}  // namespace lwrl::lwr
