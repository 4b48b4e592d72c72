#include "agents/policies/baseline.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/torch/tensor_view.hpp"
#include "nets/activation.hpp"
#include "nets/conv1d_encoder.hpp"
#include "nets/mlp.hpp"

namespace lwrl {

BaselineConfig BaselineConfig::read(const Config& s) {
  BaselineConfig c;
  c.type = s.choice("type", c.type, {"linear", "value_net", "zero"});
  c.ridge = s.get<double>("ridge", c.ridge, positive());
  c.network = s.choice("network", c.network, {"mlp", "conv"});
  c.hidden = s.get<std::vector<int>>("hidden", c.hidden, at_least(1));
  c.channels = s.get<std::vector<int>>("channels", c.channels, at_least(1));
  c.kernels = s.get<std::vector<int>>("kernels", c.kernels, at_least(1));
  if (c.channels.empty() || c.kernels.size() != c.channels.size())
    s.fail("kernels", "expected one odd kernel size per entry of a non-empty `channels`");
  for (int k : c.kernels)
    if (k % 2 == 0) s.fail("kernels", "expected odd kernel sizes, got " + std::to_string(k));
  c.activation = s.choice("activation", c.activation, {"tanh", "relu", "elu", "sigmoid"});
  c.learning_rate = s.get<double>("learning_rate", c.learning_rate, positive());
  c.epochs = s.get<int>("epochs", c.epochs, at_least(1));
  c.minibatch_size = s.get<int>("minibatch_size", c.minibatch_size, at_least(1));
  c.seed = s.get<uint64_t>("seed", c.seed);
  return c;
}

torch::Tensor linear_baseline_features(const torch::Tensor& obs, const torch::Tensor& t) {
  const int64_t b = obs.size(0);
  const torch::Tensor o = obs.to(torch::kFloat64).reshape({b, -1}).clamp(-10.0, 10.0);
  const torch::Tensor al = (t.to(torch::kFloat64).reshape({b, 1})) / 100.0;
  return torch::cat({o, o.pow(2), al, al.pow(2), al.pow(3), torch::ones({b, 1}, o.options())}, 1);
}

namespace {

class ZeroBaseline final : public Baseline {
 public:
  torch::Tensor predict(const torch::Tensor& obs, const torch::Tensor&) override {
    return torch::zeros({obs.size(0)});
  }
  void fit(const torch::Tensor&, const torch::Tensor&, const torch::Tensor&,
           const Shard&) override {}
  std::string to_bytes() override { return tensors_to_bytes({torch::zeros({0})}); }
  void from_bytes(const std::string& bytes) override {
    tensors_from_bytes(bytes, "zero baseline");
  }
};

// Ridge regression (rllab LinearFeatureBaseline): w = (X^T X + r I)^-1 X^T y, with r x10 until
// the solution is finite (at most 5 tries).
class LinearFeatureBaseline final : public Baseline {
 public:
  LinearFeatureBaseline(double ridge, int64_t obs_size) : ridge_(ridge), obs_size_(obs_size) {}

  torch::Tensor predict(const torch::Tensor& obs, const torch::Tensor& t) override {
    if (!coeffs_.defined()) return torch::zeros({obs.size(0)});
    return linear_baseline_features(obs, t).matmul(coeffs_).to(torch::kFloat32);
  }

  void fit(const torch::Tensor& obs, const torch::Tensor& t, const torch::Tensor& returns,
           const Shard& shard) override {
    const torch::Tensor x = linear_baseline_features(obs, t).contiguous();
    const torch::Tensor y = returns.to(torch::kFloat64).reshape({-1}).contiguous();
    const int64_t n = x.size(0), f = x.size(1);
    if (y.size(0) != n) throw std::invalid_argument("linear baseline: returns/obs size mismatch");
    using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    Eigen::Map<const RowMat> X(x.data_ptr<double>(), n, f);
    Eigen::Map<const Eigen::VectorXd> Y(y.data_ptr<double>(), n);
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(f, f);
    gram.selfadjointView<Eigen::Lower>().rankUpdate(X.transpose());
    gram = gram.selfadjointView<Eigen::Lower>();
    Eigen::VectorXd rhs = X.transpose() * Y;
    if (shard.distributed()) {  // X^T X and X^T y are sums over rows: sum them over the ranks
      shard.comm->allreduce_sum(span<double>(gram.data(), static_cast<std::size_t>(gram.size())));
      shard.comm->allreduce_sum(span<double>(rhs.data(), static_cast<std::size_t>(rhs.size())));
    }
    double r = ridge_;
    for (int attempt = 0; attempt < 5; ++attempt, r *= 10) {
      Eigen::MatrixXd a = gram;
      a.diagonal().array() += r;
      const Eigen::VectorXd w = a.ldlt().solve(rhs);
      if (w.allFinite()) {
        coeffs_ = torch::from_blob(const_cast<double*>(w.data()), {f}, torch::kFloat64).clone();
        return;
      }
    }
  }

