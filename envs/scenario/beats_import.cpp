// BeATS XML -> Scenario (docs/ctm.md): the mainline is the chain of Freeway (and
// Interconnect) links from its upstream end, re-gridded into cells (BeatsRegrid); each On-Ramp
// merges into the cell downstream of its node, each Off-Ramp leaves the cell upstream of its
// node; demands come from the ramp's own link or the Source link feeding it; unspecified split
// ratios (-1) are filled so that the known ones plus the filled ones sum to 1.
#include "envs/scenario/beats_import.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "envs/scenario/beats_xml.hpp"
#include "envs/scenario/regrid.hpp"
#include "envs/scenario/validate.hpp"

namespace lwrl {
namespace {

// BeATS defaults (docs/ctm.md): vf 60 mph, w 20 mph, capacity 2400 veh/h/lane.
constexpr double kDefaultCapacity_vph = 2400.0;
constexpr double kDefaultFreeFlow_kph = 60 * 1.609344;
constexpr double kDefaultCongestion_kph = 20 * 1.609344;

std::string join_ids(const std::vector<const BeatsLink*>& links) {
  std::string s;
  for (std::size_t i = 0; i < links.size(); ++i) s += (i ? ", " : "") + links[i]->id;
  return s;
}

bool is_mainline(const BeatsLink& l) { return l.type == "Freeway" || l.type == "Interconnect"; }

class Importer {
 public:
  Importer(const BeatsNetwork& net, const BeatsImportOptions& opt) : net_(net), opt_(opt) {}

  Scenario run() {
    if (!(opt_.cell_length_m > 0) || !(opt_.sim_dt_s > 0))
      throw InputError(net_.file + ": import options: cell_length_m and sim_dt_s must be positive");
    Scenario s;
    s.name = net_.name;
    s.sim_dt_s = opt_.sim_dt_s;
    find_chain();
    make_cells(s);
    attach_ramps(s);
    sort_ramps_by_cell(s);
    return s;
  }

 private:
  [[noreturn]] void not_corridor(const std::string& why) const {
    throw InputError(net_.file + ": not a linear corridor: " + why);
  }
  [[noreturn]] void fail(const BeatsLink& l, const std::string& msg) const {
    throw InputError(net_.at(l.line) + ": <link id=\"" + l.id + "\">: " + msg);
  }

