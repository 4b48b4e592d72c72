#include "envs/scenario/beats_text.hpp"

#include <cstdlib>

namespace lwrl {

static std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

bool parse_number(const std::string& text, double& v) {
  const std::string s = trim(text);
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0';
}

std::vector<std::string> split_text(const std::string& s, char sep) {
  std::vector<std::string> out;
  if (trim(s).empty()) return out;
  std::size_t b = 0;
  while (true) {
    const std::size_t e = s.find(sep, b);
    out.push_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) break;
    b = e + 1;
  }
  if (trim(out.back()).empty()) out.pop_back();
  return out;
}

bool parse_series(const std::string& s, std::vector<std::vector<double>>& out, std::string& bad) {
  out.clear();
  for (const std::string& step : split_text(s, ',')) {
    std::vector<double> row;
    for (const std::string& item : split_text(step, ':')) {
      double v = 0;
      if (!parse_number(item, v)) {
        bad = trim(item);
        return false;
      }
      row.push_back(v);
    }
    if (row.empty()) {
      bad = trim(step);
      return false;
    }
    out.push_back(row);
  }
  return true;
}

}  // namespace lwrl
