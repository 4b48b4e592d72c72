#include "core/torch/shard.hpp"

#include <cmath>
#include <stdexcept>

namespace lwrl {

Shard Shard::whole(int64_t rows) {
  Shard s;
  s.global_rows = rows;
  return s;
}

Shard Shard::of_batch(dist::Communicator& comm, int64_t T, int64_t n_local, int64_t n_total,
                      int64_t offset) {
  Shard s;
  s.comm = &comm;
  s.global_rows = T * n_total;
  if (!comm.distributed()) return s;
  // local row t n_local + i  <->  global row t n_total + offset + i
  const torch::Tensor t = torch::arange(T, torch::kLong).unsqueeze(1);
  const torch::Tensor i = torch::arange(n_local, torch::kLong).unsqueeze(0);
  s.global_index = (t * n_total + offset + i).reshape({-1});
  s.local_of_global = torch::full({s.global_rows}, -1, torch::kLong);
  s.local_of_global.index_put_({s.global_index}, torch::arange(T * n_local, torch::kLong));
  return s;
}

torch::Tensor Shard::select(const torch::Tensor& global_idx) const {
  if (!distributed()) return global_idx;
  const torch::Tensor local = local_of_global.index_select(0, global_idx);
  return local.masked_select(local >= 0);
}

torch::Tensor Shard::every_kth(int64_t k, int64_t* global_count) const {
  *global_count = (global_rows + k - 1) / k;
  if (!distributed()) return torch::arange(0, global_rows, k, torch::kLong);
  return torch::nonzero(global_index.remainder(k) == 0).reshape({-1});
}

torch::Tensor Shard::mean(const torch::Tensor& q, int64_t count) const {
  if (!distributed()) return q.mean();
  return q.sum() / static_cast<double>(count);
}

torch::Tensor Shard::once(const torch::Tensor& term) const {
  return distributed() ? term / static_cast<double>(comm->size()) : term;
}

double Shard::total(double x) const { return distributed() ? comm->sum(x) : x; }

torch::Tensor Shard::total(const torch::Tensor& t) const {
  return distributed() ? sum_over_ranks(*comm, t) : t;
}

void Shard::sum_gradients(const std::vector<torch::Tensor>& params) const {
  if (!distributed() || params.empty()) return;
  std::vector<torch::Tensor> grads;
  for (const auto& p : params) {
    if (!p.grad().defined()) p.mutable_grad() = torch::zeros_like(p);
    grads.push_back(p.grad().reshape({-1}));
  }
  const torch::Tensor flat = sum_over_ranks(*comm, torch::cat(grads));
  int64_t at = 0;
  for (const auto& p : params) {
    const int64_t n = p.numel();
    p.mutable_grad().copy_(flat.narrow(0, at, n).view_as(p));
    at += n;
  }
}

std::pair<double, double> Shard::moments(const torch::Tensor& q, int64_t count) const {
  const torch::Tensor qd = q.detach().to(torch::kFloat64);
  const torch::Tensor s = total(torch::stack({qd.sum(), (qd * qd).sum()}));
  const double n = static_cast<double>(count);
  const double m = s[0].item<double>() / n;
  const double var = n > 1 ? std::max(0.0, (s[1].item<double>() - n * m * m) / (n - 1)) : 0.0;
  return {m, var};
}

torch::Tensor Shard::standardize(const torch::Tensor& q, int64_t count) const {
  if (!distributed()) return (q - q.mean()) / (q.std() + 1e-8);
  const auto [m, var] = moments(q, count);
  return (q - m) / (std::sqrt(var) + 1e-8);
}

double Shard::variance(const torch::Tensor& q) const {
  if (!distributed()) return q.var().item<double>();
  return moments(q, global_rows).second;
}

torch::Tensor sum_over_ranks(dist::Communicator& comm, const torch::Tensor& t) {
  torch::Tensor c = t.detach().contiguous().clone();
  if (c.scalar_type() == torch::kFloat32)
    comm.allreduce_sum(span<float>(c.data_ptr<float>(), static_cast<std::size_t>(c.numel())));
  else if (c.scalar_type() == torch::kFloat64)
    comm.allreduce_sum(span<double>(c.data_ptr<double>(), static_cast<std::size_t>(c.numel())));
  else
    throw std::invalid_argument("sum_over_ranks: float32 or float64 tensors only");
  return c;
}

void broadcast_tensor(dist::Communicator& comm, torch::Tensor& t, int root) {
  if (t.scalar_type() != torch::kFloat32 || !t.is_contiguous())
    throw std::invalid_argument("broadcast_tensor: contiguous float32 tensors only");
  comm.broadcast(span<float>(t.data_ptr<float>(), static_cast<std::size_t>(t.numel())), root);
}

}  // namespace lwrl
