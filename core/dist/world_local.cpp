// world() and Session when lwrl is built without MPI: a single process.
#include "core/dist/communicator.hpp"

namespace lwrl::dist {

bool mpi_available() { return false; }
Communicator& world() { return local(); }
Session::Session(int*, char***) {}
Session::~Session() = default;

}  // namespace lwrl::dist
