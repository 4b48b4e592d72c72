#include "core/config.hpp"

#include <fstream>
#include <sstream>

namespace lwrl {

bool Range::contains(double v) const {
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

static std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string Range::describe() const {
  const double inf = std::numeric_limits<double>::infinity();
  if (lo == -inf && hi == inf) return "";
  if (lo == 0 && lo_open && hi == inf) return "positive";
  if (lo == 0 && !lo_open && hi == inf) return "non-negative";
  if (hi == inf) return (lo_open ? "> " : ">= ") + num(lo);
  if (lo == -inf) return (hi_open ? "< " : "<= ") + num(hi);
  return std::string("in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) +
         (hi_open ? ")" : "]");
}

Range any() { return {}; }
Range positive() { Range r; r.lo = 0; r.lo_open = true; return r; }
Range non_negative() { Range r; r.lo = 0; return r; }
Range at_least(double lo) { Range r; r.lo = lo; return r; }
Range between(double lo, double hi) { Range r; r.lo = lo; r.hi = hi; return r; }
Range probability() { return between(0, 1); }

namespace detail {
std::string expected_text(const std::string& type_name, const Range& r) {
  const std::string d = r.describe();
  if (d.empty()) return type_name;
  if (d == "positive" || d == "non-negative") {
    // "a number" -> "a positive number", "an integer" -> "a positive integer"
    return "a " + d + " " + type_name.substr(type_name.find(' ') + 1);
  }
  return type_name + " " + d;
}
}  // namespace detail

// "a.b.c=value" -> sets root[a][b][c] = YAML(value).
static std::string apply_override(YAML::Node root, const std::string& file,
                                  const std::string& ov) {
  const auto eq = ov.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(file + " (--set): expected key=value, got \"" + ov + "\"");
  const std::string key = ov.substr(0, eq), text = ov.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file + " (--set): " + key + ": cannot parse value \"" + text + "\"");
  }
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) {
    if (p.empty()) throw InputError(file + " (--set): bad key \"" + key + "\"");
    parts.push_back(p);
  }
  YAML::Node cur = root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = cur[parts[i]];
    if (!next || next.IsNull()) {
      cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = cur[parts[i]];
    } else if (!next.IsMap()) {
      throw InputError(file + " (--set): " + key + ": " + parts[i] + " is not a section");
    }
    cur.reset(next);
  }
  cur[parts.back()] = value;
  return key;
}

Config Config::make(const std::string& file, YAML::Node root,
                    const std::vector<std::string>& overrides) {
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    const int line = root.Mark().line >= 0 ? root.Mark().line + 1 : 1;
    throw InputError(file + ":" + std::to_string(line) +
                     ": expected a mapping of keys at the top level");
  }
  auto doc = std::make_shared<Document>();
  for (const auto& ov : overrides) doc->overridden.insert(apply_override(root, file, ov));
  doc->file = file;
  doc->root = root;
  doc->resolved = YAML::Node(YAML::NodeType::Map);
  return Config(doc, root, doc->resolved, "");
}

Config::Config() : Config(make("<defaults>", YAML::Node(YAML::NodeType::Map), {})) {}

Config Config::load_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(ss.str());
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " +
                     e.msg);
  }
  return make(path, root, overrides);
}

Config Config::from_string(const std::string& text, const std::string& name,
                           const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " +
                     e.msg);
  }
  return make(name, root, overrides);
}

