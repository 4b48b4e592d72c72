#pragma once
// The communicator of distributed training (docs/architecture.md; the pattern of OpenAI
// baselines' trpo_mpi / MpiAdam): every rank samples its share of the batch, and sums of
// gradients, Fisher-vector products and statistics make every rank take the same step.
// Two implementations: a single process (always built) and MPI_COMM_WORLD through the MPI C
// API (built when CMake finds MPI, LWRL_WITH_MPI). Torch-free: contiguous float / double
// buffers; core/torch/dist_tensor.hpp puts tensors on top.
#include <string>
#include <vector>

#include "core/span.hpp"

namespace lwrl::dist {

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool is_root() const { return rank() == 0; }
  bool distributed() const { return size() > 1; }

  // Element-wise sum over the ranks, in place. Every rank receives the same bits: the sum is
  // reduced on rank 0 in one fixed order and broadcast.
  virtual void allreduce_sum(span<float> x) = 0;
  virtual void allreduce_sum(span<double> x) = 0;
  // Rank `root`'s values on every rank.
  virtual void broadcast(span<float> x, int root = 0) = 0;
  virtual void broadcast(std::string& bytes, int root = 0) = 0;
  // One value from each rank, in rank order.
  virtual std::vector<double> allgather(double x) = 0;
  // Every rank's values concatenated in rank order (the counts may differ).
  virtual std::vector<double> allgatherv(span<const double> x) = 0;
  virtual void barrier() = 0;
  // Ends the whole job with `code` after printing `message` (MPI_Abort); a single process
  // exits. Never returns, so no rank is left waiting in a collective.
  [[noreturn]] virtual void abort(const std::string& message, int code) = 0;

  // Conveniences on the primitives above.
  double sum(double x);
  double max(double x);
  void allreduce_mean(span<float> x);
};

// The single-process communicator: rank 0 of 1, every collective is the identity.
Communicator& local();
// MPI_COMM_WORLD when this process was started by an MPI launcher (mpirun, mpiexec, srun)
// and lwrl was built with MPI; local() otherwise.
Communicator& world();
// True when the environment says an MPI launcher started this process.
bool launched_by_mpi();

// Initialises MPI for the lifetime of the object when launched by an MPI launcher (no-op
// otherwise); MPI calls come from the constructing thread only (MPI_THREAD_FUNNELED).
class Session {
 public:
  Session(int* argc, char*** argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

 private:
  bool initialised_ = false;
};

// Ends a failed run: under MPI with more than one rank, prints "lwrl: <message> (rank r)"
// and aborts every rank with `code`; otherwise prints "lwrl: <message>" and returns `code`.
int fail(const std::string& message, int code);

}  // namespace lwrl::dist
