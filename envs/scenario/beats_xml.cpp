// Reading a BeATS-family XML scenario with pugixml, in any of its three
// layouts (beats_xml.hpp); units converted to the Scenario's: US = miles, mph, veh/h, veh/mi;
// SI = metres, m/s, veh/s, veh/m. The schemaVersion attribute ("1", "1.0.0", "2.0.2",
// "Schema_Version", Sirius/Aurora "1.0.x") is not used: the elements present decide the layout.
#include "envs/scenario/beats_xml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace lwrl {

const char* link_type_name(LinkType t) {
  switch (t) {
    case LinkType::Freeway: return "Freeway";
    case LinkType::Hov: return "HOV";
    case LinkType::OnRamp: return "On-Ramp";
    case LinkType::OffRamp: return "Off-Ramp";
    case LinkType::Source: return "Source";
    case LinkType::Interconnect: return "Interconnect";
    case LinkType::Street: return "street";
  }
  return "?";
}

}  // namespace lwrl

namespace lwrl::beats_detail {

// A required numeric attribute (any of `names`).
double Reader::number(const pugi::xml_node& n, std::initializer_list<const char*> names) const {
  for (const char* attr : names) {
    const pugi::xml_attribute a = n.attribute(attr);
    if (!a) continue;
    double v = 0;
    if (!parse_number(a.value(), v))
      fail(n, std::string("attribute ") + attr + ": expected a number, got \"" + a.value() + "\"");
    return v;
  }
  fail(n, std::string("missing attribute ") + *names.begin());
}

std::string Reader::required(const pugi::xml_node& n, std::initializer_list<const char*> names) const {
  for (const char* attr : names) {
    const pugi::xml_attribute a = n.attribute(attr);
    if (a && *a.value()) return a.value();
  }
  fail(n, std::string("missing attribute ") + *names.begin());
}

// The text of `n` as a series, one vector of vehicle-type values per time step.
std::vector<std::vector<double>> Reader::series(const pugi::xml_node& n, const std::string& text) const {
  std::vector<std::vector<double>> out;
  std::string bad;
  if (!parse_series(text, out, bad))
    fail(n, "value " + std::to_string(out.size()) + ": expected a number, got \"" + bad + "\"");
  return out;
}

// The set `name` under the root: the last one when the file has several (as an XML binding
// that keeps one value per element does), with a warning.
pugi::xml_node Reader::set(const pugi::xml_node& root, const char* name) {
  pugi::xml_node last;
  int n = 0;
  for (pugi::xml_node s : root.children(name)) {
    last = s;
    ++n;
  }
  if (n > 1 && warned_sets.insert(name).second)
    warn(last, std::to_string(n) + " <" + name + "> elements: the last one is used");
  return last;
}

void Reader::read_units(const pugi::xml_node& root) {
  const pugi::xml_node units = root.child("settings").child("units");
  if (!units) return;  // no <units>: US, BeATS's default
  std::string u;
  for (char c : std::string(units.child_value()))
    if (!std::isspace(static_cast<unsigned char>(c))) u += static_cast<char>(std::toupper(c));
  if (u == "US") net.us_units = true;
  else if (u == "SI") net.us_units = false;
  else fail(units, "expected US or SI, got \"" + std::string(units.child_value()) + "\"");
}

void Reader::read_vehicle_types(const pugi::xml_node& root) {
  std::vector<std::string> names;
  auto add = [&](const pugi::xml_node& t) {
    if (names.empty()) net.vehicle_types_line = line_of(t);
    names.push_back(t.attribute("name").value());
    net.vehicle_type_ids.push_back(t.attribute("id").value());
  };
  for (pugi::xml_node t : set(root, "VehicleTypeSet").children("vehicleType")) add(t);
  for (const char* tag : {"vehicleType", "vtype"})
    for (pugi::xml_node t : root.child("settings").child("VehicleTypes").children(tag)) add(t);
  net.vehicle_type_names = names;
  net.vehicle_types = std::max<int>(1, static_cast<int>(names.size()));
}

void Reader::read_links(const pugi::xml_node& network) {
  const pugi::xml_node list = network.child("LinkList");
  if (!list) fail(network, "missing <LinkList>");
  std::set<std::string> ids;
  for (pugi::xml_node l : list.children("link")) {
    BeatsLink link;
    link.line = line_of(l);
    link.id = required(l, {"id"});
    if (!ids.insert(link.id).second) fail(l, "duplicate link id");
    link.lanes = number(l, "lanes");
    link.length_m = length_m(number(l, "length"));
    if (!(link.lanes > 0) || std::isinf(link.lanes)) fail(l, "lanes must be positive and finite");
    if (!(link.length_m > 0) || std::isinf(link.length_m))
      fail(l, "length must be positive and finite");
    const pugi::xml_node b = l.child("begin"), e = l.child("end"), t = l.child("link_type");
    if (!b) fail(l, "missing <begin node_id=...>");
    if (!e) fail(l, "missing <end node_id=...>");
    link.begin_node = required(b, {"node_id"});
    link.end_node = required(e, {"node_id"});
    const pugi::xml_node type_at = t ? t : l;
    if (!t && !l.attribute("type")) fail(l, "missing <link_type name=...> (or a type= attribute)");
    const std::string raw = t ? required(t, {"name"}) : l.attribute("type").value();
    if (!canonical_type(raw, link.type))
      fail(type_at, "link type \"" + raw +
                        "\" is not supported (expected Freeway, HOV, On-Ramp, Off-Ramp, Source, "
                        "Interconnect or street, in any case or spelling: freeway, FW, onramp, "
                        "OR, offramp, FR, ...)");
    net.links.push_back(link);
  }
  if (net.links.empty()) fail(list, "no <link> elements");
  // Lengths in feet under units US (Aurora files written in feet): no road link is 50 miles.
  if (net.us_units) {
    std::vector<double> len;
    for (const BeatsLink& l : net.links) len.push_back(l.length_m / kMile_m);
    std::nth_element(len.begin(), len.begin() + len.size() / 2, len.end());
    const double median_mi = len[len.size() / 2];
    if (median_mi > 50) {
      for (BeatsLink& l : net.links) l.length_m *= kFoot_m / kMile_m;
      std::ostringstream os;
      os << "the median link is " << median_mi
         << " long, no road link under units US (miles): lengths read as feet";
      warn(list, os.str());
    }
  }
}

// BeATS InitialDensitySet/density and Sirius/Aurora InitialDensityProfile/density, summed
// over vehicle types.
void Reader::read_initial_densities(const pugi::xml_node& root) {
  const pugi::xml_node ids = set(root, "InitialDensitySet");
  net.initial_density_time_s = number_or(ids, "tstamp", 0.0);
  std::vector<pugi::xml_node> ds;
  for (pugi::xml_node d : ids.children("density")) ds.push_back(d);
  for (pugi::xml_node d : set(root, "InitialDensityProfile").children("density")) ds.push_back(d);
  if (!ds.empty()) net.initial_density_line = line_of(ds.front());
  for (pugi::xml_node d : ds) {
    const std::string link = required(d, {"link_id"});
    const auto rows = series(d, d.child_value());
    double sum = 0;
    for (const auto& row : rows)
      for (double v : row) {
        if (!(v >= 0) || std::isinf(v)) fail(d, "expected a non-negative density");
        sum += v;
      }
    net.initial_density_vpkm[link] += density_vpkm(sum);
  }
}

// Ramp meters: <ActuatorSet><actuator><scenarioElement type="link" id=.../> and controllers'
// target links in <ControllerSet>.
void Reader::read_actuators(const pugi::xml_node& root) {
  for (const char* name : {"ActuatorSet", "ControllerSet"}) {
    const pugi::xml_node s = root.child(name);
    if (!s) continue;
    for (pugi::xpath_node x : s.select_nodes(".//scenarioElement[@type='link']")) {
      net.has_actuators = true;
      net.actuated_links.insert(x.node().attribute("id").value());
    }
  }
}
// Case and punctuation do not matter: "On-Ramp", "onramp", "ON_RAMP" and "OR" are one type.
bool canonical_type(const std::string& raw, LinkType& t) {
  std::string k;
  for (char c : raw)
    if (std::isalnum(static_cast<unsigned char>(c))) k += static_cast<char>(std::tolower(c));
  static const std::map<std::string, LinkType> kTypes = {
      {"freeway", LinkType::Freeway},       {"fw", LinkType::Freeway},
      {"mainline", LinkType::Freeway},      {"ml", LinkType::Freeway},
      {"hov", LinkType::Hov},               {"hot", LinkType::Hov},
      {"onramp", LinkType::OnRamp},         {"or", LinkType::OnRamp},
      {"offramp", LinkType::OffRamp},       {"fr", LinkType::OffRamp},
      {"source", LinkType::Source},         {"src", LinkType::Source},
      {"interconnect", LinkType::Interconnect}, {"ic", LinkType::Interconnect},
      {"street", LinkType::Street},         {"arterial", LinkType::Street},
      {"intersectionapproach", LinkType::Street}};
  auto it = kTypes.find(k);
  if (it == kTypes.end()) return false;
  t = it->second;
  return true;
}

}  // namespace lwrl::beats_detail

