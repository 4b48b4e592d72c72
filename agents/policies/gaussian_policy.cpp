#include "agents/policies/gaussian_policy.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace lwrl {

namespace {
constexpr double kLog2Pi = 1.8378770664093453;  // log(2 pi)

torch::Tensor float_tensor(const std::vector<float>& v) {
  return torch::tensor(v, torch::kFloat32);
}

std::size_t stats_dim(const PolicyConfig& cfg, const EnvSpec& spec) {
  if (cfg.obs_norm != "feature") return spec.obs_size();
  if (spec.observation.shape.size() != 2)
    throw InputError("policy for env " + spec.name + ": obs_norm: feature needs a [cells x "
                     "features] observation, got " + spec.observation.describe());
  return static_cast<std::size_t>(spec.observation.shape[1]);
}
}  // namespace

GaussianDist GaussianDist::rows(const torch::Tensor& index) const {
  GaussianDist d{mean.index_select(0, index), log_std.index_select(0, index), {}};
  if (mask.defined()) d.mask = mask.index_select(0, index);
  return d;
}

torch::Tensor GaussianDist::sum_elements(const torch::Tensor& x) const {
  return mask.defined() ? (x * mask).sum(-1) : x.sum(-1);
}

GaussianPolicyImpl::GaussianPolicyImpl(const PolicyConfig& cfg, const EnvSpec& spec)
    : cfg_(cfg), spec_(spec), rms_(stats_dim(cfg, spec)),
      obs_size_(static_cast<int64_t>(spec.obs_size())),
      act_size_(static_cast<int64_t>(spec.act_size())) {
  const std::string what = "policy for env " + spec.name;
  if (obs_size_ <= 0 || act_size_ <= 0)
    throw InputError(what + ": empty observation or action space");
  if (spec.action.low.size() != spec.act_size() || spec.action.high.size() != spec.act_size())
    throw InputError(what + ": action box bounds do not match its shape");

  // Policy space [-1, 1] -> env box: offset + scale * a where both bounds are finite.
  std::vector<float> scale(act_size_, 1.f), offset(act_size_, 0.f);
  for (int64_t i = 0; i < act_size_; ++i) {
    const float lo = spec.action.low[i], hi = spec.action.high[i];
    if (std::isfinite(lo) && std::isfinite(hi)) {
      scale[i] = 0.5f * (hi - lo);
      offset[i] = 0.5f * (hi + lo);
    }
  }
  act_scale = register_buffer("act_scale", float_tensor(scale));
  act_offset = register_buffer("act_offset", float_tensor(offset));
  act_low = register_buffer("act_low", float_tensor(spec.action.low));
  act_high = register_buffer("act_high", float_tensor(spec.action.high));
  controlled_index_ = torch::tensor(
      std::vector<int64_t>(spec.controlled_cells.begin(), spec.controlled_cells.end()),
      torch::kInt64);
  obs_mean = register_buffer("obs_mean", torch::zeros({obs_size_}));
  obs_std = register_buffer("obs_std", torch::ones({obs_size_}));
  refresh_obs_buffers();

  bool state_log_std = false;
  if (cfg.network == "mlp") {
    mlp = register_module("mlp", Mlp(obs_size_, cfg.hidden, act_size_, cfg.activation,
                                     cfg.last_layer_scale));
  } else if (cfg.network == "conv") {
    const auto& shape = spec.observation.shape;
    if (shape.size() != 2)
      throw InputError(what + ": policy.network conv needs a [cells x features] observation, got " +
                       spec.observation.describe());
    if (static_cast<int64_t>(spec.controlled_cells.size()) != act_size_)
      throw InputError(what + ": policy.network conv needs one controlled cell per action (" +
                       std::to_string(act_size_) + "), the env gives " +
                       std::to_string(spec.controlled_cells.size()));
    for (int c : spec.controlled_cells)
      if (c < 0 || c >= shape[0])
        throw InputError(what + ": controlled cell " + std::to_string(c) + " outside the " +
                         std::to_string(shape[0]) + " cells");
    encoder = register_module("encoder", Conv1dEncoder(shape[1], cfg.channels, cfg.kernels,
                                                       cfg.activation));
    state_log_std = cfg.per_ramp_log_std;
    heads = register_module(
        "heads", RampHeads(encoder->out_channels(), spec.controlled_cells,
                           parse_head_sharing(cfg.heads), cfg.mwr_alpha, state_log_std,
                           cfg.last_layer_scale, cfg.init_log_std));
  } else {
    throw InputError(what + ": unknown policy.network \"" + cfg.network +
                     "\" (expected mlp or conv)");
  }
  if (!state_log_std)
    log_std = register_parameter("log_std", torch::full({act_size_}, cfg.init_log_std));
  if (cfg.init_mean != 0.0) {  // the output bias sets the initial mean
    if (cfg.bounded_mean && !(std::abs(cfg.init_mean) < 1.0))
      throw InputError(what + ": init_mean must lie in (-1, 1) with bounded_mean");
    const double bias = cfg.bounded_mean ? std::atanh(cfg.init_mean) : cfg.init_mean;
    torch::NoGradGuard ng;
    if (mlp) {
      mlp->layers().back()->bias.fill_(bias);
    } else {
      heads->mean_bias.fill_(bias);
      if (heads->ref_mean_bias.defined()) heads->ref_mean_bias.fill_(bias);
    }
  }
}