  std::string to_bytes() override {
    return tensors_to_bytes({coeffs_.defined() ? coeffs_ : torch::zeros({0}, torch::kFloat64)});
  }
  void from_bytes(const std::string& bytes) override {
    auto ts = tensors_from_bytes(bytes, "linear baseline");
    if (ts.size() != 1 || (ts[0].numel() != 0 && ts[0].numel() != 2 * obs_size_ + 4))
      throw InputError("linear baseline: saved coefficients do not match the observation size");
    coeffs_ = ts[0].numel() == 0 ? torch::Tensor() : ts[0].to(torch::kFloat64);
  }

 private:
  double ridge_;
  int64_t obs_size_;
  torch::Tensor coeffs_;  // [2 obs_size + 4] float64, undefined before the first fit
};

// V(s, t): an MLP over [obs, t/100], or a conv encoder over the cells whose flattened features
// (with t/100) feed a linear layer. Fitted by Adam on the mean squared error to standardised
// returns.
struct ValueNetImpl : torch::nn::Module {
  ValueNetImpl(const BaselineConfig& c, const EnvSpec& spec) {
    obs_size = static_cast<int64_t>(spec.obs_size());
    if (c.network == "mlp") {
      mlp = register_module("mlp", Mlp(obs_size + 1, c.hidden, 1, c.activation, 1.0));
    } else {
      const auto& shape = spec.observation.shape;
      if (shape.size() != 2)
        throw InputError("baseline.network conv needs a [cells x features] observation, got " +
                         spec.observation.describe());
      cells = shape[0];
      chans = shape[1];
      encoder = register_module("encoder", Conv1dEncoder(chans, c.channels, c.kernels, c.activation));
      out = register_module("out", torch::nn::Linear(encoder->out_channels() * cells + 1, 1));
    }
  }
  torch::Tensor forward(const torch::Tensor& obs, const torch::Tensor& t) {
    const int64_t b = obs.size(0);
    const torch::Tensor tt = t.to(torch::kFloat32).reshape({b, 1}) / 100.0;
    const torch::Tensor x = obs.to(torch::kFloat32).reshape({b, obs_size});
    if (mlp) return mlp->forward(torch::cat({x, tt}, 1)).reshape({b});
    const torch::Tensor f = encoder->forward(x.view({b, cells, chans}).transpose(1, 2));
    return out->forward(torch::cat({f.reshape({b, -1}), tt}, 1)).reshape({b});
  }
  int64_t obs_size = 0, cells = 0, chans = 0;
  Mlp mlp{nullptr};
  Conv1dEncoder encoder{nullptr};
  torch::nn::Linear out{nullptr};
};
TORCH_MODULE(ValueNet);

class ValueNetBaseline final : public Baseline {
 public:
  ValueNetBaseline(const BaselineConfig& c, const EnvSpec& spec)
      : cfg_(c), net_(c, spec), opt_(net_->parameters(), torch::optim::AdamOptions(c.learning_rate)),
        rng_(c.seed) {}

  torch::Tensor predict(const torch::Tensor& obs, const torch::Tensor& t) override {
    torch::NoGradGuard ng;
    return net_->forward(obs, t) * ret_std_ + ret_mean_;
  }

