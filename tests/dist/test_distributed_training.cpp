// Distributed training against one process. R ranks train with batch B / R each, and the
// single-process run trains with batch B:
//   - the first update is the same (same episodes; to float rounding),
//   - after 3 iterations the parameters are bit-identical on all ranks,
//   - only rank 0 writes the run directory.
// The R ranks are 2 rank threads (ThreadWorld) in every test run and, under mpiexec -n 2
// (test_distributed_training_mpi2), the 2 MPI processes.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "experiments/trainer.hpp"
#include "tests/dist/ranks.hpp"
#include "tests/support/test_support.hpp"

using namespace lwrl;
namespace fs = std::filesystem;

namespace {

torch::Tensor flat_params(Trainer& t) {
  std::vector<torch::Tensor> ps;
  for (const auto& p : t.policy()->trainable_parameters()) ps.push_back(p.detach().reshape({-1}));
  return torch::cat(ps).clone();
}

struct Trace {
  torch::Tensor initial, after_first, final;
  std::vector<ProgressRow> rows;
};

Trace train(const Experiment& exp, const std::string& dir, dist::Communicator& comm) {
  Trainer t(exp, RunDir{dir}, false, comm);
  Trace tr;
  tr.initial = flat_params(t);
  t.run(nullptr, [&](const ProgressRow& r) {
    if (tr.rows.empty()) tr.after_first = flat_params(t);
    tr.rows.push_back(r);
  });
  tr.final = flat_params(t);
  return tr;
}

struct Case {
  const char* file;
  std::vector<std::string> sets;
  double tolerance = 1e-3;  // of the first update's largest parameter change
};

class DistributedTraining : public ::testing::TestWithParam<Case> {};

// Runs `check` on the MPI world when started by mpiexec, else on 2 rank threads.
void on_ranks(const lwrl::testing::RankCheck& check) {
  if (dist::world().distributed()) return check(dist::world());
  lwrl::testing::on_rank_threads(2, check);
}

TEST_P(DistributedTraining, SameUpdateAsOneProcessAndIdenticalParametersOnEveryRank) {
  std::vector<std::string> sets = {"train.iterations=3", "train.num_envs=4",
                                   "train.env_threads=1", "train.eval_every=0",
                                   "train.log_timings=false"};
  sets.insert(sets.end(), GetParam().sets.begin(), GetParam().sets.end());
  const Experiment exp =
      Experiment::load(std::string(LWRL_SOURCE_DIR) + "/" + GetParam().file, sets);
  lwrl::testing::ScratchDir scratch("dist_training");
  const Trace single = train(exp, scratch.file("single"), dist::local());

  on_ranks([&](dist::Communicator& world) {
    // A folder per rank, so that "only rank 0 writes" is visible with rank threads too.
    lwrl::testing::ScratchDir mine("dist_training_rank" + std::to_string(world.rank()));
    const Trace dist = train(exp, mine.file("dist"), world);

    // The first update: N ranks with B / N rows each == one process with B rows.
    ASSERT_TRUE(dist.after_first.defined() && single.after_first.defined());
    const double step = (single.after_first - single.initial).abs().max().item<double>();
    const double diff = (dist.after_first - single.after_first).abs().max().item<double>();
    EXPECT_GT(step, 0.0) << "the update did not move the parameters";
    EXPECT_LE(diff, GetParam().tolerance * step + 1e-7)
        << "update " << step << ", difference " << diff;
    EXPECT_NEAR(dist.rows[0].at("AverageReturn"), single.rows[0].at("AverageReturn"),
                1e-5 * std::abs(single.rows[0].at("AverageReturn")));
    EXPECT_EQ(dist.rows[0].at("NumTrajs"), single.rows[0].at("NumTrajs"));
    EXPECT_EQ(dist.rows[0].at("EnvSteps"), single.rows[0].at("EnvSteps"));
    EXPECT_NEAR(dist.rows[0].at("MeanKL"), single.rows[0].at("MeanKL"),
                1e-3 * single.rows[0].at("MeanKL") + 1e-9);

    // After 3 iterations: the same bits on every rank.
    const torch::Tensor p = dist.final.to(torch::kFloat64).contiguous();
    const std::vector<double> all = world.allgatherv(
        span<const double>(p.data_ptr<double>(), static_cast<std::size_t>(p.numel())));
    const std::size_t n = static_cast<std::size_t>(p.numel());
    for (int r = 1; r < world.size(); ++r)
      EXPECT_EQ(std::memcmp(all.data(), all.data() + r * n, n * sizeof(double)), 0)
          << "rank " << r << "'s parameters differ from rank 0's";

    // Only rank 0 writes the run directory.
    EXPECT_EQ(fs::exists(mine.file("dist/progress.csv")), world.is_root());
    EXPECT_EQ(fs::exists(mine.file("dist/checkpoint.pt")), world.is_root());
  });
}

INSTANTIATE_TEST_SUITE_P(
    Algorithms, DistributedTraining,
    ::testing::Values(
        Case{"experiments/bay_bridge/vpg.yaml", {"train.batch_size=480"}},
        // With rllab's CG damping of 1e-5 the Fisher matrix is so ill-conditioned that float
        // rounding (sums in another order) moves some components of the step by up to 10 %;
        // with 0.1 (Spinning Up's) the step agrees to 1e-5.
        // accept_violation: the natural step is taken even when garage's test would reject it,
        // so that there is an update to compare.
        Case{"experiments/bay_bridge/tnpg.yaml",
             {"train.batch_size=480", "algo.cg_damping=0.1", "algo.accept_violation=true"}},
        Case{"experiments/bay_bridge/trpo.yaml",
             {"train.batch_size=480", "algo.cg_damping=0.1", "algo.fvp_subsample=5"}},
        Case{"experiments/bay_bridge/ppo_clip.yaml", {"train.batch_size=480", "algo.minibatches=4"}},
        // 20 L-BFGS iterations amplify float rounding to ~1e-3 of the step
        Case{"experiments/bay_bridge/ppo_penalty.yaml", {"train.batch_size=480"}, 1e-2},
        // a value-network baseline and observation normalisation
        Case{"experiments/pendulum/ppo_clip.yaml",
             {"train.batch_size=800", "policy.normalize_obs=true", "baseline.minibatch_size=64"}},
        Case{"experiments/pendulum/trpo.yaml", {"train.batch_size=800", "policy.normalize_obs=true"}}),
    [](const auto& info) {
      std::string f = info.param.file;
      f = f.substr(f.find('/') + 1);
      f = f.substr(0, f.find('.'));
      for (char& c : f) if (c == '/') c = '_';
      return f;
    });

TEST(DistributedTraining, NumEnvsMustSplitEvenlyOverTheRanks) {
  const auto check = [](dist::Communicator& world) {
    const Experiment exp =
        Experiment::load(std::string(LWRL_SOURCE_DIR) + "/experiments/bay_bridge/vpg.yaml",
                         {"train.num_envs=" + std::to_string(world.size() + 1)});
    lwrl::testing::ScratchDir scratch("dist_split_rank" + std::to_string(world.rank()));
    const std::string msg = lwrl::testing::input_error_of(
        [&] { Trainer t(exp, RunDir{scratch.file("run")}, false, world); });
    EXPECT_NE(msg.find("train.num_envs"), std::string::npos) << msg;
    EXPECT_NE(msg.find("multiple of the " + std::to_string(world.size())), std::string::npos)
        << msg;
  };
  if (dist::world().distributed()) return check(dist::world());
  lwrl::testing::on_rank_threads(3, check);
}

}  // namespace

