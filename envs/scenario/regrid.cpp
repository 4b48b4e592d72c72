#include "envs/scenario/regrid.hpp"

#include <algorithm>
#include <cmath>

#include "envs/scenario/validate.hpp"

namespace lwrl {

int regrid_count(double length_m, double target_cell_m) {
  const double n = std::round(length_m / target_cell_m);
  if (!(n <= kMaxCells)) return kMaxCells + 1;  // too many (or NaN): the callers reject it
  return std::max(1, static_cast<int>(n));
}

void append_link_cells(const Cell& fd, double length_m, double target_cell_m, int count,
                       std::vector<Cell>& out) {
  const int n = count > 0 ? count : regrid_count(length_m, target_cell_m);
  Cell c = fd;
  c.length_m = length_m / n;
  for (int i = 0; i < n; ++i) out.push_back(c);
}

}  // namespace lwrl
