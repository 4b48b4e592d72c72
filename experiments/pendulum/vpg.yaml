# Pendulum-v1 swing-up with TRPO: an algorithm check with a known scale of good returns.
name: pendulum_vpg
seed: 0
env:
  type: pendulum
policy:
  network: mlp
  hidden: [64, 64]
  activation: tanh
  init_log_std: 0.0
baseline:
  type: value_net
  hidden: [64, 64]
  learning_rate: 0.001
  epochs: 10
algo:
  name: vpg
  discount: 0.99
  gae_lambda: 0.97
train:
  iterations: 75
  batch_size: 4000
  num_envs: 4
  env_threads: 1
eval:
  episodes: 10
