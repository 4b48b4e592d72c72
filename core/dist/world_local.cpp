// world() and Session when lwrl is built without MPI: a single process.
#include "core/dist/communicator.hpp"

namespace lwrl::dist {

Communicator& world() { return local(); }
Session::Session(int*, char***) {}
Session::~Session() = default;

}  // namespace lwrl::dist