  // The mainline: Freeway/Interconnect links, one chain without branches, merges or loops.
  void find_chain() {
    std::map<std::string, std::vector<const BeatsLink*>> out_of, into;
    std::vector<const BeatsLink*> main;
    for (const BeatsLink& l : net_.links) {
      if (!is_mainline(l)) continue;
      main.push_back(&l);
      out_of[l.begin_node].push_back(&l);
      into[l.end_node].push_back(&l);
    }
    if (main.empty()) not_corridor("no Freeway links");
    for (const auto& [node, ls] : out_of)
      if (ls.size() > 1)
        not_corridor("the mainline branches at node " + node + " into Freeway links " +
                     join_ids(ls));
    for (const auto& [node, ls] : into)
      if (ls.size() > 1)
        not_corridor("Freeway links " + join_ids(ls) + " merge at node " + node);
    std::vector<const BeatsLink*> heads;
    for (const BeatsLink* l : main)
      if (!into.count(l->begin_node)) heads.push_back(l);
    if (heads.empty()) not_corridor("the Freeway links form a loop");
    if (heads.size() > 1)
      not_corridor("the Freeway links form " + std::to_string(heads.size()) +
                   " separate chains, starting at links " + join_ids(heads));
    chain_.push_back(heads[0]);
    while (out_of.count(chain_.back()->end_node)) {
      chain_.push_back(out_of[chain_.back()->end_node][0]);
      if (chain_.size() > main.size()) not_corridor("the Freeway links form a loop");
    }
    if (chain_.size() != main.size())
      not_corridor("the Freeway links form a loop besides the chain from link " + heads[0]->id);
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

  // The cell parameters of a mainline link from its fundamental diagram (BeATS defaults where
  // the file gives none).
  Cell link_cell(const BeatsLink& l) const {
    Cell c;
    c.lanes = l.lanes;
    c.length_m = l.length_m;
    c.capacity_vph_per_lane = kDefaultCapacity_vph;
    c.free_flow_speed_kph = kDefaultFreeFlow_kph;
    c.congestion_speed_kph = kDefaultCongestion_kph;
    c.jam_density_vpkm_per_lane = 0;
    c.capacity_drop = 0;
    auto it = net_.fd.find(l.id);
    if (it != net_.fd.end()) {
      const BeatsFd& f = it->second;
      if (!std::isnan(f.capacity_vph_per_lane)) c.capacity_vph_per_lane = f.capacity_vph_per_lane;
      if (!std::isnan(f.free_flow_speed_kph)) c.free_flow_speed_kph = f.free_flow_speed_kph;
      if (!std::isnan(f.congestion_speed_kph)) c.congestion_speed_kph = f.congestion_speed_kph;
      if (!std::isnan(f.jam_density_vpkm_per_lane))
        c.jam_density_vpkm_per_lane = f.jam_density_vpkm_per_lane;
      // BeATS gives the drop as a flow per lane; the Scenario as a fraction of capacity.
      if (!std::isnan(f.capacity_drop_vph_per_lane) && c.capacity_vph_per_lane > 0)
        c.capacity_drop = f.capacity_drop_vph_per_lane / c.capacity_vph_per_lane;
    }
    return c;
  }

  void make_cells(Scenario& s) {
    std::vector<Cell> link_cells;
    for (const BeatsLink* l : chain_) {
      link_cells.push_back(link_cell(*l));
      // Checked on the link's own length; the cell length is checked below.
      Cell probe = link_cells.back();
      probe.length_m = std::numeric_limits<double>::max();
      const std::string problem = cell_problem(probe, opt_.sim_dt_s);
      if (!problem.empty()) fail(*l, problem);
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
      const double total = node_x_[tail_node_];
      // Cells no longer than cell_length_m, and never fewer cells than the file has links.
      const int n = std::max(static_cast<int>(chain_.size()),
                             static_cast<int>(std::ceil(total / opt_.cell_length_m - 1e-9)));
      dx_ = total / n;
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

  // Demand of a ramp or of the mainline head: on the link itself, or on the Source link(s)
  // ending at its begin node.
  Profile demand_into(const BeatsLink& l, const std::string& begin_node) const {
    Profile p;
    p.values = {0.0};
    int found = 0;
    auto own = net_.demand_vph.find(l.id);
    if (own != net_.demand_vph.end()) {
      p = own->second;
      ++found;
    }
    for (const BeatsLink& src : net_.links) {
      if (src.type != "Source" || src.end_node != begin_node) continue;
      auto it = net_.demand_vph.find(src.id);
      if (it == net_.demand_vph.end()) continue;
      p = it->second;
      ++found;
    }
    if (found > 1) fail(l, "has demand on itself and on the Source link feeding it");
    return p;
  }

  double ramp_capacity_vph(const BeatsLink& l, double fallback_per_lane) const {
    auto it = net_.fd.find(l.id);
    const double c = it != net_.fd.end() && !std::isnan(it->second.capacity_vph_per_lane)
                         ? it->second.capacity_vph_per_lane
                         : fallback_per_lane;
    if (!(c > 0)) fail(l, "ramp capacity must be positive");
    return c * l.lanes;
  }

  // Off-ramp split at `node` from the mainline link entering it (docs/ctm.md: -1 values
  // are filled so that the known ones plus the filled ones sum to 1, shared equally among the
  // unknown outputs; known ones summing to more than 1 are an error, to less than 1 with
  // nothing to fill are normalised). Vehicle types are averaged.
  Profile off_ramp_split(const BeatsLink& off, const std::string& node,
                         const std::vector<std::string>& outputs) const {
    const std::string link_in = into_node_link(node);
    std::map<std::string, std::map<std::string, const BeatsSplit*>> by_type;  // type -> out
    double start = 0, dt = 300;
    bool have_time = false;
    for (const BeatsSplit& sp : net_.splits) {
      if (sp.node != node || sp.link_in != link_in) continue;
      if (std::find(outputs.begin(), outputs.end(), sp.link_out) == outputs.end())
        throw InputError(net_.at(sp.line) + ": <splitratio>: link_out " + sp.link_out +
                         " is not a mainline or off-ramp output of node " + node);
      if (have_time && (sp.start_s != start || sp.dt_s != dt))
        throw InputError(net_.at(sp.line) + ": <splitratio>: split ratios at node " + node +
                         " with different dt or start_time");
      start = sp.start_s;
      dt = sp.dt_s;
      have_time = true;
      by_type[sp.vehicle_type][sp.link_out] = &sp;
    }
    if (by_type.empty()) by_type[""];  // nothing given: all outputs to fill
    std::size_t steps = 1;
    for (const auto& [type, outs] : by_type)
      for (const auto& [o, sp] : outs) steps = std::max(steps, sp->values.size());
    auto value = [](const BeatsSplit* sp, std::size_t t) {
      if (!sp) return -1.0;
      return sp->values[std::min(t, sp->values.size() - 1)];
    };
    Profile p;
    p.start_s = start;
    p.dt_s = dt;
    p.values.assign(steps, 0.0);
    for (const auto& [type, outs] : by_type) {
      for (std::size_t t = 0; t < steps; ++t) {
        double known = 0;
        int unknown = 0;
        for (const std::string& o : outputs) {
          auto it = outs.find(o);
          const double v = value(it == outs.end() ? nullptr : it->second, t);
          if (v < 0) ++unknown;
          else known += v;
        }
        auto it = outs.find(off.id);
        double mine = value(it == outs.end() ? nullptr : it->second, t);
        if (known > 1 + 1e-6) {
          std::ostringstream os;
          os << net_.file << ": node " << node << ": split ratios from link " << link_in
             << " sum to " << known << " > 1 at step " << t;
          throw InputError(os.str());
        }
        if (mine < 0) {
          mine = std::max(0.0, 1 - known) / unknown;
        } else if (unknown == 0) {
          if (!(known > 0))
            throw InputError(net_.file + ": node " + node + ": split ratios from link " +
                             link_in + " are all 0 at step " + std::to_string(t));
          mine /= known;
        }
        p.values[t] += std::min(1.0, mine) / by_type.size();
      }
    }
    return p;
  }

  std::string into_node_link(const std::string& node) const {
    for (const BeatsLink* l : chain_)
      if (l->end_node == node) return l->id;
    return "";
  }
  std::string out_of_node_link(const std::string& node) const {
    for (const BeatsLink* l : chain_)
      if (l->begin_node == node) return l->id;
    return "";
  }

  void attach_ramps(Scenario& s) {
    const int n = static_cast<int>(s.cells.size());
    for (const BeatsLink& l : net_.links) {
      if (is_mainline(l)) continue;
      if (l.type == "Source") {
        bool feeds = l.end_node == head_node_;
        for (const BeatsLink& r : net_.links)
          feeds = feeds || (r.type == "On-Ramp" && r.begin_node == l.end_node);
        if (!feeds) fail(l, "Source link does not feed the mainline or an on-ramp");
        continue;
      }
      if (l.type == "On-Ramp") {
        if (!node_x_.count(l.end_node))
          fail(l, "on-ramp does not end on the mainline (node " + l.end_node + ")");
        if (node_x_.count(l.begin_node)) fail(l, "on-ramp begins on the mainline");
        if (l.end_node == tail_node_)
          fail(l, "on-ramp merges at the downstream end of the mainline (node " + l.end_node +
                      "): no cell to merge into");
        OnRamp r;
        r.name = "on_" + l.id;
        r.cell = std::min(n - 1, node_boundary_.at(l.end_node));
        r.metered = !net_.has_actuators || net_.actuated_links.count(l.id) > 0;
        r.lanes = l.lanes;
        r.capacity_vph = ramp_capacity_vph(l, kDefaultCapacity_vph);
        r.demand_vph = demand_into(l, l.begin_node);
        const std::string problem = profile_problem(r.demand_vph, 0, HUGE_VAL, "demand");
        if (!problem.empty()) fail(l, problem);
        s.on_ramps.push_back(r);
      } else {  // Off-Ramp
        if (!node_x_.count(l.begin_node))
          fail(l, "off-ramp does not leave from the mainline (node " + l.begin_node + ")");
        if (l.begin_node == head_node_)
          fail(l, "off-ramp leaves at the upstream end of the mainline (node " + l.begin_node +
                      "): no cell to leave from");
        if (net_.demand_vph.count(l.id))
          throw InputError(net_.at(net_.demand_line.at(l.id)) +
                           ": <demandProfile>: demand on off-ramp " + l.id);
        std::vector<std::string> outputs;
        const std::string main_out = out_of_node_link(l.begin_node);
        if (!main_out.empty()) outputs.push_back(main_out);
        for (const BeatsLink& o : net_.links)
          if (o.type == "Off-Ramp" && o.begin_node == l.begin_node) outputs.push_back(o.id);
        OffRamp r;
        r.name = "off_" + l.id;
        r.cell = std::max(0, node_boundary_.at(l.begin_node) - 1);
        auto fd = net_.fd.find(l.id);
        if (fd != net_.fd.end() && fd->second.capacity_vph_per_lane > 0)
          r.capacity_vph = fd->second.capacity_vph_per_lane * l.lanes;
        r.split = off_ramp_split(l, l.begin_node, outputs);
        const std::string problem = profile_problem(r.split, 0, 1, "split");
        if (!problem.empty()) fail(l, problem);
        s.off_ramps.push_back(r);
      }
    }
    // Mainline demand: on the head link or the Source feeding its upstream node; demand on
    // any other mainline link is an error.
    s.mainline_demand_vph = demand_into(*chain_.front(), head_node_);
    const std::string problem = profile_problem(s.mainline_demand_vph, 0, HUGE_VAL, "demand");
    if (!problem.empty()) fail(*chain_.front(), problem);
    for (const BeatsLink* l : chain_)
      if (l != chain_.front() && net_.demand_vph.count(l->id))
        throw InputError(net_.at(net_.demand_line.at(l->id)) + ": <demandProfile>: demand on "
                         "Freeway link " + l->id + ", which is not the upstream end of the "
                         "mainline (" + chain_.front()->id + ")");
  }

  const BeatsNetwork& net_;
  const BeatsImportOptions& opt_;
  std::vector<const BeatsLink*> chain_;
  std::map<std::string, double> node_x_;        // mainline node -> position (m)
  std::map<std::string, int> node_boundary_;    // mainline node -> cell boundary index
  std::string head_node_, tail_node_;
  double dx_ = 0;
};

}  // namespace

Scenario import_beats(const std::string& xml_path, const BeatsImportOptions& options) {
  const BeatsNetwork net = read_beats_xml(xml_path);
  return Importer(net, options).run();
}

}  // namespace lwrl
