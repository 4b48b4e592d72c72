// CSV progress writer (header once, rows flushed, append on resume) and reader.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/checkpoint.hpp"
#include "core/csv.hpp"
#include "core/error.hpp"

using namespace lwrl;
namespace fs = std::filesystem;

TEST(Csv, WritesHeaderOnceAndAppendsOnResume) {
  const auto path = (fs::temp_directory_path() / "lwrl_progress_test.csv").string();
  {
    CsvWriter w(path, {"Iteration", "AverageReturn"});
    w.row({0, -1.5});
    // flushed at once: readable while the writer is open
    EXPECT_EQ(read_file(path), "Iteration,AverageReturn\n0,-1.5\n");
  }
  {
    CsvWriter w(path, {"Iteration", "AverageReturn"}, true);
    w.row(std::map<std::string, double>{{"Iteration", 1}});
  }
  EXPECT_EQ(read_file(path), "Iteration,AverageReturn\n0,-1.5\n1,\n");
  auto t = read_csv(path);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.column("AverageReturn"), 1);
  EXPECT_TRUE(std::isnan(t.rows[1][1]));
  truncate_csv(path, 1);
  EXPECT_EQ(read_file(path), "Iteration,AverageReturn\n0,-1.5\n");
  EXPECT_THROW(CsvWriter(path, {"Other"}, true), InputError);
  fs::remove(path);
}

TEST(Csv, BadCellNamesFileAndLine) {
  const auto path = (fs::temp_directory_path() / "lwrl_bad.csv").string();
  atomic_write(path, "a,b\n1,2\n3,x\n");
  try {
    read_csv(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":3: expected a number, got \"x\"");
  }
  fs::remove(path);
}