void GaussianPolicyImpl::refresh_obs_buffers() {
  torch::NoGradGuard ng;
  const auto var = rms_.var();
  const auto& mean = rms_.mean();
  auto m = obs_mean.accessor<float, 1>();
  auto s = obs_std.accessor<float, 1>();
  // Per feature: element i of [cells x features] is feature i % features.
  const std::size_t dim = rms_.dim();
  for (int64_t i = 0; i < obs_size_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i) % dim;
    m[i] = static_cast<float>(mean[k]);
    s[i] = static_cast<float>(std::sqrt(var[k] + kObsEps));
  }
}

torch::Tensor GaussianPolicyImpl::normalizer_rows(const torch::Tensor& obs) const {
  const int64_t dim = static_cast<int64_t>(rms_.dim());
  torch::Tensor x = obs.detach().to(torch::kFloat32).contiguous().reshape({-1, dim});
  if (dim != obs_size_ && spec_.cell_valid_feature >= 0)  // per feature: real cells only
    x = x.index({x.select(1, spec_.cell_valid_feature) > 0.5});
  return x.contiguous();
}

void GaussianPolicyImpl::update_normalizer(const torch::Tensor& obs) {
  const torch::Tensor x = normalizer_rows(obs);
  rms_.update(span<const float>(x.data_ptr<float>(), static_cast<std::size_t>(x.numel())),
              static_cast<std::size_t>(x.size(0)));
  refresh_obs_buffers();
}

void GaussianPolicyImpl::set_obs_stats(const RunningMeanStd& rms) {
  if (rms.dim() != rms_.dim())
    throw std::invalid_argument("set_obs_stats: dimension mismatch");
  rms_ = rms;
  refresh_obs_buffers();
}

int64_t GaussianPolicyImpl::obs_stats_dim() const { return static_cast<int64_t>(rms_.dim()); }

torch::Tensor GaussianPolicyImpl::valid_cells(const torch::Tensor& obs) const {
  if (spec_.cell_valid_feature < 0) return {};
  const auto& shape = spec_.observation.shape;
  const torch::Tensor raw = obs.to(torch::kFloat32).reshape({obs.size(0), shape[0], shape[1]});
  return (raw.select(2, spec_.cell_valid_feature) > 0.5).to(torch::kFloat32);
}

torch::Tensor GaussianPolicyImpl::action_mask(const torch::Tensor& obs) const {
  if (spec_.action_mask_feature < 0) return {};
  const auto& shape = spec_.observation.shape;
  const torch::Tensor x = obs.to(torch::kFloat32).reshape({obs.size(0), shape[0], shape[1]});
  return (x.select(2, spec_.action_mask_feature).index_select(1, controlled_index_) > 0.5)
      .to(torch::kFloat32);
}

torch::Tensor GaussianPolicyImpl::normalize(const torch::Tensor& obs) const {
  TORCH_CHECK(obs.dim() >= 1 && obs.numel() == obs.size(0) * obs_size_,
              "policy: expected observations [B, ", spec_.observation.describe(), "], got ",
              obs.sizes());
  torch::Tensor x = obs.to(torch::kFloat32).reshape({obs.size(0), obs_size_});
  if (cfg_.normalize_obs) x = torch::clamp((x - obs_mean) / obs_std, -kObsClip, kObsClip);
  const torch::Tensor valid = valid_cells(obs);  // padding cells read 0, as the conv's padding
  if (valid.defined()) {
    const auto& shape = spec_.observation.shape;
    x = (x.view({obs.size(0), shape[0], shape[1]}) * valid.unsqueeze(2)).reshape({obs.size(0), obs_size_});
  }
  return x;
}