  void fit(const torch::Tensor& obs, const torch::Tensor& t, const torch::Tensor& returns,
           const Shard& shard) override {
    // Distributed: the shuffle is one of the global rows (the same on every rank); each rank
    // takes the rows of a minibatch it holds and the gradients are summed over the ranks.
    const int64_t n = shard.distributed() ? shard.global_rows : obs.size(0);
    if (n == 0) return;
    const torch::Tensor y = returns.to(torch::kFloat32).reshape({-1});
    if (shard.distributed()) {
      const auto [m, var] = shard.moments(y, n);
      ret_mean_ = m;
      ret_std_ = n > 1 ? std::max(std::sqrt(var), 1e-6) : 1.0;
    } else {
      ret_mean_ = y.mean().item<double>();
      ret_std_ = n > 1 ? std::max(y.std().item<double>(), 1e-6) : 1.0;
    }
    const torch::Tensor target = (y - ret_mean_) / ret_std_;
    const auto params = net_->parameters();
    rng_.reseed(cfg_.seed * 1000003ull + static_cast<uint64_t>(fits_++));  // resumable shuffles
    std::vector<int64_t> perm(n);
    for (int64_t i = 0; i < n; ++i) perm[i] = i;
    for (int e = 0; e < cfg_.epochs; ++e) {
      for (int64_t i = n - 1; i > 0; --i)  // Fisher-Yates from lwrl::Rng: reproducible
        std::swap(perm[i], perm[static_cast<int64_t>(rng_.next_u64() % (i + 1))]);
      const torch::Tensor p = torch::tensor(perm, torch::kInt64);
      for (int64_t s = 0; s < n; s += cfg_.minibatch_size) {
        const int64_t end = std::min(n, s + cfg_.minibatch_size);
        const torch::Tensor idx = shard.select(p.slice(0, s, end));
        opt_.zero_grad();
        if (idx.numel() > 0) {
          const torch::Tensor err =
              net_->forward(obs.index_select(0, idx), t.index_select(0, idx)) -
              target.index_select(0, idx);
          shard.mean(err.pow(2), end - s).backward();
        }
        shard.sum_gradients(params);
        opt_.step();
      }
    }
  }

  std::string to_bytes() override {
    std::vector<torch::Tensor> ts{torch::tensor({ret_mean_, ret_std_}, torch::kFloat64)};
    for (auto& p : net_->parameters()) ts.push_back(p.detach());
    // Adam's moments and the fit count, so that a resumed run fits exactly as an uninterrupted one.
    torch::serialize::OutputArchive archive;
    opt_.save(archive);
    std::ostringstream os;
    archive.save_to(os);
    const std::string adam = os.str();
    ts.push_back(torch::tensor({fits_}, torch::kInt64));
    ts.push_back(torch::from_blob(const_cast<char*>(adam.data()),
                                  {static_cast<int64_t>(adam.size())}, torch::kUInt8).clone());
    return tensors_to_bytes(ts);
  }
  void from_bytes(const std::string& bytes) override {
    auto ts = tensors_from_bytes(bytes, "value-net baseline");
    auto params = net_->parameters();
    if (ts.size() != params.size() + 3 || ts[0].numel() != 2)
      throw InputError("value-net baseline: saved state does not match this network");
    for (std::size_t i = 0; i < params.size(); ++i)
      if (ts[i + 1].sizes() != params[i].sizes())
        throw InputError("value-net baseline: saved parameter " + std::to_string(i) +
                         " has a different shape");
    torch::NoGradGuard ng;
    for (std::size_t i = 0; i < params.size(); ++i) params[i].copy_(ts[i + 1]);
    ret_mean_ = ts[0][0].item<double>();
    ret_std_ = ts[0][1].item<double>();
    fits_ = ts[params.size() + 1].item<int64_t>();
    const torch::Tensor adam = ts[params.size() + 2].contiguous();
    std::istringstream is(std::string(reinterpret_cast<const char*>(adam.data_ptr<uint8_t>()),
                                      static_cast<std::size_t>(adam.numel())));
    torch::serialize::InputArchive archive;
    archive.load_from(is);
    opt_.load(archive);
  }

 private:
  BaselineConfig cfg_;
  ValueNet net_;
  torch::optim::Adam opt_;
  Rng rng_;
  int64_t fits_ = 0;
  double ret_mean_ = 0.0, ret_std_ = 1.0;
};

}  // namespace

std::unique_ptr<Baseline> make_baseline(const BaselineConfig& cfg, const EnvSpec& spec) {
  if (cfg.type == "zero") return std::make_unique<ZeroBaseline>();
  if (cfg.type == "linear")
    return std::make_unique<LinearFeatureBaseline>(cfg.ridge, static_cast<int64_t>(spec.obs_size()));
  if (cfg.type == "value_net") return std::make_unique<ValueNetBaseline>(cfg, spec);
  throw InputError("baseline.type: unknown baseline \"" + cfg.type +
                   "\" (expected linear, value_net or zero)");
}

}  // namespace lwrl
