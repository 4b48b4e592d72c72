#include "core/csv.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/checkpoint.hpp"
#include "core/error.hpp"

namespace lwrl {

std::string format_number(double v) {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

static std::vector<std::string> split_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    std::size_t b = 0;
    while (b < cell.size() && cell[b] == ' ') ++b;
    cells.push_back(cell.substr(b));
  }
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

static std::string join(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? "," : "") + cells[i];
  return s;
}

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns, bool append)
    : path_(path), columns_(std::move(columns)) {
  bool write_header = true;
  if (append) {
    std::ifstream in(path);
    std::string header;
    if (in && std::getline(in, header)) {
      if (split_line(header) != columns_)
        throw InputError(path + ": existing header differs from the columns of this run");
      write_header = false;
    }
  }
  out_.open(path, append && !write_header ? std::ios::app : std::ios::trunc);
  if (!out_) throw std::runtime_error(path + ": cannot open for writing");
  if (write_header) {
    out_ << join(columns_) << "\n";
    out_.flush();
  }
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument(path_ + ": row has " + std::to_string(values.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) line += (i ? "," : "") + format_number(values[i]);
  out_ << line << "\n";
  out_.flush();
}

void CsvWriter::row(const std::map<std::string, double>& values) {
  std::vector<double> v(columns_.size(), std::numeric_limits<double>::quiet_NaN());
  std::size_t used = 0;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    auto it = values.find(columns_[i]);
    if (it != values.end()) { v[i] = it->second; ++used; }
  }
  if (used != values.size()) {
    for (const auto& kv : values) {
      bool known = false;
      for (const auto& c : columns_) known = known || c == kv.first;
      if (!known) throw std::invalid_argument(path_ + ": unknown column " + kv.first);
    }
  }
  row(v);
}

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> CsvTable::column_values(const std::string& name) const {
  const int c = column(name);
  if (c < 0) throw InputError("CSV has no column " + name);
  std::vector<double> out;
  for (const auto& r : rows) out.push_back(r[c]);
  return out;
}

CsvTable read_csv(const std::string& path, bool has_header) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  CsvTable t;
  std::string line;
  int lineno = 0;
  std::size_t width = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r" || line[0] == '#') continue;
    auto cells = split_line(line);
    if (has_header && t.header.empty()) {
      t.header = cells;
      width = cells.size();
      continue;
    }
    if (width == 0) width = cells.size();
    if (cells.size() != width)
      throw InputError(path + ":" + std::to_string(lineno) + ": expected " +
                       std::to_string(width) + " values, got " + std::to_string(cells.size()));
    std::vector<double> row;
    for (const auto& c : cells) {
      if (c.empty()) { row.push_back(std::numeric_limits<double>::quiet_NaN()); continue; }
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (end == c.c_str() || *end != '\0')
        throw InputError(path + ":" + std::to_string(lineno) + ": expected a number, got \"" +
                         c + "\"");
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

void truncate_csv(const std::string& path, std::size_t keep_rows) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  std::string line, kept;
  std::size_t n = 0;
  if (std::getline(in, line)) kept = line + "\n";
  while (n < keep_rows && std::getline(in, line)) {
    if (in.eof()) break;  // a last line without newline is half-written: drop it
    kept += line + "\n";
    ++n;
  }
  atomic_write(path, kept);
}

}  // namespace lwrl