RampOutput GaussianPolicyImpl::conv_forward(const torch::Tensor& x, const torch::Tensor& valid) {
  const int64_t batch = x.size(0);
  const auto& shape = spec_.observation.shape;
  if (batch > kConvChunkRows) {
    // Row blocks keep every activation small: one [3600 x 16 x 167] activation is 38 MB, and
    // allocations that large are fresh pages each time (page faults, zeroing), which made a
    // full-batch pass 10x slower per row than a minibatch. The rows are independent, so the
    // blocks give the same values; autograd flows through the concatenation.
    std::vector<torch::Tensor> means, log_stds;
    for (int64_t at = 0; at < batch; at += kConvChunkRows) {
      const int64_t rows = std::min(kConvChunkRows, batch - at);
      RampOutput part = conv_forward(x.narrow(0, at, rows),
                                     valid.defined() ? valid.narrow(0, at, rows) : valid);
      means.push_back(part.mean);
      if (part.log_std.defined()) log_stds.push_back(part.log_std);
    }
    RampOutput out;
    out.mean = torch::cat(means);
    if (!log_stds.empty()) out.log_std = torch::cat(log_stds);
    return out;
  }
  // [B, cells, features] -> [B, features, cells]: the encoder convolves over the cells.
  const torch::Tensor h = x.view({batch, shape[0], shape[1]}).transpose(1, 2);
  return heads->forward(valid.defined() ? encoder->forward(h, valid.unsqueeze(1))
                                        : encoder->forward(h));
}

GaussianDist GaussianPolicyImpl::dist(const torch::Tensor& obs) {
  const torch::Tensor x = normalize(obs);
  const int64_t batch = x.size(0);
  GaussianDist d;
  torch::Tensor raw_log_std;
  if (mlp) {
    d.mean = mlp->forward(x);
  } else {
    RampOutput out = conv_forward(x, valid_cells(obs));
    d.mean = out.mean;
    raw_log_std = out.log_std;
  }
  if (cfg_.bounded_mean) d.mean = torch::tanh(d.mean);
  if (!raw_log_std.defined()) raw_log_std = log_std.unsqueeze(0).expand({batch, act_size_});
  d.log_std = torch::clamp_min(raw_log_std, cfg_.min_log_std);
  d.mask = action_mask(obs);
  return d;
}

torch::Tensor GaussianPolicyImpl::sample(const GaussianDist& d, at::Generator& gen) {
  return sample_rows(d, gen, 0, d.mean.size(0));
}

torch::Tensor GaussianPolicyImpl::sample_rows(const GaussianDist& d, at::Generator& gen,
                                              int64_t first, int64_t total) {
  return from_noise(d, noise_rows(d, gen, first, total));
}

torch::Tensor GaussianPolicyImpl::noise_rows(const GaussianDist& d, at::Generator& gen,
                                             int64_t first, int64_t total) {
  std::vector<int64_t> shape(d.mean.sizes().begin(), d.mean.sizes().end());
  const int64_t rows = shape[0];
  shape[0] = total;
  return torch::randn(shape, gen, d.mean.options()).narrow(0, first, rows);
}

// a = mu + sigma eps
torch::Tensor GaussianPolicyImpl::from_noise(const GaussianDist& d, const torch::Tensor& eps) {
  torch::NoGradGuard ng;
  return d.mean.detach() + torch::exp(d.log_std.detach()) * eps;
}

// log N(a; mu, sigma) = -1/2 sum_i [((a_i - mu_i)/sigma_i)^2 + 2 log sigma_i + log 2 pi]
torch::Tensor GaussianPolicyImpl::log_prob(const GaussianDist& d, const torch::Tensor& a) {
  return d.sum_elements(log_prob_elements(d, a));
}

torch::Tensor GaussianPolicyImpl::log_prob_elements(const GaussianDist& d, const torch::Tensor& a) {
  const torch::Tensor z = (a - d.mean) * torch::exp(-d.log_std);
  const torch::Tensor lp = -0.5 * (z.pow(2) + 2.0 * d.log_std + kLog2Pi);
  return d.mask.defined() ? lp * d.mask : lp;
}

// H = sum_i [log sigma_i + 1/2 log(2 pi e)]
torch::Tensor GaussianPolicyImpl::entropy(const GaussianDist& d) {
  return d.sum_elements(d.log_std + 0.5 * (kLog2Pi + 1.0));
}

// KL(p||q) = sum_i [log(s_q/s_p) + (s_p^2 + (mu_p - mu_q)^2) / (2 s_q^2) - 1/2]
torch::Tensor GaussianPolicyImpl::kl(const GaussianDist& p, const GaussianDist& q) {
  const torch::Tensor var_p = torch::exp(2.0 * p.log_std);
  const torch::Tensor var_q = torch::exp(2.0 * q.log_std);
  return (p.mask.defined() ? p : q)
      .sum_elements(q.log_std - p.log_std + (var_p + (p.mean - q.mean).pow(2)) / (2.0 * var_q) - 0.5);
}

// Squashed Gaussian a = tanh(u): H(a) = H(u) + E[sum_i log(1 - tanh(u_i)^2)] (change of
// variables), estimated with the draws u of the batch. The PPO ratio and the KL need no
// correction: the Jacobian cancels in pi_new(a)/pi_old(a), and KL is invariant under tanh.
torch::Tensor GaussianPolicyImpl::action_entropy(const GaussianDist& d, const torch::Tensor& u) const {
  if (cfg_.squash != "tanh") return entropy(d);
  return entropy(d) + d.sum_elements(torch::log1p(-torch::tanh(u).pow(2) + 1e-12));
}

