// BeATS XML -> Scenario: the mainline is a path of Freeway (and Interconnect) links
// (beats_topology.hpp: branches leave it as unmetered exits, merges join it as unmetered
// inflows), with the HOV links that run beside it merged in,
// re-gridded into cells (BeatsRegrid); each On-Ramp merges into the cell downstream of its
// node, each Off-Ramp leaves the cell upstream of its node; demands come from the ramp's own
// link or the Source link feeding it; split ratios are normalised and filled as BeATS does
// (beats_splits.hpp). What the freeway model cannot hold (street links, HOV links off the
// mainline) is left out with a warning; what is meaningless is an InputError.
#include "envs/scenario/beats_importer.hpp"

#include <cmath>
#include <sstream>

#include "core/log.hpp"
#include "envs/scenario/regrid.hpp"
#include "envs/scenario/validate.hpp"

namespace lwrl::beats_detail {

Scenario Importer::run() {
  if (!(opt_.cell_length_m > 0) || !(opt_.sim_dt_s > 0))
    throw InputError(net_.file + ": import options: cell_length_m and sim_dt_s must be positive");
  Scenario s;
  s.name = net_.name;
  s.sim_dt_s = opt_.sim_dt_s;
  find_chain();
  classify_links();
  make_cells(s);
  make_hov_cells(s);
  estimate_offramp_splits();
  attach_ramps(s);
  compose_shared_nodes(s);
  initial_state(s);
  sort_ramps_by_cell(s);
  make_lane_choices(s);
  summary_warnings();
  return s;
}

// What the file holds, by link type: "230 street links".
std::string Importer::type_counts() const {
  std::map<std::string, int> n;
  for (const BeatsLink& l : net_.links) ++n[link_type_name(l.type)];
  std::string s;
  for (const auto& [t, c] : n) s += (s.empty() ? "" : ", ") + std::to_string(c) + " " + t;
  return s + " link(s)";
}

// The mainline path (beats_topology.hpp); what branches off it or merges into it is reported.
void Importer::find_chain() {
  bool any = false;
  for (const BeatsLink& l : net_.links) any = any || is_mainline(l);
  if (!any)
    throw InputError(net_.at(net_.links.front().line) + ": not a freeway corridor: the freeway environment needs a "
                     "mainline of Freeway links (one chain from an upstream to a downstream "
                     "end) with on-ramps to meter and off-ramps; this file holds " +
                     type_counts() + " and no Freeway link");
  mainline_ = find_mainline(net_, opt_.mainline_start, opt_.mainline_end);
  chain_ = mainline_.chain;
  const std::string how = opt_.mainline_end.empty() && opt_.mainline_start.empty()
                              ? "the longest path of Freeway links is the mainline (set "
                                "mainline_end or mainline_start to choose another)"
                              : "the mainline is the path through the given mainline_start / "
                                "mainline_end";
  for (const BeatsLink* b : mainline_.branches)
    warn(b->line, "the mainline branches at node " + b->begin_node + " into link " + b->id +
                      ": " + how + "; link " + b->id + " is an unmetered exit with the node's "
                      "split ratio and its capacity");
  for (const BeatsLink* m : mainline_.merges)
    warn(m->line, "link " + m->id + " merges into the mainline at node " + m->end_node + ": " +
                      how + "; it is an unmetered inflow with the demand that feeds it");
  std::vector<const BeatsLink*> rest;
  for (const BeatsLink& l : net_.links)
    if (mainline_.off_path.count(l.id) &&
        std::find(mainline_.branches.begin(), mainline_.branches.end(), &l) == mainline_.branches.end() &&
        std::find(mainline_.merges.begin(), mainline_.merges.end(), &l) == mainline_.merges.end())
      rest.push_back(&l);
  if (!rest.empty())
    warn(rest.front()->line, std::to_string(rest.size()) + " Freeway link(s) off the mainline (" +
                                 join_ids(rest) + ") left out");
  // Node positions along the mainline: node_x_[n] in m from the upstream end.
  double x = 0;
  node_x_[chain_[0]->begin_node] = 0;
  for (const BeatsLink* l : chain_) {
    x += l->length_m;
    node_x_[l->end_node] = x;
  }
  head_node_ = chain_.front()->begin_node;
  tail_node_ = chain_.back()->end_node;
}

void Importer::make_cells(Scenario& s) {
  std::vector<Cell> link_cells;
  double fastest_kph = 0;
  for (std::size_t k = 0; k < chain_.size(); ++k) {
    link_cells.push_back(link_cell(k));
    // Checked on the link's own length; the cell length is checked below.
    Cell probe = link_cells.back();
    probe.length_m = std::numeric_limits<double>::max();
    const std::string problem = cell_problem(probe, opt_.sim_dt_s);
    if (!problem.empty()) fail(*chain_[k], problem);
    fastest_kph = std::max({fastest_kph, probe.free_flow_speed_kph, probe.congestion_speed_kph});
  }
  const double total_m = node_x_[tail_node_];
  double cells = 0;  // before any allocation: a length in the wrong unit must not OOM
  if (opt_.regrid == BeatsRegrid::per_link) {
    for (const BeatsLink* l : chain_) cells += regrid_count(l->length_m, opt_.cell_length_m);
  } else {
    cells = std::max(static_cast<double>(chain_.size()), std::ceil(total_m / opt_.cell_length_m - 1e-9));
  }
  if (!(cells <= kMaxCells))
    throw InputError(net_.file + ": the mainline (" + std::to_string(total_m) +
                     " m) re-gridded into cells of " + std::to_string(opt_.cell_length_m) +
                     " m would have " + std::to_string(cells) + " cells, at most " +
                     std::to_string(kMaxCells) + ": check the link lengths and units");
  if (opt_.regrid == BeatsRegrid::per_link) {
    for (std::size_t k = 0; k < chain_.size(); ++k) {
      node_boundary_[chain_[k]->begin_node] = static_cast<int>(s.cells.size());
      append_link_cells(link_cells[k], chain_[k]->length_m, opt_.cell_length_m, 0, s.cells);
    }
    node_boundary_[tail_node_] = static_cast<int>(s.cells.size());
  } else {
    // Cells no longer than cell_length_m and never fewer than the file has links, unless
    // cells that short break the CFL condition (a vehicle crossing a cell in one step).
    int n = static_cast<int>(cells);
    const double cfl_m = fastest_kph / 3.6 * opt_.sim_dt_s;
    const int n_cfl = static_cast<int>(std::floor(total_m / cfl_m * (1 + 1e-12)));
    if (n > n_cfl && n_cfl >= 1) {
      std::ostringstream os;
      os << "the mainline (" << total_m << " m, " << chain_.size() << " links) re-gridded into "
         << n_cfl << " cells of " << total_m / n_cfl << " m, not " << n
         << ": shorter cells would break the CFL condition at " << fastest_kph
         << " km/h and sim_dt_s " << opt_.sim_dt_s << " s";
      warn(chain_.front()->line, os.str());
      n = n_cfl;
    }
    dx_ = total_m / n;
    // Each cell takes the link that covers most of it (two pointers over the link ends).
    std::size_t k = 0;
    double link_begin = 0;
    for (int j = 0; j < n; ++j) {
      const double a = j * dx_, b = (j + 1) * dx_;
      while (k + 1 < chain_.size() && link_begin + chain_[k]->length_m <= a) {
        link_begin += chain_[k]->length_m;
        ++k;
      }
      std::size_t best = k;
      double best_cover = -1, lb = link_begin;
      for (std::size_t q = k; q < chain_.size() && lb < b; lb += chain_[q]->length_m, ++q) {
        const double cover = std::min(b, lb + chain_[q]->length_m) - std::max(a, lb);
        if (cover > best_cover + 1e-9) {
          best_cover = cover;
          best = q;
        }
      }
      Cell c = link_cells[best];
      c.length_m = dx_;
      s.cells.push_back(c);
    }
    for (const auto& [node, x] : node_x_)
      node_boundary_[node] = static_cast<int>(std::lround(x / dx_));
  }
  for (std::size_t j = 0; j < s.cells.size(); ++j) {
    const std::string problem = cell_problem(s.cells[j], opt_.sim_dt_s);
    if (!problem.empty())
      throw InputError(net_.file + ": cell " + std::to_string(j) + " of the re-gridded mainline: " +
                       problem);
  }
}

// Where the day starts: the initial densities' time when the file gives densities on the
// corridor, else the earliest start of its demand profiles (none: not given).
void Importer::initial_state(Scenario& s) {
  std::vector<double> link_density(chain_.size(), 0.0);  // veh/km, all lanes (+ HOV beside)
  bool any = false;
  for (std::size_t k = 0; k < chain_.size(); ++k) {
    std::vector<const BeatsLink*> here = {chain_[k]};
    if (hov_over_.count(k) && !lane_groups())
      for (const BeatsLink* h : hov_over_.at(k)) here.push_back(h);
    for (const BeatsLink* l : here) {
      auto it = net_.initial_density_vpkm.find(l->id);
      if (it == net_.initial_density_vpkm.end()) continue;
      link_density[k] += it->second;
      any = any || it->second > 0;
    }
  }
  if (lane_groups())
    for (const BeatsLink* h : hov_links_)
      if (auto it = net_.initial_density_vpkm.find(h->id); it != net_.initial_density_vpkm.end() && it->second > 0)
        any = true;
  if (any) {
    s.day_start_s = net_.initial_density_time_s;
    std::vector<double> begin(chain_.size());
    for (std::size_t k = 0; k < chain_.size(); ++k) begin[k] = node_x_.at(chain_[k]->begin_node);
    double x = 0;
    int capped = 0;
    for (std::size_t j = 0; j < s.cells.size(); ++j) {
      const double a = x, b = x + s.cells[j].length_m;
      double veh = 0;
      for (std::size_t k = 0; k < chain_.size(); ++k) {
        const double cover = std::min(b, begin[k] + chain_[k]->length_m) - std::max(a, begin[k]);
        if (cover > 0) veh += link_density[k] * cover / 1000;
      }
      const double jam = s.cells[j].jam_density() * s.cells[j].lanes * s.cells[j].length_m / 1000;
      if (veh > jam) {
        veh = jam;
        ++capped;
      }
      s.initial_vehicles.push_back(veh);
      x = b;
    }
    for (std::size_t h = 0; h < s.hov_cells.size(); ++h) {
      HovCell& c = s.hov_cells[h];
      auto it = net_.initial_density_vpkm.find(hov_cell_link_[h]->id);
      const double veh = it == net_.initial_density_vpkm.end() ? 0.0 : it->second * c.cell.length_m / 1000;
      const double jam = c.cell.jam_density() * c.cell.lanes * c.cell.length_m / 1000;
      if (veh > jam) ++capped;
      c.initial_vehicles = std::min(veh, jam);
    }
    if (capped > 0)
      warn(net_.initial_density_line, "initial densities above jam density on " +
                                          std::to_string(capped) + " cell(s): capped at jam density");
    return;
  }
  double start = HUGE_VAL;
  for (const auto& [link, p] : net_.demand_vph) start = std::min(start, p.start_s);
  if (std::isfinite(start)) s.day_start_s = start;
}

void Importer::summary_warnings() {
  if (net_.vehicle_types > 1) {
    std::string names;
    for (const std::string& n : net_.vehicle_type_names) names += (names.empty() ? "" : ", ") + n;
    warn(net_.vehicle_types_line,
         std::to_string(net_.vehicle_types) + " vehicle types (" + names + "): " +
             (lane_groups() ? "each with its own demand and lane choices into the HOV lanes; "
                              "off-ramp split ratios averaged over them"
                            : "demands summed, split ratios averaged over them (one vehicle "
                              "type without HOV lanes of their own)"));
  }
  if (!wave_repaired_.empty()) {
    std::sort(wave_repaired_.begin(), wave_repaired_.end());
    wave_repaired_.erase(std::unique(wave_repaired_.begin(), wave_repaired_.end()),
                         wave_repaired_.end());
    warn(wave_repaired_.front()->line,
         std::to_string(wave_repaired_.size()) + " link(s) give a jam density that disagrees "
         "with their congestion speed (" + join_ids(wave_repaired_) + "): the congestion speed "
         "is kept and the jam density taken as C/vf + C/w (lwrl's diagram is triangular)");
  }
  if (!no_fd_.empty()) {
    std::sort(no_fd_.begin(), no_fd_.end());
    no_fd_.erase(std::unique(no_fd_.begin(), no_fd_.end()), no_fd_.end());
    warn(no_fd_.front()->line, std::to_string(no_fd_.size()) +
                                   " link(s) without a fundamental diagram (" + join_ids(no_fd_) +
                                   "): BeATS's default, 2400 veh/h/lane, 60 mph free flow, "
                                   "20 mph congestion wave");
  }
  if (unknown_filled_ > 0)
    warn(unknown_line_, std::to_string(unknown_filled_) + " unknown split ratios (-1 or not given) at " +
                            std::to_string(unknown_nodes_) + " node(s) where one output is left "
                            "unknown: it takes what the known ratios leave, max(0, 1 - known)");
  if (ramp_exit_count_ > 0)
    warn(ramp_exit_line_, std::to_string(ramp_exit_count_) + " on-ramp(s) have split ratios to "
                              "an off-ramp of their node: that share of their flow leaves "
                              "there at once (unknown ratios solved every step, as BeATS does)");
  if (solved_ > 0)
    warn(solved_line_, std::to_string(solved_) + " off-ramp split ratios at " +
                           std::to_string(solved_nodes_) + " node(s) are unknown together with "
                           "the mainline's: solved at every step from demand and supply, as "
                           "BeATS's split-ratio solver does (docs/ctm.md)");
}
std::string join_ids(const std::vector<const BeatsLink*>& links, std::size_t at_most) {
  std::string s;
  for (std::size_t i = 0; i < links.size() && i < at_most; ++i) s += (i ? ", " : "") + links[i]->id;
  if (links.size() > at_most) s += ", ... (" + std::to_string(links.size()) + " in all)";
  return s;
}

// a + b on a common grid (the finer step, from the earlier start to the later end).
Profile add_profiles(const Profile& a, const Profile& b) {
  if (a.values.empty()) return b;
  if (b.values.empty()) return a;
  Profile p;
  p.start_s = std::min(a.start_s, b.start_s);
  p.dt_s = std::min(a.dt_s, b.dt_s);
  const double end = std::max(a.start_s + a.dt_s * a.values.size(), b.start_s + b.dt_s * b.values.size());
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil((end - p.start_s) / p.dt_s - 1e-9)));
  for (std::size_t k = 0; k < n; ++k) {
    const double t = p.start_s + (k + 0.5) * p.dt_s;
    p.values.push_back(a.at(t) + b.at(t));
  }
  return p;
}

}  // namespace lwrl::beats_detail

namespace lwrl {

using beats_detail::Importer;

Scenario import_beats(const std::string& xml_path, const BeatsImportOptions& options,
                      std::vector<std::string>* warnings) {
  const BeatsNetwork net = read_beats_xml(xml_path);
  Importer imp(net, options);
  Scenario s = imp.run();
  if (warnings) {
    *warnings = imp.warnings();
  } else {
    for (const std::string& w : imp.warnings()) log().warn("import: {}", w);
  }
  return s;
}

}  // namespace lwrl
