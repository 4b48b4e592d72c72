name: generalist
seed: 0
env:
  type: corridors
  start_s: 43200
  duration_s: 14400
  decision_dt_s: 32
  reward: outflow_minus_vht
  vht_weight: 1
  demand_noise: 0.02
  exclude:
    []
  corridors:
    - scenario: i210e
      scenario_base_dir: .
      mainline_start: ""
      mainline_end: ""
      hov_lanes: lane_group
      regrid: uniform
      cell_length_m: 200
      start_s: 43200
      duration_s: 14400
      decision_dt_s: 32
      reward: outflow_minus_vht
      reward_scale: 284.90697022748196
      vht_weight: 1
      demand_noise: 0.02
    - scenario: beats:corpus/ggomes__L0-planning__config__680N_+HOV+Aux_2013__680N_hov_aux_sr.xml
      scenario_base_dir: .
      mainline_start: ""
      mainline_end: ""
      hov_lanes: lane_group
      regrid: uniform
      cell_length_m: 200
      start_s: 43200
      duration_s: 14400
      decision_dt_s: 32
      reward: outflow_minus_vht
      reward_scale: 215.2575925925926
      vht_weight: 1
      demand_noise: 0.02
    - scenario: beats:corpus/felixmeziere__autoCalibrationProject__config__210E_joined_frmode.xml
      scenario_base_dir: .
      mainline_start: ""
      mainline_end: ""
      hov_lanes: lane_group
      regrid: uniform
      cell_length_m: 200
      start_s: 43200
      duration_s: 14400
      decision_dt_s: 32
      reward: outflow_minus_vht
      reward_scale: 260.53066666666655
      vht_weight: 1
      demand_noise: 0.02
    - scenario: beats:corpus/ggomes__lp-ramp-metering__data__config__15S_vx13_d_adjointrm.xml
      scenario_base_dir: .
      mainline_start: ""
      mainline_end: ""
      hov_lanes: lane_group
      regrid: uniform
      cell_length_m: 200
      start_s: 18000
      duration_s: 14400
      decision_dt_s: 32
      reward: outflow_minus_vht
      reward_scale: 116.78206666666662
      vht_weight: 1
      demand_noise: 0.02
    - scenario: beats:corpus/relteq__simx__public__examples__680S_101115_HOV_20percent.xml
      scenario_base_dir: .
      mainline_start: ""
      mainline_end: ""
      hov_lanes: lane_group
      regrid: uniform
      cell_length_m: 200
      start_s: 43200
      duration_s: 14400
      decision_dt_s: 32
      reward: outflow_minus_vht
      reward_scale: 67.511354083798921
      vht_weight: 1
      demand_noise: 0.02
    - scenario: beats:corpus/relteq__beats__data__config___scenario_2009_02_12.xml
      scenario_base_dir: .
      mainline_start: ""
      mainline_end: ""
      hov_lanes: lane_group
      regrid: uniform
      cell_length_m: 200
      start_s: 43200
      duration_s: 14400
      decision_dt_s: 32
      reward: outflow_minus_vht
      reward_scale: 158.56778398148137
      vht_weight: 1
      demand_noise: 0.02
    - scenario: beats:corpus/relteq__beats__util__verification__conf__I80_sirius.xml
      scenario_base_dir: .
      mainline_start: ""
      mainline_end: ""
      hov_lanes: lane_group
      regrid: uniform
      cell_length_m: 200
      start_s: 43200
      duration_s: 14400
      decision_dt_s: 32
      reward: outflow_minus_vht
      reward_scale: 184.95394573148181
      vht_weight: 1
      demand_noise: 0.02
  generated:
    count: 16
    first_seed: 1000
  demand_scale:
    - 0.80000000000000004
    - 1.1499999999999999
  control: residual
  residual_vph: 900
  gate: true
  floor_at_expert: true
  pad_cells: 0
policy:
  network: conv
  hidden:
    - 32
    - 32
  activation: tanh
  channels:
    - 16
    - 16
    - 8
  kernels:
    - 5
    - 5
    - 5
  heads: shared
  mwr_alpha: 1
  init_log_std: -1.5
  min_log_std: -5
  per_ramp_log_std: true
  normalize_obs: true
  obs_norm: feature
  last_layer_scale: 0.01
  init_mean: 0
  squash: clip
  bounded_mean: false
baseline:
  type: value_net
  ridge: 1.0000000000000001e-05
  network: mlp
  hidden:
    - 64
    - 64
  channels:
    - 16
    - 16
    - 8
  kernels:
    - 5
    - 5
    - 5
  activation: tanh
  learning_rate: 0.001
  epochs: 10
  minibatch_size: 256
  seed: 0
algo:
  name: ppo_clip
  discount: 0.98999999999999999
  gae_lambda: 0.94999999999999996
  center_advantages: true
  entropy_coef: 0
  mean_bound_coef: 0
  mean_bound: 1
  learning_rate: 0.00029999999999999997
  epochs: 5
  minibatches: 16
  clip_range: 0.20000000000000001
  max_grad_norm: 0.5
  target_kl: 0.02
  normalize_minibatch_advantages: true
  ratio: per_action
train:
  iterations: 100
  batch_size: 3600
  num_envs: 8
  env_threads: 1
  torch_threads: 1
  ranks: 1
  init: ""
  checkpoint_every: 1
  eval_every: 5
  snapshot_every: 0
  log_timings: true
eval:
  episodes: 2
  seed: 1000000
  controllers:
    []
  env_set:
    []
