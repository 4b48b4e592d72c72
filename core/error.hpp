#pragma once
// Error kinds that map to the lwrl command's exit codes: InputError -> 2 (bad input: a file,
// key or value the user can fix), everything else -> 1 (runtime failure).
#include <stdexcept>
#include <string>

namespace lwrl {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lwrl
