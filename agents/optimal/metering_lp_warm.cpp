// A warm start of the metering LP from an earlier one's basis, shifted in time
// (MeteringLpOptions::warm_start): MPC re-plans every few minutes over a horizon of the same
// length, so the LP at t + S has the structure of the LP at t, S later. Step k's columns and
// rows (and the state at k) start as those of step k + S of the earlier LP; the last S steps,
// which it does not have, start as its last step. The result need not be a basis (the count
// of basic variables may be off); CLP's dual simplex repairs it with slacks.
#include <algorithm>
#include <unordered_map>

#include "agents/optimal/metering_lp_detail.hpp"

namespace lwrl::metering_lp {
namespace {

constexpr unsigned char kBasic = 1, kAtLowerBound = 3;  // CLP's status codes

int64_t block_of(int64_t key) { return key >> 32; }
int64_t with_block(int64_t key, int64_t block) { return (block << 32) | (key & 0xffffffffLL); }

// The statuses of `keys` read off (old_keys, old_status) shifted by `shift` blocks of each
// parity (a block pair per LP step: the state, then the flows), or `fallback` where none.
void shift_into(const std::vector<int64_t>& old_keys, const unsigned char* old_status,
                const std::vector<int64_t>& keys, int shift, unsigned char fallback,
                unsigned char* out) {
  std::unordered_map<int64_t, unsigned char> at;
  at.reserve(old_keys.size());
  int64_t last[2] = {-1, -1};  // the last block of each parity
  for (std::size_t i = 0; i < old_keys.size(); ++i) {
    at.emplace(old_keys[i], old_status[i]);
    const int64_t b = block_of(old_keys[i]);
    last[b & 1] = std::max(last[b & 1], b);
  }
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const int64_t b = block_of(keys[i]);
    const int64_t from = std::min(b + 2 * static_cast<int64_t>(shift), last[b & 1]);
    const auto it = at.find(with_block(keys[i], from));
    out[i] = it != at.end() ? it->second : fallback;
  }
}

}  // namespace

std::vector<unsigned char> shifted_basis(const MeteringBasis& prev, const LinearProgram& lp,
                                         int shift) {
  const std::size_t C = lp.num_cols(), R = lp.num_rows();
  if (prev.status.size() != prev.col_key.size() + prev.row_key.size() || prev.status.empty() ||
      lp.col_key.size() != C || lp.row_key.size() != R || shift < 0)
    return {};
  std::vector<unsigned char> out(C + R);
  shift_into(prev.col_key, prev.status.data(), lp.col_key, shift, kAtLowerBound, out.data());
  // A fixed column (the state at the first step) is never worth a place in the basis.
  for (std::size_t i = 0; i < C; ++i)
    if (lp.col_lo[i] == lp.col_hi[i]) out[i] = kAtLowerBound;
  shift_into(prev.row_key, prev.status.data() + prev.col_key.size(), lp.row_key, shift, kBasic,
             out.data() + C);
  return out;
}

}  // namespace lwrl::metering_lp
