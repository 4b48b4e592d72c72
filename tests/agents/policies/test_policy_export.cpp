// TorchScript export: the exported policy.pt gives the C++ policy's deterministic actions (env
// units) to 1e-6, through torch::jit::load and through TorchScriptController; files that do not
// fit the env are rejected with an InputError naming the file. Also writes the fixture that
// check_exported_policy.py compares in Python (LWRL_EXPORT_DIR).
#include <gtest/gtest.h>

#include "tests/agents/policies/policy_specs.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "agents/policies/export.hpp"
#include "core/error.hpp"

using namespace lwrl;
namespace fs = std::filesystem;

namespace {
EnvSpec export_conv_spec() { return lwrl::testing::corridor_spec(); }
EnvSpec export_mlp_spec() {
  EnvSpec s;
  s.name = "toy";
  s.observation = Box::unbounded({5});
  s.action = Box::uniform({2}, -2.f, 2.f);
  return s;
}

class SpecOnlyEnv : public Env {
 public:
  explicit SpecOnlyEnv(EnvSpec s) : spec_(std::move(s)) {}
  const EnvSpec& spec() const override { return spec_; }
  void reset(uint64_t, span<float>) override {}
  StepResult step(span<const float>, span<float>) override { return {}; }

 private:
  EnvSpec spec_;
};

fs::path out_dir() {
  const char* d = std::getenv("LWRL_EXPORT_DIR");
  fs::path p = d ? fs::path(d) : fs::temp_directory_path() / ("lwrl_export_" + std::to_string(::getpid()));
  fs::create_directories(p);
  return p;
}

// A trained-looking policy: weights moved off their small initial values, statistics set.
GaussianPolicy make_policy(const PolicyConfig& c, const EnvSpec& spec, int64_t seed) {
  torch::manual_seed(seed);
  GaussianPolicy p(c, spec);
  std::vector<int64_t> shape{256};
  for (auto d : spec.observation.shape) shape.push_back(d);
  p->update_normalizer(torch::rand(shape) * 3 + 1);
  torch::NoGradGuard ng;
  for (auto& t : p->parameters()) t.add_(torch::randn(t.sizes()) * 0.5);
  return p;
}

torch::Tensor random_obs(const EnvSpec& spec, int64_t b) {
  std::vector<int64_t> shape{b};
  for (auto d : spec.observation.shape) shape.push_back(d);
  return torch::rand(shape) * 4;
}

void write_tensor(const fs::path& path, const torch::Tensor& t) {
  std::ofstream os(path);
  for (int64_t i = 0; i < t.dim(); ++i) os << (i ? " " : "") << t.size(i);
  os << "\n";
  os.precision(9);
  const auto c = t.contiguous();
  for (int64_t i = 0; i < c.numel(); ++i) os << c.data_ptr<float>()[i] << "\n";
}

void expect_agree(const torch::Tensor& a, const torch::Tensor& b) {
  ASSERT_EQ(a.sizes(), b.sizes());
  const double tol = 1e-6 * std::max(1.0, b.abs().max().item<double>());
  EXPECT_LE((a - b).abs().max().item<double>(), tol);
}
}  // namespace

TEST(PolicyExport, MlpPolicyMatchesAfterReload) {
  torch::set_num_threads(1);
  GaussianPolicy p = make_policy(PolicyConfig{}, export_mlp_spec(), 1);
  const fs::path path = out_dir() / "mlp_policy.pt";
  export_policy(p, path.string());
  auto m = torch::jit::load(path.string());
  const auto obs = random_obs(export_mlp_spec(), 64);
  const auto expect = p->to_env_action(p->mean_action(obs));
  expect_agree(m.forward({obs}).toTensor(), expect);
  // Actions span the box (the random weights make them saturate somewhere) and stay inside it.
  EXPECT_GE(expect.min().item<float>(), -2.f);
  EXPECT_LE(expect.max().item<float>(), 2.f);
}

