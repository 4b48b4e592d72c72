// The lwrl command under mpiexec -n 2, as a user runs it on a cluster: training writes one run
// directory (rank 0) and resumes; a failure on one rank or on all ends the job within seconds
// with a non-zero exit and the message; `lwrl sweep` spreads seeds over the ranks and writes
// one table over all of them.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/csv.hpp"
#include "tests/support/test_support.hpp"

using namespace lwrl;
namespace fs = std::filesystem;

namespace {
struct Result {
  int code;
  std::string output;
  double seconds;
};

Result run(const std::string& cmd) {
  const auto t0 = std::chrono::steady_clock::now();
  Result r{-1, "", 0};
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.output += buf;
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string mpi2(const std::string& args) {
  return std::string(LWRL_MPIEXEC_2) + " " + LWRL_BINARY + " " + args;
}
std::string source(const std::string& rel) { return std::string(LWRL_SOURCE_DIR) + "/" + rel; }
const std::string kTiny =
    " --set train.batch_size=480 --set train.num_envs=2 --set train.env_threads=1"
    " --set train.eval_every=0";
}  // namespace

TEST(MpiCli, RankFailureEndsTheJobWithinSeconds) {
  const Result r = run(std::string(LWRL_MPIEXEC_2) + " " + RANK_FAILURE);
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_LT(r.seconds, 30.0) << "a rank was left waiting";
  EXPECT_NE(r.output.find("injected failure on the last rank (rank 1 of 2)"), std::string::npos)
      << r.output;
}

TEST(MpiCli, BadInputOnEveryRankExitsTwo) {
  lwrl::testing::ScratchDir d("mpi_bad");
  const Result r = run(mpi2("train " + source("experiments/bay_bridge/vpg.yaml") + kTiny +
                            " --set train.num_envs=3 --no-eval --out " + d.file("run")));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_LT(r.seconds, 30.0);
  EXPECT_NE(r.output.find("train.num_envs: expected a multiple of the 2 ranks"),
            std::string::npos) << r.output;
}

TEST(MpiCli, TrainWritesOneRunDirectoryAndResumes) {
  lwrl::testing::ScratchDir d("mpi_train");
  const std::string exp = source("experiments/bay_bridge/trpo.yaml");
  Result r = run(mpi2("train " + exp + kTiny + " --set train.iterations=2 --no-eval --out " +
                      d.file("run")));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("on 2 MPI ranks"), std::string::npos) << r.output;
  EXPECT_EQ(read_csv(d.file("run/progress.csv")).rows.size(), 2u);
  EXPECT_TRUE(fs::exists(d.file("run/policy.pt")));
  r = run(mpi2("train " + exp + kTiny + " --set train.iterations=4 --no-eval --resume --out " +
               d.file("run")));
  ASSERT_EQ(r.code, 0) << r.output;
  const CsvTable t = read_csv(d.file("run/progress.csv"));
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.column_values("Iteration"), (std::vector<double>{0, 1, 2, 3}));
}

TEST(MpiCli, SweepSpreadsSeedsOverRanksAndComparesThemAll) {
  lwrl::testing::ScratchDir d("mpi_sweep");
  const Result r = run(mpi2("sweep " + source("experiments/bay_bridge/vpg.yaml") + kTiny +
                            " --set train.iterations=2 --seeds 0-2 --episodes 2 --out " +
                            d.file("sweep")));
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* s : {"0", "1", "2"})
    EXPECT_TRUE(fs::exists(d.file(std::string("sweep/") + s + "/policy.pt"))) << s;
  std::string table;
  std::FILE* f = std::fopen(d.file("sweep/sweep/compare.md").c_str(), "r");
  ASSERT_NE(f, nullptr);
  char buf[4096];
  while (std::fgets(buf, sizeof buf, f)) table += buf;
  std::fclose(f);
  for (const char* s : {"bay_bridge_vpg s0", "bay_bridge_vpg s1", "bay_bridge_vpg s2"})
    EXPECT_NE(table.find(s), std::string::npos) << table;
  EXPECT_NE(r.output.find("over 3 seeds"), std::string::npos) << r.output;
  // Bad seed lists are input errors.
  const Result bad = run(mpi2("sweep " + source("experiments/bay_bridge/vpg.yaml") +
                              " --seeds 5-2 --out " + d.file("bad")));
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--seeds \"5-2\""), std::string::npos) << bad.output;
}