namespace lwrl {

using beats_detail::Reader;

int BeatsNetwork::type_index(const std::string& key) const {
  const auto colon = key.find(':');
  if (colon != std::string::npos) return std::stoi(key.substr(colon + 1));
  for (std::size_t k = 0; k < vehicle_type_ids.size(); ++k)
    if (vehicle_type_ids[k] == key) return static_cast<int>(k);
  return 0;
}

BeatsNetwork read_beats_xml(const std::string& path) {
  BeatsNetwork net;
  net.file = path;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  Reader r{net, ss.str(), {}, {}, {}};
  r.index_lines();

  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_buffer(r.text.data(), r.text.size());
  if (!ok) {
    throw InputError(net.at(r.line_of(ok.offset)) + ": malformed XML: " + ok.description());
  }
  const pugi::xml_node root = doc.child("scenario");
  if (!root) throw InputError(path + ": not a BeATS scenario (no <scenario> root element)");
  net.name = root.attribute("name").value();
  if (net.name.empty()) net.name = std::filesystem::path(path).stem().string();
  r.read_units(root);
  r.read_vehicle_types(root);

  pugi::xml_node network = root.child("NetworkSet").child("network");
  if (!network) network = root.child("NetworkList").child("network");
  if (!network) network = root.child("network");
  if (!network) r.fail(root, "missing <NetworkSet><network> (BeATS), <NetworkList><network> "
                             "(Sirius) or <network> (Aurora)");
  if (network.next_sibling("network"))
    r.fail(network.next_sibling("network"), "several networks: import needs exactly one");
  r.read_links(network);
  r.read_fd_profiles(root);
  r.read_inline_fds(network);
  r.read_demands(root);
  r.read_split_profiles(root);
  r.read_split_matrices(root, network);
  r.warn_odd_unknown();
  r.read_initial_densities(root);
  r.read_actuators(root);
  return net;
}

}  // namespace lwrl
