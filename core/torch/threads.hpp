#pragma once
// The intra-op thread count of the calling thread's LibTorch work. LibTorch's OpenMP count is
// per thread, so every rank thread sets its own; an OpenBLAS that LibTorch links (Debian's
// libtorch does) keeps one process-wide pool, set here too so that ranks running side by side
// do not each start a pool of all the cores.
namespace lwrl {

void set_torch_threads(int n);

}  // namespace lwrl
