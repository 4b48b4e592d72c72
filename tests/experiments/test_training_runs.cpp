// Training runs end to end: a two-iteration smoke run of each experiment family, resume after
// an interruption (no gap, no duplicate row, same numbers as an uninterrupted run), and the NaN
// guard (the run stops, the last good checkpoint loads).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/checkpoint.hpp"
#include "core/csv.hpp"
#include "envs/pendulum/pendulum.hpp"
#include "experiments/trainer.hpp"

using namespace lwrl;
namespace fs = std::filesystem;

namespace {
std::string source(const std::string& rel) { return std::string(LWRL_SOURCE_DIR) + "/" + rel; }

std::string fresh_dir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("lwrl_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d.string();
}

// The columns that do not depend on wall-clock time.
std::vector<std::vector<double>> deterministic_columns(const std::string& progress) {
  const CsvTable t = read_csv(progress);
  std::vector<std::vector<double>> out;
  for (const char* c : {"Iteration", "AverageReturn", "StdReturn", "EnvSteps", "MeanKL",
                        "Entropy", "LossBefore", "LossAfter"})
    out.push_back(t.column_values(c));
  return out;
}

const std::vector<std::string> kSmall = {"train.iterations=2", "train.batch_size=64",
                                         "train.num_envs=2", "train.env_threads=2"};
}  // namespace

class SmokeRun : public ::testing::TestWithParam<std::string> {};

TEST_P(SmokeRun, TwoIterationsWriteTheRunDirectory) {
  torch::set_num_threads(1);
  std::vector<std::string> sets = kSmall;
  if (GetParam().find("i210e") != std::string::npos) sets.push_back("train.batch_size=450");
  const Experiment exp = Experiment::load(source("experiments/" + GetParam()), sets);
  const RunDir run = make_run_dir(fresh_dir("smoke"), exp.name, exp.seed);
  Trainer t(exp, run, false);
  ASSERT_TRUE(t.run());
  EXPECT_EQ(read_csv(run.progress()).rows.size(), 2u);
  EXPECT_TRUE(fs::exists(run.config()));
  EXPECT_NO_THROW(Checkpoint::load(run.checkpoint()));
  fs::remove_all(run.path);
}

