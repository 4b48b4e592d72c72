# Fine-tuning the shipped generalist on one corridor (docs/generalist.md):
#   tools/run.sh experiments/generalist/fine_tune.yaml --set 'env.corridors=[{scenario: FILE.xml}]'
# The corridor is a set of one (the generalist's observation and residual control on ALINEA);
# every ramp gets its own head, started from the generalist's shared head and tied to it by
# Mutual Weight Regularization (paper, "Mutual Weight Regularization"). As the per-corridor
# recipes, it trains on the corridor's deterministic day and takes ten epochs of PPO a batch;
# the gate is off, so that the policy may also meter a ramp that ALINEA leaves open (ahead of
# congestion downstream). Evaluate on the plain corridor's noisy days:
#   lwrl compare experiments/generalist/corridor.yaml --set env.scenario=FILE.xml
#     --run G=models/generalist --run FT=runs/generalist_fine_tune/0
# On a heavily congested corridor, exploration noise correlated in time gains more
# (--set algo.noise_correlation=0.95; docs/generalist.md, section 5): ALINEA integrates the ramp
# flow, in which independent deviations largely cancel.
name: generalist_fine_tune
seed: 0
env:
  type: corridors
  corridors: [{scenario: i210e}]
  demand_noise: 0.0           # the deterministic day
  reward: outflow_minus_vht
  control: residual
  residual_vph: 900           # u = +-1: ALINEA's rate +- 900 veh/h
  gate: false                 # every metered ramp is the policy's, also where ALINEA is open
policy:
  network: conv
  channels: [16, 16, 8]
  kernels: [5, 5, 5]
  heads: mwr
  mwr_alpha: 1.0
  per_ramp_log_std: true
  obs_norm: feature
  init_log_std: -1.5
baseline:
  type: value_net
  hidden: [64, 64]
  epochs: 10
algo:
  name: ppo_clip
  discount: 0.99
  gae_lambda: 0.95
  learning_rate: 0.0012       # as experiments/i210e/mwr.yaml
  epochs: 10
  minibatches: 32
  clip_range: 0.2
  ratio: per_action
train:
  init: ../../models/generalist   # from this file's folder
  iterations: 55              # 4 min 28 s on I-680 N, the largest corpus corridor, on 2 cores
  batch_size: 3600
  num_envs: 8
  env_threads: 1
  ranks: auto
eval:
  episodes: 5
