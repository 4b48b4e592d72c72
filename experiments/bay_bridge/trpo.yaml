# Bay Bridge outflow tracking with accidents (paper, "Highway outflow control"): the policy sees
# only the time (MLP 2x32) and meters the inflow at the toll plaza so that the downstream
# density follows a prescribed profile z(t); reward -(rho(t, L) - z(t))^2.
name: bay_bridge_trpo
seed: 0
env:
  type: bay_bridge
  accidents:
    enabled: true
policy:
  network: mlp
  hidden: [32, 32]
  activation: tanh
baseline:
  type: linear
algo:
  name: trpo
  step_size: 0.01
  # rllab damps the Fisher matrix by 1e-5; in float32 that leaves it so ill-conditioned that
  # CG steps follow rounding (2 of 3 seeds ended below the initial policy). 0.1 (Spinning Up,
  # OpenAI Baselines) makes the steps reproducible and the training stable: README, Bay Bridge.
  cg_damping: 0.1
train:
  iterations: 100
  batch_size: 4800
  num_envs: 4
  env_threads: 2
eval:
  episodes: 10
