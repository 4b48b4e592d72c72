# TRPO variant of nomwr.yaml: the same corridor, policy and budget, the update of the paper.
# I-210 East ramp metering (paper, "Optimal ramp metering control"): 167 cells x 3 features,
# 29 metered on-ramps, a decision every 32 s over 4 h from 12:00 after a 30 min warm-up;
# reward = vehicles leaving the network minus the vehicle-hours spent (the paper: outflow only). Conv1D encoder + per-ramp last layer as MWR, but with
# one head shared by every ramp (the paper's NoMWR: plain parameter sharing).
name: i210e_trpo_nomwr
seed: 0
env:
  type: freeway
  scenario: i210e
  reward: outflow_minus_vht   # vehicles out minus vehicle-hours spent, per 32 s
  demand_noise: 0.0           # train on the deterministic day ...
policy:
  network: conv
  channels: [16, 16, 8]
  kernels: [5, 5, 5]
  heads: shared
  init_mean: 1.0        # start from the maximum rate (no metering)
  init_log_std: -1.0
baseline:
  type: value_net
  hidden: [64, 64]
  epochs: 10
algo:
  name: trpo            # the paper's algorithm
  discount: 0.99
  gae_lambda: 0.95
  # The bound is on the KL of the joint action of the 29 ramps, which is a sum over the ramps:
  # 0.29 allows 0.01 per ramp (rllab's step for one action), as PPO's per-ramp ratio does.
  step_size: 0.29
  cg_iters: 10
  cg_damping: 0.1
  fvp_subsample: 10     # Fisher-vector products on every 10th row (rllab's subsample_factor 0.1)
train:
  iterations: 100
  batch_size: 3600      # 8 episodes of 450 decisions
  num_envs: 8
  env_threads: 1         # per rank
  ranks: auto           # one rank thread per core (in one process; under mpirun its ranks)
eval:
  episodes: 5
  controllers: [norm, alinea]
  env_set: [demand_noise=0.02]  # ... evaluate over noisy days
