// The BeATS importer: the HOV links beside the mainline (a lane group of their own,
// beats_lane_groups.cpp, or merged into the mainline cells beside them), and each link's
// fundamental diagram (BeATS defaults where the file gives none).
#include "envs/scenario/beats_importer.hpp"

#include <cmath>

#include "envs/scenario/merged_lanes.hpp"
#include "envs/scenario/validate.hpp"

namespace lwrl::beats_detail {

// HOV links beside the mainline are found; links the freeway model has no place for
// (streets, HOV links elsewhere) are left out.
void Importer::classify_links() {
  std::vector<const BeatsLink*> merged, dropped;
  for (const BeatsLink& l : net_.links) {
    if (l.type == LinkType::Hov) {
      auto b = node_x_.find(l.begin_node), e = node_x_.find(l.end_node);
      if (b != node_x_.end() && e != node_x_.end() && b->second < e->second) {
        merged.push_back(&l);
        hov_beside_.insert(l.id);
        for (std::size_t k = 0; k < chain_.size(); ++k) {
          const double x0 = node_x_[chain_[k]->begin_node], x1 = node_x_[chain_[k]->end_node];
          if (x0 >= b->second - 1e-9 && x1 <= e->second + 1e-9) hov_over_[k].push_back(&l);
        }
        continue;
      }
      dropped.push_back(&l);
    } else if (l.type == LinkType::Street) {
      dropped.push_back(&l);
    } else {
      continue;
    }
    dropped_.insert(l.id);
  }
  std::sort(merged.begin(), merged.end(), [&](const BeatsLink* a, const BeatsLink* b) {
    return node_x_.at(a->begin_node) < node_x_.at(b->begin_node);
  });
  hov_links_ = merged;
  if (!merged.empty() && opt_.hov == BeatsHov::lane_group)
    warn(merged.front()->line,
         std::to_string(merged.size()) + " HOV link(s) run beside the mainline (" +
             join_ids(merged) + "): HOV cells of their own beside the mainline cells, entered "
             "and left as the file's split ratios say (hov: merged puts them in the mainline)");
  if (!merged.empty() && opt_.hov == BeatsHov::merged)
    warn(merged.front()->line,
         std::to_string(merged.size()) + " HOV link(s) run beside the mainline (" +
             join_ids(merged) + "): merged into its cells, whose lanes and capacity are the "
             "general-purpose and HOV ones together (hov: merged, one vehicle type)");
  if (!dropped.empty())
    warn(dropped.front()->line,
         std::to_string(dropped.size()) + " link(s) are not part of the freeway corridor (" +
             join_ids(dropped) + ": street links, or HOV links that do not run beside the "
             "mainline): left out; split ratios into them go to the mainline and demand on "
             "them is ignored");
}

// The cell parameters of a mainline link from its fundamental diagram (BeATS defaults where
// the file gives none), with the HOV lanes beside it added: lanes and capacity summed, the
// speeds of the general-purpose lanes.
Cell Importer::link_cell(std::size_t k) {
  const BeatsLink& l = *chain_[k];
  const Cell c = link_diagram(l);
  auto hov = hov_over_.find(k);
  if (hov == hov_over_.end() || opt_.hov == BeatsHov::lane_group) return one_wave_speed(c, l);
  return merge_hov(c, l, hov->second);
}

// A link's own fundamental diagram (BeATS defaults where the file gives none).
Cell Importer::link_diagram(const BeatsLink& l) {
  Cell c;
  c.lanes = l.lanes;
  c.length_m = l.length_m;
  c.capacity_vph_per_lane = kDefaultCapacity_vph;
  c.free_flow_speed_kph = kDefaultFreeFlow_kph;
  c.congestion_speed_kph = kDefaultCongestion_kph;
  c.jam_density_vpkm_per_lane = 0;
  c.capacity_drop = 0;
  if (const BeatsFd* f = fd_of(l)) {
    if (!std::isnan(f->capacity_vph_per_lane)) c.capacity_vph_per_lane = f->capacity_vph_per_lane;
    if (!std::isnan(f->free_flow_speed_kph)) c.free_flow_speed_kph = f->free_flow_speed_kph;
    if (!std::isnan(f->congestion_speed_kph)) c.congestion_speed_kph = f->congestion_speed_kph;
    if (!std::isnan(f->jam_density_vpkm_per_lane))
      c.jam_density_vpkm_per_lane = f->jam_density_vpkm_per_lane;
    // BeATS gives the drop as a flow per lane; the Scenario as a fraction of capacity.
    if (!std::isnan(f->capacity_drop_vph_per_lane) && c.capacity_vph_per_lane > 0)
      c.capacity_drop = f->capacity_drop_vph_per_lane / c.capacity_vph_per_lane;
  } else {
    no_fd_.push_back(&l);
  }
  return c;
}

// The HOV lanes beside mainline link l merged into its cell: lanes and capacity summed.
Cell Importer::merge_hov(Cell c, const BeatsLink& l, const std::vector<const BeatsLink*>& beside) {
  std::vector<Cell> hov;
  for (const BeatsLink* h : beside) hov.push_back(link_diagram(*h));
  return one_wave_speed(merged_cell(c, hov), l);
}

// One congested wave speed per cell (scenario.hpp): a jam density alone defines it,
// w = C / (k_jam - C / vf); a jam density that disagrees with the file's congestion speed
// (BeATS would run a trapezoid there) gives way to that speed, k_jam = C / vf + C / w.
Cell Importer::one_wave_speed(Cell c, const BeatsLink& l) {
  if (!(c.jam_density_vpkm_per_lane > c.critical_density())) return c;
  const BeatsFd* f = fd_of(l);
  const bool file_w = f && !std::isnan(f->congestion_speed_kph);
  const double w = c.congestion_wave_kph();
  if (!file_w) {
    c.congestion_speed_kph = w;
  } else if (std::abs(w - c.congestion_speed_kph) > kWaveSpeedTolerance * w) {
    c.jam_density_vpkm_per_lane = 0;
    wave_repaired_.push_back(&l);
  }
  return c;
}
}  // namespace lwrl::beats_detail