INSTANTIATE_TEST_SUITE_P(Families, SmokeRun,
                         ::testing::Values("pendulum/trpo.yaml", "pendulum/ppo_clip.yaml",
                                           "bay_bridge/vpg.yaml", "bay_bridge/tnpg.yaml",
                                           "bay_bridge/ppo_penalty.yaml", "painter/trpo.yaml",
                                           "i210e/mwr.yaml", "i210e/nomwr.yaml"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (auto& c : n) if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(Resume, ContinuesWithoutGapAndMatchesAnUninterruptedRun) {
  torch::set_num_threads(1);
  for (const char* file : {"experiments/pendulum/trpo.yaml", "experiments/pendulum/ppo_clip.yaml"}) {
    SCOPED_TRACE(file);
    std::vector<std::string> four = kSmall;
    four.push_back("train.iterations=4");
    std::vector<std::string> two = kSmall;
    two.push_back("train.iterations=2");
    const Experiment exp4 = Experiment::load(source(file), four);
    const Experiment exp2 = Experiment::load(source(file), two);

    const RunDir whole = make_run_dir(fresh_dir("whole"), exp4.name, 0);
    Trainer(exp4, whole, false).run();

    const RunDir parts = make_run_dir(fresh_dir("parts"), exp4.name, 0);
    Trainer(exp2, parts, false).run();            // "interrupted" after 2 iterations
    Trainer(exp4, parts, /*resume=*/true).run();  // continues to 4

    const auto a = deterministic_columns(whole.progress());
    const auto b = deterministic_columns(parts.progress());
    ASSERT_EQ(b[0], (std::vector<double>{0, 1, 2, 3}));  // no gap, no duplicate
    EXPECT_EQ(a, b);
    const std::string pa = Checkpoint::load(whole.checkpoint()).at("policy");
    const std::string pb = Checkpoint::load(parts.checkpoint()).at("policy");
    EXPECT_TRUE(pa == pb) << "the final policies differ";
    fs::remove_all(whole.path);
    fs::remove_all(parts.path);
  }
}

TEST(Resume, DropsRowsWrittenAfterTheLastCheckpoint) {
  torch::set_num_threads(1);
  std::vector<std::string> sets = kSmall;
  sets.push_back("train.iterations=3");
  const Experiment exp = Experiment::load(source("experiments/pendulum/trpo.yaml"), sets);
  const RunDir run = make_run_dir(fresh_dir("killed"), exp.name, 0);
  Trainer(exp, run, false).run();
  // A kill between a progress row and its checkpoint leaves one row too many (and a torn line).
  {
    std::ofstream out(run.progress(), std::ios::app);
    out << "3,-1,2,3";
  }
  const Checkpoint before = Checkpoint::load(run.checkpoint());
  std::vector<std::string> more = kSmall;
  more.push_back("train.iterations=4");
  Trainer(Experiment::load(source("experiments/pendulum/trpo.yaml"), more), run, true).run();
  EXPECT_EQ(read_csv(run.progress()).column_values("Iteration"),
            (std::vector<double>{0, 1, 2, 3}));
  fs::remove_all(run.path);
}

namespace {
// Pendulum whose reward turns NaN after `good_steps` steps (counted over all episodes).
class NanAfter : public Pendulum {
 public:
  explicit NanAfter(int good_steps) : good_(good_steps) {}
  StepResult step(span<const float> a, span<float> obs) override {
    StepResult r = Pendulum::step(a, obs);
    if (++steps_ > good_) r.reward = std::nan("");
    return r;
  }

 private:
  int good_, steps_ = 0;
};
}  // namespace

TEST(NanGuard, StopsTheRunAndKeepsTheLastGoodCheckpoint) {
  torch::set_num_threads(1);
  std::vector<std::string> sets = kSmall;
  sets.push_back("train.iterations=5");
  sets.push_back("train.env_threads=1");
  Experiment exp = Experiment::load(source("experiments/pendulum/trpo.yaml"), sets);
  // Each iteration takes 200 steps per env (one episode): NaN in the third iteration.
  exp.env_factory = [] { return std::make_unique<NanAfter>(2 * 200 + 10); };
  const RunDir run = make_run_dir(fresh_dir("nan"), exp.name, 0);
  Trainer t(exp, run, false);
  try {
    t.run();
    FAIL() << "expected TrainingDiverged";
  } catch (const TrainingDiverged& e) {
    EXPECT_NE(std::string(e.what()).find("a reward is not finite"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("iteration 2"), std::string::npos) << e.what();
  }
  const Checkpoint c = Checkpoint::load(run.checkpoint());
  EXPECT_NE(c.at("meta").find("iteration: 2"), std::string::npos);
  GaussianPolicy p(exp.policy, exp.env_factory()->spec());
  EXPECT_NO_THROW(policy_from_bytes(p, c.at("policy"), run.checkpoint()));
  for (const auto& param : p->trainable_parameters())
    EXPECT_TRUE(torch::isfinite(param).all().item<bool>());
  fs::remove_all(run.path);
}

TEST(Determinism, SameConfigAndSeedGiveByteIdenticalProgress) {
  torch::set_num_threads(1);
  for (const char* file : {"experiments/bay_bridge/ppo_clip.yaml", "experiments/i210e/mwr.yaml"}) {
    SCOPED_TRACE(file);
    std::vector<std::string> sets = kSmall;
    sets.push_back("train.log_timings=false");  // the wall-clock columns are left empty
    sets.push_back("train.eval_every=1");
    if (std::string(file).find("i210e") != std::string::npos) sets.push_back("train.batch_size=450");
    const Experiment exp = Experiment::load(source(file), sets);
    std::vector<std::string> progress;
    for (int k = 0; k < 2; ++k) {
      const RunDir run = make_run_dir(fresh_dir("det" + std::to_string(k)), exp.name, 0);
      Trainer(exp, run, false).run();
      progress.push_back(read_file(run.progress()));
      fs::remove_all(run.path);
    }
    EXPECT_EQ(progress[0].size(), progress[1].size());
    EXPECT_TRUE(progress[0] == progress[1]) << "progress.csv differs between two identical runs";
  }
}

// train.snapshot_every: a run directory of its own every K iterations, holding the state of
// that iteration (the last one byte for byte the final checkpoint).
TEST(Snapshots, EveryKIterationsARunDirectoryOfThatIteration) {
  torch::set_num_threads(1);
  std::vector<std::string> sets = kSmall;
  sets[0] = "train.iterations=4";
  sets.push_back("train.snapshot_every=2");
  sets.push_back("train.checkpoint_every=3");  // snapshot 2 serialised, snapshot 4 copied
  const Experiment exp = Experiment::load(source("experiments/pendulum/trpo.yaml"), sets);
  const RunDir run = make_run_dir(fresh_dir("snapshots"), exp.name, exp.seed);
  Trainer t(exp, run, false);
  ASSERT_TRUE(t.run());
  for (int k : {2, 4}) {
    const std::string dir = run.path + "/snapshots/" + std::to_string(k);
    ASSERT_TRUE(fs::exists(dir + "/config.yaml")) << dir;
    const Checkpoint c = Checkpoint::load(dir + "/checkpoint.pt");
    EXPECT_NE(c.entries.at("meta").find("iteration: " + std::to_string(k) + "\n"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(run.path + "/snapshots/1"));
  EXPECT_FALSE(fs::exists(run.path + "/snapshots/3"));
  auto bytes = [](const std::string& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(bytes(run.path + "/snapshots/4/checkpoint.pt"), bytes(run.checkpoint()));
  fs::remove_all(run.path);
}
