// The MPI communicator on MPI_COMM_WORLD (MPI C API; OMPI_SKIP_MPICXX keeps Open MPI's
// deprecated C++ bindings out), with world() and Session for an MPI build.
#define OMPI_SKIP_MPICXX 1
#include <mpi.h>

#include <climits>
#include <iostream>
#include <stdexcept>

#include "core/dist/communicator.hpp"

namespace lwrl::dist {

namespace {

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

int count_of(std::size_t n) {
  if (n > static_cast<std::size_t>(INT_MAX))
    throw std::runtime_error("MPI: a message of more than 2^31 elements");
  return static_cast<int>(n);
}

class MpiCommunicator final : public Communicator {
 public:
  MpiCommunicator() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  void allreduce_sum(span<float> x) override { reduce_bcast(x.data(), x.size(), MPI_FLOAT); }
  void allreduce_sum(span<double> x) override { reduce_bcast(x.data(), x.size(), MPI_DOUBLE); }

  void broadcast(span<float> x, int root) override {
    check(MPI_Bcast(x.data(), count_of(x.size()), MPI_FLOAT, root, MPI_COMM_WORLD), "MPI_Bcast");
  }
  void broadcast(std::string& bytes, int root) override {
    unsigned long long n = bytes.size();
    check(MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, root, MPI_COMM_WORLD), "MPI_Bcast");
    bytes.resize(static_cast<std::size_t>(n));
    check(MPI_Bcast(bytes.data(), count_of(bytes.size()), MPI_CHAR, root, MPI_COMM_WORLD),
          "MPI_Bcast");
  }
  std::vector<double> allgather(double x) override {
    std::vector<double> out(static_cast<std::size_t>(size_));
    check(MPI_Allgather(&x, 1, MPI_DOUBLE, out.data(), 1, MPI_DOUBLE, MPI_COMM_WORLD),
          "MPI_Allgather");
    return out;
  }
  std::vector<double> allgatherv(span<const double> x) override {
    const int n = count_of(x.size());
    std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(counts.size());
    check(MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD),
          "MPI_Allgather");
    std::size_t total = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
      offsets[r] = count_of(total);
      total += static_cast<std::size_t>(counts[r]);
    }
    std::vector<double> out(total);
    check(MPI_Allgatherv(x.data(), n, MPI_DOUBLE, out.data(), counts.data(), offsets.data(),
                         MPI_DOUBLE, MPI_COMM_WORLD),
          "MPI_Allgatherv");
    return out;
  }
  void barrier() override { check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier"); }
  [[noreturn]] void abort(const std::string& message, int code) override {
    std::cerr << "lwrl: " << message << "\n" << std::flush;
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);  // MPI_Abort does not return; this keeps [[noreturn]] honest
  }

 private:
  // MPI_Allreduce may combine in a different order on different ranks; reducing on rank 0
  // and broadcasting gives every rank the same bits, so parameters never drift apart.
  template <class T>
  void reduce_bcast(T* data, std::size_t n, MPI_Datatype type) {
    const int c = count_of(n);
    if (rank_ == 0)
      check(MPI_Reduce(MPI_IN_PLACE, data, c, type, MPI_SUM, 0, MPI_COMM_WORLD), "MPI_Reduce");
    else
      check(MPI_Reduce(data, nullptr, c, type, MPI_SUM, 0, MPI_COMM_WORLD), "MPI_Reduce");
    check(MPI_Bcast(data, c, type, 0, MPI_COMM_WORLD), "MPI_Bcast");
  }

  int rank_ = 0, size_ = 1;
};

bool mpi_running() {
  int init = 0, fin = 0;
  MPI_Initialized(&init);
  MPI_Finalized(&fin);
  return init && !fin;
}

}  // namespace

Communicator& world() {
  if (!mpi_running()) return local();
  static MpiCommunicator c;
  return c;
}

Session::Session(int* argc, char*** argv) {
  if (!launched_by_mpi() || mpi_running()) return;
  int provided = 0;
  check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  initialised_ = true;
}

Session::~Session() {
  if (initialised_ && mpi_running()) MPI_Finalize();
}

}  // namespace lwrl::dist
