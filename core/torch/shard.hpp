#pragma once
// A rank's share of an iteration's batch (docs/architecture.md, distributed). The global batch is
// time-major, row t N + j for env slot j of N; rank r steps the slots [r n, (r + 1) n) with
// n = N / ranks and holds them as local rows t n + i. A mean over global rows is computed as
// sum(rows held here) / (global count) on each rank and summed over the ranks, value and
// gradient alike, so N ranks with B / N rows each take the step of one process with all B rows
// (up to float rounding). In a single process every operation is the plain torch one.
#include "core/torch/torch_api.hpp"

#include <utility>
#include <vector>

#include "core/dist/communicator.hpp"

namespace lwrl {

struct Shard {
  dist::Communicator* comm = &dist::local();
  int64_t global_rows = 0;
  torch::Tensor global_index;     // [local rows] int64: the global row of each local row
  torch::Tensor local_of_global;  // [global rows] int64: the local row, or -1 (another rank's)

  // All `rows` in this process.
  static Shard whole(int64_t rows);
  // T steps of env slots [offset, offset + n_local) out of n_total.
  static Shard of_batch(dist::Communicator& comm, int64_t T, int64_t n_local, int64_t n_total,
                        int64_t offset);
  bool distributed() const { return comm->distributed(); }

  // The local rows among the global rows `global_idx` (int64), in the order of global_idx.
  torch::Tensor select(const torch::Tensor& global_idx) const;
  // The local rows whose global row is a multiple of k (every k-th sample of the batch), and
  // how many global rows that is.
  torch::Tensor every_kth(int64_t k, int64_t* global_count) const;

  // Mean of q over `count` global rows, q holding this rank's rows: q.mean() in one process,
  // q.sum() / count per rank (to be summed over the ranks, gradient included).
  torch::Tensor mean(const torch::Tensor& q, int64_t count) const;
  torch::Tensor mean(const torch::Tensor& q) const { return mean(q, global_rows); }
  // A term that every rank computes in full (the MWR regulariser): divided by the number of
  // ranks, so that the summed value and gradient count it once.
  torch::Tensor once(const torch::Tensor& term) const;
  // Sums over the ranks (the identity in one process).
  double total(double x) const;
  torch::Tensor total(const torch::Tensor& t) const;
  void sum_gradients(const std::vector<torch::Tensor>& params) const;
  // Mean and unbiased variance of q over `count` global rows (from the sums of q and q^2 in
  // double precision).
  std::pair<double, double> moments(const torch::Tensor& q, int64_t count) const;
  // (q - mean) / (std + 1e-8) with the mean and unbiased std over `count` global rows.
  torch::Tensor standardize(const torch::Tensor& q, int64_t count) const;
  // Unbiased variance of q over all global rows.
  double variance(const torch::Tensor& q) const;
};

// Sum of a float32 / float64 tensor over the ranks (a new contiguous tensor, same bits on
// every rank); rank `root`'s tensor on every rank, in place.
torch::Tensor sum_over_ranks(dist::Communicator& comm, const torch::Tensor& t);
void broadcast_tensor(dist::Communicator& comm, torch::Tensor& t, int root = 0);

}  // namespace lwrl
