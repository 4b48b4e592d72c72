# Bay Bridge outflow tracking with accidents (paper, "Highway outflow control"): the policy sees
# only the time (MLP 2x32) and meters the inflow at the toll plaza so that the downstream
# density follows a prescribed profile z(t); reward -(rho(t, L) - z(t))^2.
name: bay_bridge_ppo_clip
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
  name: ppo_clip
train:
  iterations: 100
  batch_size: 4800
  num_envs: 4
  env_threads: 2
eval:
  episodes: 10
