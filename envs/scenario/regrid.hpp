#pragma once
// Re-gridding of a uniform link into CTM cells (docs/ctm.md): round(length / target) cells of
// equal length, at least one, each keeping the link's lanes and fundamental diagram.
#include <vector>

#include "envs/scenario/scenario.hpp"

namespace lwrl {

// Number of cells for a link of `length_m` with cells of about `target_cell_m`; more than
// kMaxCells (validate.hpp) comes back as kMaxCells + 1.
int regrid_count(double length_m, double target_cell_m);
// Appends the cells of one link to `out`: `count` cells (regrid_count when count <= 0) of
// length length_m / count with the parameters of `fd` (its length_m is ignored).
void append_link_cells(const Cell& fd, double length_m, double target_cell_m, int count,
                       std::vector<Cell>& out);

}  // namespace lwrl
