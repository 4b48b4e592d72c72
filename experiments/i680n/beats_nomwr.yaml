# I-680 North (Contra Costa, 2013, general-purpose + HOV + auxiliary lanes): the most congested
# freeway corridor of the public BeATS corpus under NoRM, imported when the file loads (needs
# $LWRL_BEATS_DIR with its corpus/ folder). 220 cells (each link cut into cells of its own
# lanes), 25 metered on-ramps, 23 off-ramps; the HOV lanes are cells of their own beside the
# mainline, with SOVs barred from them from 14:55 as the file says (env.hov_lanes: merged puts
# them in the mainline cells). A decision every 32 s over 4 h from 12:00, the day simulated
# unmetered from 00:00 where the file's demand starts (as BeATS does).
# Any other imported corridor: --set env.scenario=beats:corpus/FILE.xml (or a path to a .xml).
# Conv1D encoder + one head shared by every ramp (the paper's NoMWR).
name: i680n_nomwr
seed: 0
env:
  type: freeway
  scenario: beats:corpus/ggomes__L0-planning__config__680N_+HOV+Aux_2013__680N_hov_aux_sr.xml
  regrid: per_link            # each link in cells of its own lanes (the day BeATS runs, docs/ctm.md)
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
  name: ppo_clip
  discount: 0.99
  gae_lambda: 0.95
  learning_rate: 0.0006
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
