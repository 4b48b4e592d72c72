#include "core/episode.hpp"

#include <fstream>
#include <stdexcept>

#include "core/checkpoint.hpp"
#include "core/csv.hpp"

namespace lwrl {

EpisodeResult run_episode(Env& env, Controller& controller, uint64_t seed, bool record) {
  const EnvSpec& spec = env.spec();
  std::vector<float> obs(spec.obs_size()), action(spec.act_size());
  EpisodeResult r;
  env.reset(seed, obs);
  controller.reset(env);
  for (;;) {
    controller.act(env, obs, action);
    const StepResult s = env.step(action, obs);
    r.total_return += s.reward;
    ++r.length;
    if (record) {
      r.time_s.push_back(r.length * spec.decision_dt_s);
      r.rewards.push_back(s.reward);
      const auto d = env.densities();
      r.densities.emplace_back(d.begin(), d.end());
      r.trace.push_back(env.metrics());
      r.actions.push_back(action);
    }
    if (s.done()) break;
  }
  r.metrics = env.metrics();
  return r;
}

void write_time_space_csv(const EpisodeResult& r, const std::string& path) {
  std::string out = "time_s";
  const std::size_t cells = r.densities.empty() ? 0 : r.densities.front().size();
  for (std::size_t c = 0; c < cells; ++c) out += ",cell_" + std::to_string(c);
  out += "\n";
  for (std::size_t k = 0; k < r.densities.size(); ++k) {
    out += format_number(r.time_s[k]);
    for (double d : r.densities[k]) out += "," + format_number(d);
    out += "\n";
  }
  atomic_write(path, out);
}

void write_trace_csv(const EpisodeResult& r, const std::string& path) {
  std::string out =
      "time_s,reward,VHT,VHT_mainline,VHT_queue,VMT,AvgSpeed,Delay,Vehicles,QueueVehicles,"
      "Outflow";
  const std::size_t acts = r.actions.empty() ? 0 : r.actions.front().size();
  for (std::size_t j = 0; j < acts; ++j) out += ",action_" + std::to_string(j);
  out += "\n";
  for (std::size_t k = 0; k < r.trace.size(); ++k) {
    const TrafficMetrics& m = r.trace[k];
    const double row[] = {r.time_s[k], r.rewards[k], m.vht(), m.vht_mainline, m.vht_queue,
                          m.vmt, m.avg_speed_mph(), m.delay, m.vehicles_mainline,
                          m.vehicles_queue, m.vehicles_out};
    for (std::size_t i = 0; i < sizeof row / sizeof row[0]; ++i)
      out += (i ? "," : "") + format_number(row[i]);
    for (float a : r.actions[k]) out += "," + format_number(a);
    out += "\n";
  }
  atomic_write(path, out);
}

}  // namespace lwrl
