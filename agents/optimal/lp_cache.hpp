#pragma once
// Solved linear programs kept on disk, so that every comparison table of the same scenario
// does not solve the same metering LP again. A program identical to one solved before (every
// bound, cost and matrix entry bit for bit, the method and the start basis) gets the stored
// solution and its basis back.
// Folder: $LWRL_CACHE_DIR, else $XDG_CACHE_HOME/lwrl, else $HOME/.cache/lwrl (the files are
// <folder>/lp/<hash>.bin); LWRL_CACHE_DIR=off turns the cache off. A stored file that does not
// read back whole (truncated, foreign, another program's) is ignored with a warning and the
// program solved again; a folder that cannot be written only costs the reuse.
#include <cstdint>
#include <string>

#include "agents/optimal/linear_program.hpp"

namespace lwrl {

// The folder, or "" when the cache is off.
std::string lp_cache_dir();
// 64-bit FNV-1a hash of the whole program, the method and the start basis.
uint64_t lp_hash(const LinearProgram& lp, const LpSolveOptions& options);
// solve_lp_isolated (a child process), through the cache; LpSolution::cached says whether the
// solution was reused.
LpSolution solve_lp_cached(const LinearProgram& lp, const std::string& what,
                           const LpSolveOptions& options = {});

}  // namespace lwrl
