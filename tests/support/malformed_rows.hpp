#pragma once
// The machinery of the malformed-input tables: a row is a file (and, optionally, a second
// file it refers to) written to a scratch folder and loaded; loading must throw an
// lwrl::InputError whose message starts with the file's path (unless names_file is false) and
// contains every `expect` string. Any other exception, or none, fails the row.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace lwrl::testing {

struct MalformedRow {
  const char* name;
  const char* file;  // written in the scratch folder
  std::string text;  // may hold NUL bytes
  std::function<void(const std::string& path)> load;
  std::vector<std::string> expect;  // substrings of the message (besides the file name)
  const char* aux_file = nullptr;   // a second file the first one refers to
  const char* aux_text = nullptr;
  bool names_file = true;  // the message starts with the file's path
};

// gtest prints a row by its name.
inline void PrintTo(const MalformedRow& row, std::ostream* os) { *os << row.name; }

inline void expect_input_error(const MalformedRow& row, const std::filesystem::path& scratch) {
  namespace fs = std::filesystem;
  const fs::path dir = scratch / row.name;
  fs::create_directories(dir);
  const std::string path = (dir / row.file).string();
  std::ofstream(path, std::ios::binary) << row.text;
  if (row.aux_file) std::ofstream(dir / row.aux_file, std::ios::binary) << row.aux_text;

  // Relative paths inside an env section (painter's target_file) are taken from the cwd.
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  std::string message;
  bool input_error = false;
  try {
    row.load(path);
  } catch (const InputError& e) {
    input_error = true;
    message = e.what();
  } catch (const std::exception& e) {
    message = std::string("another exception: ") + e.what();
  }
  fs::current_path(cwd);

  ASSERT_TRUE(input_error) << (message.empty() ? "accepted without error" : message);
  if (row.names_file) {
    EXPECT_EQ(message.rfind(path, 0), 0u) << message;
  }
  for (const std::string& part : row.expect)
    EXPECT_NE(message.find(part), std::string::npos) << "missing \"" << part << "\" in\n"
                                                     << message;
}

}  // namespace lwrl::testing