torch::Tensor GaussianPolicyImpl::mean_action(const torch::Tensor& obs) {
  torch::NoGradGuard ng;
  return dist(obs).mean;
}

torch::Tensor GaussianPolicyImpl::to_env_action(const torch::Tensor& a) const {
  const torch::Tensor env = (cfg_.squash == "tanh" ? torch::tanh(a) : a) * act_scale + act_offset;
  return torch::max(torch::min(env, act_high), act_low);
}

torch::Tensor GaussianPolicyImpl::regularizer() {
  return heads ? heads->mwr_penalty() : torch::zeros({});
}

void GaussianPolicyImpl::reset_log_std() {
  torch::NoGradGuard ng;
  if (log_std.defined()) log_std.fill_(cfg_.init_log_std);
  if (heads) heads->reset_log_std(cfg_.init_log_std);
}

std::vector<torch::Tensor> GaussianPolicyImpl::trainable_parameters() { return parameters(); }

// --- serialisation --------------------------------------------------------------------------

namespace {
constexpr int64_t kPolicyFormat = 0x6c77726c01;  // "lwrl" + version 1
}

std::string policy_to_bytes(GaussianPolicy& p) {
  torch::serialize::OutputArchive ar;
  ar.write("lwrl_policy_format", torch::tensor({kPolicyFormat}, torch::kInt64));
  for (const auto& kv : p->named_parameters()) ar.write("param." + kv.key(), kv.value().detach());
  for (const auto& kv : p->named_buffers()) ar.write("buffer." + kv.key(), kv.value());
  const RunningMeanStd& rms = p->obs_stats();
  ar.write("rms.count", torch::tensor({rms.count()}, torch::kFloat64));
  ar.write("rms.mean", torch::tensor(rms.mean(), torch::kFloat64));
  ar.write("rms.m2", torch::tensor(rms.m2(), torch::kFloat64));
  std::ostringstream os;
  ar.save_to(os);
  return os.str();
}

void policy_from_bytes(GaussianPolicy& p, const std::string& bytes, const std::string& what) {
  torch::serialize::InputArchive ar;
  try {
    std::istringstream is(bytes);
    ar.load_from(is);
  } catch (const c10::Error& e) {
    throw InputError(what + ": not a saved lwrl policy (" + e.what_without_backtrace() + ")");
  }
  auto read = [&](const std::string& key) {
    torch::Tensor t;
    if (!ar.try_read(key, t))
      throw InputError(what + ": saved policy has no entry \"" + key +
                       "\" (a different network or not an lwrl policy)");
    return t;
  };
  const torch::Tensor fmt = read("lwrl_policy_format");
  if (fmt.numel() != 1 || fmt.item<int64_t>() != kPolicyFormat)
    throw InputError(what + ": unknown lwrl policy format");
  // Read and check everything first, then assign: a failed load leaves the policy unchanged.
  std::vector<std::pair<torch::Tensor, torch::Tensor>> assign;
  auto check = [&](const std::string& key, const torch::Tensor& dst) {
    torch::Tensor src = read(key);
    if (src.sizes() != dst.sizes())
      throw InputError(what + ": \"" + key + "\" has shape " + c10::str(src.sizes()) +
                       ", this policy expects " + c10::str(dst.sizes()));
    assign.emplace_back(dst, src);
  };
  for (const auto& kv : p->named_parameters()) check("param." + kv.key(), kv.value());
  for (const auto& kv : p->named_buffers()) check("buffer." + kv.key(), kv.value());
  const torch::Tensor count = read("rms.count").to(torch::kFloat64);
  const torch::Tensor mean = read("rms.mean").to(torch::kFloat64).contiguous();
  const torch::Tensor m2 = read("rms.m2").to(torch::kFloat64).contiguous();
  const auto dim = static_cast<int64_t>(p->obs_stats().dim());
  if (count.numel() != 1 || mean.numel() != dim || m2.numel() != dim)
    throw InputError(what + ": observation statistics do not match the observation size " +
                     std::to_string(dim));
  {
    torch::NoGradGuard ng;
    for (auto& [dst, src] : assign) dst.copy_(src);
  }
  RunningMeanStd rms(static_cast<std::size_t>(dim));
  rms.merge(count.item<double>(),
            std::vector<double>(mean.data_ptr<double>(), mean.data_ptr<double>() + dim),
            std::vector<double>(m2.data_ptr<double>(), m2.data_ptr<double>() + dim));
  p->set_obs_stats(rms);
}

}  // namespace lwrl
