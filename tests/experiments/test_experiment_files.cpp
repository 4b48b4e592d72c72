// Every experiment file in experiments/ loads and validates; the resolved configuration it
// writes loads again to the same settings.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "experiments/experiment.hpp"

using namespace lwrl;
namespace fs = std::filesystem;

namespace {
bool beats_available() {
  if (std::getenv("LWRL_BEATS_DIR")) return true;
  return fs::exists(fs::path(LWRL_SOURCE_DIR) / "../shared/data/beats/210E_generated.xml");
}
std::vector<std::string> experiment_files() {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(LWRL_SOURCE_DIR) / "experiments"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}
}  // namespace

TEST(ExperimentFiles, EveryFileLoadsAndItsResolvedFormReloads) {
  const auto files = experiment_files();
  ASSERT_GE(files.size(), 12u);
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    if (f.find("beats") != std::string::npos && !beats_available()) {
      std::cout << "[ SKIPPED  ] " << f << ": the shared BeATS files are absent "
                << "(set LWRL_BEATS_DIR)\n";
      continue;
    }
    const Experiment x = Experiment::load(f);
    EXPECT_FALSE(x.name.empty());
    EXPECT_GT(x.train.iterations, 0);
    const auto resolved = fs::temp_directory_path() / "lwrl_resolved.yaml";
    {
      std::ofstream out(resolved);
      out << x.resolved_yaml();
    }
    // The resolved file sits elsewhere: relative scenario paths are already absolute or named.
    const Experiment y = Experiment::load(resolved.string());
    EXPECT_EQ(y.name, x.name);
    EXPECT_EQ(y.algo.name, x.algo.name);
    EXPECT_EQ(y.algo.step_size, x.algo.step_size);
    EXPECT_EQ(y.policy.hidden, x.policy.hidden);
    EXPECT_EQ(y.train.batch_size, x.train.batch_size);
    EXPECT_EQ(y.eval.controllers, x.eval.controllers);
    fs::remove(resolved);
  }
}

TEST(ExperimentFiles, TheI210ExperimentsDifferOnlyInTheirHeads) {
  const std::string dir = std::string(LWRL_SOURCE_DIR) + "/experiments/i210e/";
  const Experiment mwr = Experiment::load(dir + "mwr.yaml");
  const Experiment nomwr = Experiment::load(dir + "nomwr.yaml");
  EXPECT_EQ(mwr.policy.heads, "mwr");
  EXPECT_EQ(nomwr.policy.heads, "shared");
  EXPECT_EQ(mwr.policy.channels, nomwr.policy.channels);
  EXPECT_EQ(mwr.algo.name, nomwr.algo.name);
  EXPECT_EQ(mwr.train.batch_size, nomwr.train.batch_size);
  EXPECT_EQ(mwr.env_type, "freeway");
  EXPECT_EQ(mwr.eval.controllers, (std::vector<std::string>{"norm", "alinea"}));
}
