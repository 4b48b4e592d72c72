#pragma once
// The CTM's checks of a scenario's profiles and its error message (ctm.cpp and
// multi_class_layout.cpp): InputError "scenario 'NAME': what".
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "envs/scenario/scenario.hpp"

namespace lwrl::ctm_detail {

[[noreturn]] inline void bad(const Scenario& s, const std::string& what) {
  throw InputError("scenario '" + s.name + "': " + what);
}

// Every value finite and in [0, hi] (NaN allowed where nan_ok: unknown ratios), a positive dt.
inline bool finite_non_negative(const Profile& p,
                                double hi = std::numeric_limits<double>::infinity(),
                                bool nan_ok = false) {
  for (double v : p.values)
    if (!(nan_ok && std::isnan(v)) && (!std::isfinite(v) || v < 0 || v > hi)) return false;
  return std::isfinite(p.dt_s) && p.dt_s > 0 && std::isfinite(p.start_s);
}

}  // namespace lwrl::ctm_detail
