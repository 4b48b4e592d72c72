#include "core/torch/threads.hpp"

#include <dlfcn.h>

#include "core/torch/torch_api.hpp"

namespace lwrl {

void set_torch_threads(int n) {
  torch::set_num_threads(n);
  // Looked up at run time: a LibTorch built with MKL (pip wheels) has no OpenBLAS.
  using SetThreads = void (*)(int);
  if (auto* f = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    f(n);
}

}  // namespace lwrl
