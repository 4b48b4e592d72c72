#include "core/dist/communicator.hpp"

#include <cstdlib>
#include <iostream>

namespace lwrl::dist {

double Communicator::sum(double x) {
  allreduce_sum(span<double>(&x, 1));
  return x;
}

double Communicator::max(double x) {
  double m = x;
  for (double v : allgather(x)) m = v > m ? v : m;
  return m;
}

void Communicator::allreduce_mean(span<float> x) {
  allreduce_sum(x);
  const float n = static_cast<float>(size());
  for (float& v : x) v /= n;
}

namespace {
class LocalCommunicator final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void allreduce_sum(span<float>) override {}
  void allreduce_sum(span<double>) override {}
  void broadcast(span<float>, int) override {}
  void broadcast(std::string&, int) override {}
  std::vector<double> allgather(double x) override { return {x}; }
  std::vector<double> allgatherv(span<const double> x) override { return {x.begin(), x.end()}; }
  void barrier() override {}
  [[noreturn]] void abort(const std::string& message, int code) override {
    std::cerr << "lwrl: " << message << "\n" << std::flush;
    std::exit(code);
  }
};
}  // namespace

Communicator& local() {
  static LocalCommunicator c;
  return c;
}

bool launched_by_mpi() {
  // Open MPI's mpirun, MPICH/Hydra and Intel MPI (PMI), PMIx launchers (srun --mpi=pmix).
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

int fail(const std::string& message, int code) {
  Communicator& w = world();
  if (w.distributed())
    w.abort(message + " (rank " + std::to_string(w.rank()) + " of " + std::to_string(w.size()) +
                ")",
            code);
  std::cerr << "lwrl: " << message << "\n";
  return code;
}

}  // namespace lwrl::dist
