#pragma once
// A conv policy trained on one corridor, placed on another (docs/algorithms.md, "Transfer"):
// the Conv1D encoder is length-free (same padding), so its weights run on any number of cells;
// the heads go to the target's controlled cells. A shared head (NoMWR) applies to every ramp as
// it is; MWR's reference head (W_0, b_0), which the penalty ties to every trained W_j, becomes
// the head of every target ramp, since no trained W_j belongs to a ramp of another corridor.
// The state-independent log-std of every target ramp is the mean of the source's. The
// observation statistics are per cell, so the caller supplies the target corridor's own.
#include "agents/policies/gaussian_policy.hpp"
#include "core/running_mean_std.hpp"

namespace lwrl {

// True when a policy for `a` runs unchanged on `b`: the same observation shape, controlled
// cells and action box.
bool same_layout(const EnvSpec& a, const EnvSpec& b);

// The source's policy for the `target` spec, with `target_obs_stats` (target.obs_size() values).
// InputError for an MLP policy (its input size is the source corridor's), independent heads
// (no head for a new ramp), or a different number of observation features per cell.
GaussianPolicy transfer_policy(GaussianPolicy& source, const EnvSpec& target,
                               const RunningMeanStd& target_obs_stats);
// The same with another head sharing for the target (`cfg`: the source's network otherwise):
// a shared head or MWR's reference starts every target head, and MWR's W_0 (fine-tuning a
// generalist with MWR). With obs_norm: feature the statistics are the source's per feature.
GaussianPolicy transfer_policy(GaussianPolicy& source, const EnvSpec& target,
                               const RunningMeanStd& target_obs_stats, const PolicyConfig& cfg);

}  // namespace lwrl
