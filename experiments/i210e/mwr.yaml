# I-210 East ramp metering (paper, "Optimal ramp metering control"): 167 cells x 3 features,
# 29 metered on-ramps, a decision every 32 s over 4 h from 12:00 after a 30 min warm-up;
# reward = vehicles leaving the network minus the vehicle-hours spent (the paper: outflow only). Conv1D encoder + per-ramp heads trained with Mutual
# Weight Regularization (W_j per ramp, reference W_0, penalty alpha/2 sum ||W_j - W_0||^2).
name: i210e_mwr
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
  heads: mwr
  mwr_alpha: 1.0
  init_mean: 0.5        # start inside the rate box (3/4 of the way up): see README, "Robust over seeds"
  init_log_std: -1.0
baseline:
  type: value_net
  hidden: [64, 64]
  epochs: 10
algo:
  name: ppo_clip        # (TRPO's line search accepted only tiny steps on this task: see README)
  discount: 0.99
  gae_lambda: 0.95
  learning_rate: 0.0012  # twice nomwr.yaml's: every seed below ALINEA within 60 iterations (README)
  epochs: 10
  minibatches: 32
  clip_range: 0.2
  ratio: per_action    # one clipped ratio per ramp (multi-agent PPO): no plateau, see docs/algorithms.md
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
