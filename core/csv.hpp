#pragma once
// CSV files: a progress writer (header once, one row per iteration, flushed at every row) and a
// small reader for numeric tables (progress.csv, demand profiles, time-space diagrams).
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace lwrl {

class CsvWriter {
 public:
  // Opens `path`. With append=true and an existing file whose header equals `columns`, rows are
  // appended after the last complete row; otherwise the file is created with the header.
  CsvWriter(const std::string& path, std::vector<std::string> columns, bool append = false);
  const std::vector<std::string>& columns() const { return columns_; }
  // One row; values in column order. Written and flushed at once.
  void row(const std::vector<double>& values);
  // One row by column name; missing columns are left empty, unknown ones are an error.
  void row(const std::map<std::string, double>& values);

 private:
  std::string path_;
  std::vector<std::string> columns_;
  std::ofstream out_;
};

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;  // empty cells are NaN
  int column(const std::string& name) const;  // -1 when absent
  std::vector<double> column_values(const std::string& name) const;
};

// Reads a numeric CSV with a header row; InputError naming file and line on a bad cell.
CsvTable read_csv(const std::string& path, bool has_header = true);
// Keeps only the first `keep_rows` data rows of a CSV file (used by --resume), atomically.
void truncate_csv(const std::string& path, std::size_t keep_rows);

std::string format_number(double v);

}  // namespace lwrl
