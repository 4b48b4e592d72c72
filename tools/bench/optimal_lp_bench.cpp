// optimal_lp_bench [SCENARIO] [--lp-dt S] [--method dual|primal|barrier] [--start-h H] [--hours H]
// [--penalty P] [--margin M] [--no-drop] [--fixed-splits] [--log] [--check-norm]: solves the optimal
// metering LP of the freeway env on SCENARIO (default i210e: 12:00-16:00 after the 30 min
// warm-up, decisions of 32 s, noise-free day), prints its size and times, then replays the plan
// on the CTM and compares the VHT with the LP's and with NoRM, ALINEA and a fixed rate.
// --no-drop and --fixed-splits simulate the LP's own CTM: no capacity drop, and unknown split
// ratios at their free-flow values with on-ramp exits joined to the mainline (as the LP plans).
// --check-norm: NoRM's trajectory put into the LP's rows, the rows it breaks listed
// (metering_lp_check.hpp: where an LP above NoRM over-restricts).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "agents/controllers/controllers.hpp"
#include "agents/optimal/optimal_controller.hpp"
#include "core/episode.hpp"
#include "core/error.hpp"
#include "envs/freeway/freeway.hpp"
#include "envs/scenario/builtin.hpp"
#include "envs/scenario/free_flow_splits.hpp"
#include "envs/scenario/merged_lanes.hpp"
#include "agents/optimal/metering_lp_check.hpp"

using namespace lwrl;

int main(int argc, char** argv) {
  try {
    FreewayConfig fc;
    fc.demand_noise = 0;
    MeteringLpOptions lo;
    bool no_drop = false;       // the scenario without its capacity drop (the LP's CTM)
    bool fixed_splits = false;  // the scenario with the LP's split ratios (free_flow_splits.hpp)
    bool check_norm = false;    // NoRM's trajectory against the LP's rows
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--lp-dt" && i + 1 < argc) lo.lp_dt_s = std::atof(argv[++i]);
      else if (a == "--method" && i + 1 < argc) lo.solver.method = argv[++i];
      else if (a == "--log") lo.solver.log_level = 1;
      else if (a == "--no-drop") no_drop = true;
      else if (a == "--fixed-splits") fixed_splits = true;
      else if (a == "--check-norm") check_norm = true;
      else if (a == "--start-h" && i + 1 < argc) fc.start_s = 3600 * std::atof(argv[++i]);
      else if (a == "--hours" && i + 1 < argc) fc.duration_s = 3600 * std::atof(argv[++i]);
      else if (a == "--penalty" && i + 1 < argc) lo.congestion_penalty = std::atof(argv[++i]);
      else if (a == "--margin" && i + 1 < argc) lo.capacity_margin = std::atof(argv[++i]);
      else if (!a.empty() && a[0] != '-') fc.scenario = a;
      else throw InputError("usage: optimal_lp_bench [SCENARIO] [--lp-dt S] [--method M] [--start-h H] [--hours H] [--penalty P] [--margin M] [--no-drop] [--fixed-splits] [--log] [--check-norm]");
    }
    Scenario scenario = resolve_scenario(fc.scenario, fc.scenario_base_dir);
    if (fixed_splits) scenario = with_free_flow_splits(scenario);
    if (no_drop)
      for (Cell& c : scenario.cells) c.capacity_drop = 0;
    auto env = std::make_unique<Freeway>(fc, scenario);
    if (check_norm) {
      const MeteringProblem p = metering_problem(*env);
      const Scenario s = with_free_flow_splits(with_hov_merged(p.scenario));
      metering_lp::validate(p, lo, s);
      std::vector<float> obs(env->spec().obs_size());
      env->reset(0, obs);
      const auto broken = unmetered_violations(p, metering_lp::build(p, lo, s), env->ctm());
      std::printf("NoRM's trajectory against the LP's rows: %zu kinds of rows broken\n",
                  broken.size());
      for (std::size_t i = 0; i < broken.size() && i < 25; ++i)
        std::printf("  %-48s %5d steps, by %.2f veh in all, at most %.2f (step %d)\n",
                    broken[i].kind.c_str(), broken[i].steps, broken[i].total_veh,
                    broken[i].max_veh, broken[i].step);
      return 0;
    }
    OptimalController optimal(*env, lo);
    const MeteringPlan& p = optimal.plan();
    std::printf("scenario %s: %zu cells, %zu metered ramps, %d decisions\n",
                env->scenario().name.c_str(), env->scenario().cells.size(),
                env->metered_ramps().size(), env->spec().horizon);
    std::printf("LP: dt %.0f s, %d cell groups, %d steps, %zu rows, %zu columns, %d iterations\n",
                p.lp_dt_s, p.groups, p.steps, p.rows, p.cols, p.iterations);
    std::printf("LP build %.2f s, solve %.2f s (%s)\n", p.build_s, p.solve_s,
                lo.solver.method.c_str());
    const double replay = run_episode(*env, optimal, 0).metrics.vht();
    const double replay_queue = env->ctm().totals().veh_s_queue / 3600.0;
    std::printf("VHT: LP %.1f, replayed on the CTM %.1f veh.h, gap %+.3f %%\n", p.lp_vht, replay,
                100.0 * (replay - p.lp_vht) / p.lp_vht);
    std::printf("VHT in the queues: LP %.1f, replay %.1f veh.h\n", p.lp_vht_queue, replay_queue);
    const Config none = Config::from_string("{}");
    for (const std::string name : {"norm", "alinea", "fixed"}) {
      auto c = make_controller(name, none, *env);
      const double vht = run_episode(*env, *c, 0).metrics.vht();
      std::printf("VHT %-7s %.1f veh.h (optimal %+.2f %%)\n", name.c_str(), vht,
                  100.0 * (replay - vht) / vht);
    }
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