TEST(PolicyExport, TanhSquashedPolicyMatchesAfterReload) {
  torch::set_num_threads(1);
  PolicyConfig c;
  c.squash = "tanh";
  c.init_mean = 2.0;
  for (bool bounded : {false, true}) {
    c.bounded_mean = bounded;
    c.init_mean = bounded ? 0.7 : 2.0;
    GaussianPolicy p = make_policy(c, export_mlp_spec(), 3);
    const fs::path path = out_dir() / "tanh_policy.pt";
    export_policy(p, path.string());
    auto m = torch::jit::load(path.string());
    const auto obs = random_obs(export_mlp_spec(), 64);
    const auto expect = p->to_env_action(p->mean_action(obs));
    expect_agree(m.forward({obs}).toTensor(), expect);
  }
}

TEST(PolicyExport, ConvMwrPolicyMatchesAndRunsAsController) {
  torch::set_num_threads(1);
  PolicyConfig c;
  c.network = "conv";
  c.heads = "mwr";
  c.per_ramp_log_std = true;
  const EnvSpec spec = export_conv_spec();
  GaussianPolicy p = make_policy(c, spec, 2);
  const fs::path dir = out_dir();
  const fs::path path = dir / "policy.pt";
  export_policy(p, path.string());

  torch::manual_seed(11);
  const auto obs = random_obs(spec, 32);
  const auto expect = p->to_env_action(p->mean_action(obs));
  auto m = torch::jit::load(path.string());
  expect_agree(m.forward({obs}).toTensor(), expect);

  TorchScriptController ctl(path.string(), spec);
  EXPECT_EQ(ctl.name(), "policy");
  SpecOnlyEnv env(spec);
  std::vector<float> o(obs[5].data_ptr<float>(), obs[5].data_ptr<float>() + spec.obs_size());
  std::vector<float> a(spec.act_size());
  ctl.act(env, o, a);
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR(a[i], expect[5][i].item<float>(), 1e-6 * 900);

  // The fixture for the Python check.
  write_tensor(dir / "obs.txt", obs);
  write_tensor(dir / "expected.txt", expect);
}

TEST(PolicyExport, MismatchedFilesAreRejected) {
  torch::set_num_threads(1);
  const fs::path dir = out_dir();
  GaussianPolicy p = make_policy(PolicyConfig{}, export_mlp_spec(), 3);
  const fs::path mlp_path = dir / "other_policy.pt";
  export_policy(p, mlp_path.string());
  try {
    TorchScriptController ctl(mlp_path.string(), export_conv_spec());
    FAIL() << "an mlp policy for obs [5] was accepted for obs [20, 3]";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(mlp_path.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("shape"), std::string::npos) << msg;
  }

  // A TorchScript model from elsewhere (no lwrl attributes) whose input size is different.
  torch::jit::Module foreign("__torch__.Foreign");
  foreign.register_buffer("w", torch::randn({3, 7}));
  foreign.define("def forward(self, x):\n    return torch.matmul(x.reshape([x.size(0), 7]), self.w.t())\n");
  const fs::path foreign_path = dir / "foreign.pt";
  foreign.save(foreign_path.string());
  EXPECT_THROW(TorchScriptController(foreign_path.string(), export_conv_spec()), InputError);
  // ... which does accept 7 inputs but returns 3 actions where the env wants 2.
  EnvSpec seven = export_mlp_spec();
  seven.observation = Box::unbounded({7});
  EXPECT_THROW(TorchScriptController(foreign_path.string(), seven), InputError);

  const fs::path junk = dir / "junk.pt";
  std::ofstream(junk) << "not a zip archive";
  EXPECT_THROW(TorchScriptController(junk.string(), export_conv_spec()), InputError);
  EXPECT_THROW(TorchScriptController((dir / "missing.pt").string(), export_conv_spec()), InputError);
}
