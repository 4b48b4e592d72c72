# Interior-domain painter (paper, "Inner domain control"): on-ramps every 3 cells reproduce a
# target density image rho*(t, x) inside the domain; reward -||rho(t,.) - rho*(t,.)||^2;
# MLP 3x64 on densities and time. TRPO converges, TNPG fails (paper).
name: painter_tnpg
seed: 0
env:
  type: painter
  target_pattern: pulse
policy:
  network: mlp
  hidden: [64, 64, 64]
  activation: tanh
baseline:
  type: linear
algo:
  name: tnpg
  step_size: 0.01
train:
  iterations: 100
  batch_size: 4000
  num_envs: 4
  env_threads: 2
eval:
  episodes: 5