std::string Config::key_path(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

std::string Config::where(const YAML::Node& n, const std::string& full_key) const {
  if (doc_->overridden.count(full_key)) return doc_->file + " (--set)";
  if (n && n.Mark().line >= 0) return doc_->file + ":" + std::to_string(n.Mark().line + 1);
  if (node_ && node_.Mark().line >= 0)
    return doc_->file + ":" + std::to_string(node_.Mark().line + 1);
  return doc_->file;
}

bool Config::has(const std::string& key) const {
  if (!node_.IsMap()) return false;
  YAML::Node n = node_[key];
  return n && !n.IsNull();
}

YAML::Node Config::lookup(const std::string& key) const {
  if (!node_ || !node_.IsMap()) return YAML::Node();
  return node_[key];
}

void Config::mark(const std::string& key) const { doc_->read.insert(key_path(key)); }

void Config::record(const std::string& key, const YAML::Node& value) const {
  out_[key] = value;
}

void Config::fail(const std::string& key, const std::string& message) const {
  YAML::Node n = key.empty() ? node_ : lookup(key);
  throw InputError(where(n, key_path(key)) + ": " + key_path(key) + ": " + message);
}

void Config::bad_value(const std::string& key, const YAML::Node& n,
                       const std::string& expected) const {
  std::string got;
  if (n.IsScalar()) got = "\"" + n.Scalar() + "\"";
  else if (n.IsSequence()) got = "a list";
  else if (n.IsMap()) got = "a section";
  else got = "nothing";
  throw InputError(where(n, key_path(key)) + ": " + key_path(key) + ": expected " + expected + ", got " + got);
}

Config Config::section(const std::string& key) const {
  mark(key);
  YAML::Node n = lookup(key);
  if (!n || n.IsNull()) fail(key, "missing required section");
  if (!n.IsMap()) bad_value(key, n, "a section of keys");
  if (!out_[key] || !out_[key].IsMap()) out_[key] = YAML::Node(YAML::NodeType::Map);
  return Config(doc_, n, out_[key], key_path(key));
}

Config Config::optional_section(const std::string& key) const {
  mark(key);
  YAML::Node n = lookup(key);
  if (n && !n.IsNull() && !n.IsMap()) bad_value(key, n, "a section of keys");
  if (!out_[key] || !out_[key].IsMap()) out_[key] = YAML::Node(YAML::NodeType::Map);
  YAML::Node in = (n && n.IsMap()) ? n : YAML::Node(YAML::NodeType::Map);
  return Config(doc_, in, out_[key], key_path(key));
}

std::vector<Config> Config::list(const std::string& key, bool required) const {
  mark(key);
  YAML::Node n = lookup(key);
  std::vector<Config> items;
  if (!n || n.IsNull()) {
    if (required) fail(key, "missing required list");
    return items;
  }
  if (!n.IsSequence()) bad_value(key, n, "a list");
  out_[key] = YAML::Node(YAML::NodeType::Sequence);
  YAML::Node outs = out_[key];
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item_key = key + "[" + std::to_string(i) + "]";
    mark(item_key);
    if (!n[i].IsMap()) bad_value(item_key, n[i], "a section of keys");
    outs.push_back(YAML::Node(YAML::NodeType::Map));
    items.push_back(Config(doc_, n[i], outs[i], key_path(item_key)));
  }
  return items;
}

// A mapping key must be a plain name: YAML also allows lists or sections as keys
// ("? [a, b]: 1", "{[a]: 1}"), which no lwrl file uses.
std::string Config::key_name(const YAML::Node& k, const std::string& section) const {
  if (k.IsScalar()) return k.Scalar();
  const std::string got = k.IsSequence() ? "a list" : k.IsMap() ? "a section" : "nothing";
  throw InputError(where(k, section) + ": " + (section.empty() ? "top level" : section) +
                   ": expected a key name, got " + got + " as a key");
}

std::vector<std::string> Config::keys() const {
  std::vector<std::string> k;
  if (node_.IsMap())
    for (const auto& kv : node_) k.push_back(key_name(kv.first, path_));
  return k;
}

std::string Config::choice(const std::string& key, const std::string& fallback,
                           const std::vector<std::string>& choices) const {
  mark(key);
  YAML::Node n = lookup(key);
  std::string expected = "one of";
  for (std::size_t i = 0; i < choices.size(); ++i)
    expected += (i ? ", " : " ") + choices[i];
  std::string v = fallback;
  if (n && !n.IsNull()) {
    if (!n.IsScalar()) bad_value(key, n, expected);
    v = n.Scalar();
    bool ok = false;
    for (const auto& c : choices) ok = ok || c == v;
    if (!ok) bad_value(key, n, expected);
  }
  record(key, YAML::Node(v));
  return v;
}

YAML::Node Config::raw(const std::string& key) const {
  mark(key);
  doc_->read_subtrees.insert(key_path(key));
  YAML::Node n = lookup(key);
  if (n) record(key, YAML::Clone(n));
  return n;
}

void Config::check_unknown(const YAML::Node& n, const std::string& path) const {
  if (doc_->read_subtrees.count(path)) return;
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string k = key_name(kv.first, path);
      const std::string p = path.empty() ? k : path + "." + k;
      if (!doc_->read.count(p)) {
        Config at(doc_, n, YAML::Node(), path);
        throw InputError(at.where(kv.first, p) + ": " + p + ": unknown key");
      }
      check_unknown(kv.second, p);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string p = path + "[" + std::to_string(i) + "]";
      if (doc_->read.count(p)) check_unknown(n[i], p);
    }
  }
}

void Config::finish() const { check_unknown(node_, path_); }

bool Config::overridden(const std::string& key) const {
  return doc_->overridden.count(key_path(key)) > 0;
}

std::string Config::resolved_yaml() const {
  YAML::Emitter out;
  out << doc_->resolved;
  return std::string(out.c_str()) + "\n";
}

}  // namespace lwrl
