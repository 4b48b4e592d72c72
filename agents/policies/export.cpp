#include "agents/policies/export.hpp"

#include <filesystem>
#include <sstream>

#include "core/checkpoint.hpp"
#include "core/error.hpp"
#include "nets/activation.hpp"

namespace lwrl {

namespace {
constexpr int64_t kExportVersion = 1;

std::string int_list(const std::vector<int64_t>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }
}  // namespace

torch::jit::Module export_module(GaussianPolicy& p) {
  torch::NoGradGuard ng;
  const EnvSpec& spec = p->spec();
  const PolicyConfig& cfg = p->config();
  const std::vector<int64_t>& shape = spec.observation.shape;
  const int64_t obs_size = static_cast<int64_t>(spec.obs_size());
  const int64_t act_size = static_cast<int64_t>(spec.act_size());

  torch::jit::Module m(c10::QualifiedName("__torch__.lwrl.ExportedGaussianPolicy"));
  auto buffer = [&](const std::string& name, const torch::Tensor& t) {
    m.register_buffer(name, t.detach().clone().contiguous());
  };
  m.register_attribute("obs_shape", c10::ListType::ofInts(), c10::IValue(shape));
  m.register_attribute("act_size", c10::IntType::get(), c10::IValue(act_size));
  m.register_attribute("lwrl_policy_version", c10::IntType::get(), c10::IValue(kExportVersion));
  buffer("obs_mean", p->obs_mean);
  buffer("obs_std", p->obs_std);
  buffer("act_scale", p->act_scale);
  buffer("act_offset", p->act_offset);
  buffer("act_low", p->act_low);
  buffer("act_high", p->act_high);

  // forward(): the same operations, in the same order, as GaussianPolicyImpl::dist().mean and
  // to_env_action(), so that both give the same numbers.
  std::ostringstream src;
  src << "def forward(self, obs):\n";
  src << "    assert obs.dim() == " << shape.size() + 1;
  for (std::size_t i = 0; i < shape.size(); ++i)
    src << " and obs.size(" << i + 1 << ") == " << shape[i];
  src << ", \"lwrl policy: expected observations of shape [B, " << int_list(shape).substr(1)
      << "\"\n";
  src << "    b = obs.size(0)\n";
  src << "    x = obs.float().reshape([b, " << obs_size << "])\n";
  if (cfg.normalize_obs)
    src << "    x = torch.clamp((x - self.obs_mean) / self.obs_std, " << std::to_string(-kObsClip) << ", "
        << std::to_string(kObsClip) << ")\n";
  if (spec.cell_valid_feature >= 0)  // padding cells read 0 (GaussianPolicyImpl::normalize)
    src << "    raw = obs.float().reshape([b, " << shape[0] << ", " << shape[1] << "])\n"
        << "    valid = (raw[:, :, " << spec.cell_valid_feature << "] > 0.5).float()\n"
        << "    x = (x.view([b, " << shape[0] << ", " << shape[1]
        << "]) * valid.unsqueeze(2)).reshape([b, " << obs_size << "])\n";
  if (p->mlp) {
    const auto& layers = p->mlp->layers();
    for (std::size_t i = 0; i < layers.size(); ++i) {
      buffer("w" + std::to_string(i), layers[i]->weight);
      buffer("b" + std::to_string(i), layers[i]->bias);
      const std::string lin = "torch.linear(x, self.w" + std::to_string(i) + ", self.b" +
                              std::to_string(i) + ")";
      src << "    x = "
          << (i + 1 < layers.size() ? activation_script(p->mlp->activation(), lin) : lin) << "\n";
    }
    src << "    mean = x\n";
  } else {
    src << "    h = x.view([b, " << shape[0] << ", " << shape[1] << "]).transpose(1, 2)\n";
    const auto& convs = p->encoder->layers();
    for (std::size_t i = 0; i < convs.size(); ++i) {
      const std::string w = "cw" + std::to_string(i), bb = "cb" + std::to_string(i);
      buffer(w, convs[i]->weight);
      buffer(bb, convs[i]->bias);
      const int64_t pad = convs[i]->options.kernel_size()->at(0) / 2;
      src << "    h = "
          << activation_script(p->encoder->activation(), "torch.conv1d(h, self." + w +
                                                             ", self." + bb + ", [1], [" +
                                                             std::to_string(pad) + "])")
          << (spec.cell_valid_feature >= 0 ? " * valid.unsqueeze(1)" : "") << "\n";
    }
    auto& heads = p->heads;
    buffer("cell_index", torch::tensor(std::vector<int64_t>(heads->cells().begin(),
                                                            heads->cells().end()),
                                       torch::kInt64));
    buffer("mean_weight", heads->mean_weight);
    buffer("mean_bias", heads->mean_bias);
    src << "    f = h.index_select(2, self.cell_index).transpose(1, 2)\n";
    src << "    mean = (f * self.mean_weight).sum(-1) + self.mean_bias\n";
  }
  if (cfg.bounded_mean) src << "    mean = torch.tanh(mean)\n";
  src << "    a = " << (cfg.squash == "tanh" ? "torch.tanh(mean)" : "mean")
      << " * self.act_scale + self.act_offset\n";
  src << "    return torch.max(torch.min(a, self.act_high), self.act_low)\n";
  m.define(src.str());
  m.eval();
  return m;
}

void export_policy(GaussianPolicy& p, const std::string& path) {
  torch::jit::Module m = export_module(p);
  std::ostringstream os;
  m.save(os);
  atomic_write(path, os.str());
}

TorchScriptController::TorchScriptController(const std::string& path, const EnvSpec& spec,
                                             std::string name)
    : spec_(spec), path_(path), name_(std::move(name)) {
  if (name_.empty()) name_ = std::filesystem::path(path).stem().string();
  if (!std::filesystem::exists(path)) throw InputError(path + ": no such TorchScript policy file");
  try {
    module_ = torch::jit::load(path);
  } catch (const c10::Error& e) {
    throw InputError(path + ": not a TorchScript module (" +
                     first_line(e.what_without_backtrace()) + ")");
  } catch (const std::exception& e) {
    throw InputError(path + ": not a TorchScript module (" + first_line(e.what()) + ")");
  }
  module_.eval();
  in_shape_ = {1};
  for (auto d : spec.observation.shape) in_shape_.push_back(d);
  const std::string env_shape = spec.observation.describe();
  if (module_.hasattr("obs_shape")) {
    const auto saved = module_.attr("obs_shape").toIntVector();
    if (saved != spec.observation.shape)
      throw InputError(path + ": the policy expects observations of shape " + int_list(saved) +
                       ", env " + spec.name + " gives " + env_shape);
  }
  torch::Tensor out;
  try {
    out = forward(torch::zeros(in_shape_));
  } catch (const std::exception& e) {
    throw InputError(path + ": forward() fails on an observation " + int_list(in_shape_) +
                     " of env " + spec.name + " (" + env_shape + "): " + first_line(e.what()));
  }
  if (out.numel() != static_cast<int64_t>(spec.act_size()))
    throw InputError(path + ": forward() returns " + std::to_string(out.numel()) +
                     " actions, env " + spec.name + " expects " + std::to_string(spec.act_size()));
}

torch::Tensor TorchScriptController::forward(const torch::Tensor& obs) {
  torch::NoGradGuard ng;
  c10::IValue out = module_.forward({obs});
  if (!out.isTensor()) throw InputError(path_ + ": forward() does not return a tensor");
  return out.toTensor().to(torch::kFloat32).contiguous();
}

void TorchScriptController::act(const Env&, span<const float> obs, span<float> action) {
  const torch::Tensor x =
      torch::from_blob(const_cast<float*>(obs.data()), in_shape_, torch::kFloat32);
  const torch::Tensor a = forward(x);
  const float* src = a.data_ptr<float>();
  const std::size_t n = std::min(action.size(), static_cast<std::size_t>(a.numel()));
  for (std::size_t i = 0; i < n; ++i) action[i] = src[i];
}

}  // namespace lwrl
