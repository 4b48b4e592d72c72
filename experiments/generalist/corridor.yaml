# One corridor as a plain freeway env, to evaluate a generalist on it zero-shot:
#   lwrl compare experiments/generalist/corridor.yaml --set env.scenario=FILE.xml \
#     --run G=models/generalist
# The comparisons' setting of the I-210 experiments: a decision every 32 s over 4 h from 12:00,
# 5 noisy days (demand noise 0.02), NoRM and ALINEA beside it.
name: corridor
seed: 0
env:
  type: freeway
  scenario: i210e
  reward: outflow_minus_vht
  demand_noise: 0.02
eval:
  episodes: 5
  controllers: [norm, alinea]
