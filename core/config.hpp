#pragma once
// Typed, validated access to a YAML configuration (yaml-cpp).
//
// Every read names its key, its default and its admissible range; a bad value is an InputError
// `file:line: path.to.key: expected <what>, got "<value>"`. Keys in the file that no component
// read are reported by finish() as unknown. Every read value (defaults included) is recorded,
// so that resolved() is the full configuration a run used.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace lwrl {

// Admissible numeric range of a key.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(double v) const;
  std::string describe() const;  // "a positive number", "a number in [0, 1]", ...
};
Range any();
Range positive();
Range non_negative();
Range at_least(double lo);
Range between(double lo, double hi);
Range probability();

class Config {
 public:
  Config();  // an empty configuration (every key at its default)
  // Loads `path`; each override is "a.b.c=value" (value parsed as YAML), applied before reading.
  static Config load_file(const std::string& path, const std::vector<std::string>& overrides = {});
  static Config from_string(const std::string& text, const std::string& name = "<string>",
                            const std::vector<std::string>& overrides = {});

  const std::string& file() const { return doc_->file; }
  std::string path() const { return path_; }
  bool has(const std::string& key) const;

  // A sub-section: required, or optional (an empty section when absent).
  Config section(const std::string& key) const;
  Config optional_section(const std::string& key) const;
  // A list of sub-sections (e.g. a scenario's ramps); empty when absent and not required.
  std::vector<Config> list(const std::string& key, bool required = false) const;
  // The keys present in this (map) section, in file order.
  std::vector<std::string> keys() const;

  template <class T> T get(const std::string& key, const T& fallback, Range r = any()) const;
  template <class T> T require(const std::string& key, Range r = any()) const;
  template <class T> std::optional<T> maybe(const std::string& key, Range r = any()) const;
  // A string that must be one of `choices`.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices) const;
  // A subtree taken as it is (not validated here, e.g. passed on to another loader).
  YAML::Node raw(const std::string& key) const;

  // Whether `key` of this section was given by a --set override.
  bool overridden(const std::string& key) const;
  // Marks `key` as deliberately not read: finish() does not report it, resolved() omits it.
  void ignore(const std::string& key) const { mark(key); }
  // An InputError located at this section's key (or at `key` within it).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  // Throws InputError for the first key of the document that nothing read.
  void finish() const;
  // The configuration as read, every default filled in.
  YAML::Node resolved() const { return doc_->resolved; }
  std::string resolved_yaml() const;

 private:
  struct Document {
    std::string file;
    YAML::Node root, resolved;
    std::set<std::string> read, read_subtrees, overridden;
  };
  Config(std::shared_ptr<Document> doc, YAML::Node node, YAML::Node out, std::string path)
      : doc_(std::move(doc)), node_(node), out_(out), path_(std::move(path)) {}
  static Config make(const std::string& file, YAML::Node root,
                     const std::vector<std::string>& overrides);
  std::string key_path(const std::string& key) const;
  std::string where(const YAML::Node& n, const std::string& full_key) const;  // "file:line"
  YAML::Node lookup(const std::string& key) const;
  void mark(const std::string& key) const;
  [[noreturn]] void bad_value(const std::string& key, const YAML::Node& n,
                              const std::string& expected) const;
  template <class T> T decode(const std::string& key, const YAML::Node& n, Range r) const;
  void record(const std::string& key, const YAML::Node& value) const;
  void check_unknown(const YAML::Node& n, const std::string& path) const;
  std::string key_name(const YAML::Node& key, const std::string& section) const;

  std::shared_ptr<Document> doc_;
  YAML::Node node_;
  mutable YAML::Node out_;
  std::string path_;
};

namespace detail {
template <class T> struct ConfigType;
template <> struct ConfigType<double> { static std::string name() { return "a number"; } };
template <> struct ConfigType<float> { static std::string name() { return "a number"; } };
template <> struct ConfigType<int> { static std::string name() { return "an integer"; } };
template <> struct ConfigType<int64_t> { static std::string name() { return "an integer"; } };
template <> struct ConfigType<uint64_t> {
  static std::string name() { return "a non-negative integer"; }
};
template <> struct ConfigType<bool> { static std::string name() { return "true or false"; } };
template <> struct ConfigType<std::string> { static std::string name() { return "a string"; } };
template <class T> struct ConfigType<std::vector<T>> {
  static std::string name() {
    const std::string e = ConfigType<T>::name();
    return "a list of " + e.substr(e.find(' ') + 1) + "s";
  }
};
template <class T> constexpr bool is_number_v = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;
template <class T> struct is_vector : std::false_type {};
template <class T> struct is_vector<std::vector<T>> : std::true_type {};
std::string expected_text(const std::string& type_name, const Range& r);
}  // namespace detail

template <class T>
T Config::decode(const std::string& key, const YAML::Node& n, Range r) const {
  if constexpr (detail::is_vector<T>::value) {
    using E = typename T::value_type;
    if (!n.IsSequence()) bad_value(key, n, detail::ConfigType<T>::name());
    T out;
    for (std::size_t i = 0; i < n.size(); ++i)
      out.push_back(decode<E>(key + "[" + std::to_string(i) + "]", n[i], r));
    return out;
  } else {
    const std::string expected = detail::expected_text(detail::ConfigType<T>::name(), r);
    if (!n.IsScalar()) bad_value(key, n, expected);
    T v{};
    if (!YAML::convert<T>::decode(n, v)) bad_value(key, n, expected);
    if constexpr (detail::is_number_v<T>) {
      if (std::isnan(static_cast<double>(v)) || !r.contains(static_cast<double>(v)))
        bad_value(key, n, expected);
    }
    return v;
  }
}

template <class T>
T Config::get(const std::string& key, const T& fallback, Range r) const {
  mark(key);
  YAML::Node n = lookup(key);
  T v = (n && !n.IsNull()) ? decode<T>(key, n, r) : fallback;
  record(key, YAML::Node(v));
  return v;
}

template <class T>
T Config::require(const std::string& key, Range r) const {
  mark(key);
  YAML::Node n = lookup(key);
  if (!n || n.IsNull())
    fail(key, "missing required key (expected " +
                  detail::expected_text(detail::ConfigType<T>::name(), r) + ")");
  T v = decode<T>(key, n, r);
  record(key, YAML::Node(v));
  return v;
}

template <class T>
std::optional<T> Config::maybe(const std::string& key, Range r) const {
  mark(key);
  YAML::Node n = lookup(key);
  if (!n || n.IsNull()) return std::nullopt;
  T v = decode<T>(key, n, r);
  record(key, YAML::Node(v));
  return v;
}

}  // namespace lwrl
