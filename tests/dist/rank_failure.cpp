// A job whose last rank throws while the others wait in a collective, handled as the lwrl
// command handles failures (dist::fail): the whole job must end, with the message, at once.
#include <stdexcept>
#include <string>
#include <vector>

#include "core/dist/communicator.hpp"

int main(int argc, char** argv) {
  lwrl::dist::Session mpi(&argc, &argv);
  lwrl::dist::Communicator& w = lwrl::dist::world();
  try {
    if (w.rank() == w.size() - 1) throw std::runtime_error("injected failure on the last rank");
    std::vector<float> x(16, 1.f);
    w.allreduce_sum(lwrl::span<float>(x));  // never completes: the last rank is gone
    w.barrier();
    return 0;
  } catch (const std::exception& e) {
    return lwrl::dist::fail(std::string("failed: ") + e.what(), 3);
  }
}