// `lwrl train` with train.ranks > 1 runs the ranks side by side in one process
// (ThreadWorld::Schedule::concurrent). The collectives are the same, so the run must give the
// bits of the turn-taking schedule (which is as deterministic as R processes), initial
// networks included: the trainer draws them under one lock from LibTorch's shared generator.
TEST(DistributedTraining, RanksSideBySideGiveTheNumbersOfRanksTakingTurns) {
  const Experiment exp = Experiment::load(
      std::string(LWRL_SOURCE_DIR) + "/experiments/pendulum/ppo_clip.yaml",
      {"train.iterations=3", "train.num_envs=4", "train.env_threads=1", "train.eval_every=0",
       "train.log_timings=false", "train.batch_size=800", "policy.normalize_obs=true",
       "baseline.minibatch_size=64"});
  auto train_on = [&](dist::ThreadWorld::Schedule schedule, const std::string& tag) {
    Trace root;
    dist::ThreadWorld::run(
        2,
        [&](dist::Communicator& world) {
          lwrl::testing::ScratchDir mine("dist_schedule_" + tag + std::to_string(world.rank()));
          Trace t = train(exp, mine.file("run"), world);
          if (world.is_root()) root = t;
        },
        schedule);
    return root;
  };
  const Trace turns = train_on(dist::ThreadWorld::Schedule::turns, "turns");
  const Trace side = train_on(dist::ThreadWorld::Schedule::concurrent, "side");
  ASSERT_TRUE(turns.final.defined() && side.final.defined());
  EXPECT_TRUE(torch::equal(turns.initial, side.initial));
  EXPECT_TRUE(torch::equal(turns.final, side.final));
  ASSERT_EQ(turns.rows.size(), side.rows.size());
  for (std::size_t i = 0; i < turns.rows.size(); ++i)
    EXPECT_EQ(turns.rows[i].at("AverageReturn"), side.rows[i].at("AverageReturn"));
}
