// libFuzzer target: scenario YAML (envs/scenario/yaml_io.hpp). An accepted scenario must be
// accepted by the CTM, step to finite states, and survive a write / read round trip.
#include <cmath>
#include <cstdlib>

#include "envs/ctm/ctm.hpp"
#include "envs/scenario/yaml_io.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path = lwrl::fuzz::write_input(data, size, "input.yaml");
  lwrl::fuzz::expect_input_error_or_success([&] {
    const lwrl::Scenario s = lwrl::load_scenario_yaml(path);
    lwrl::Ctm ctm(s);
    for (int k = 0; k < 3; ++k) ctm.step(k * s.sim_dt_s, {});
    for (double n : ctm.vehicles())
      if (!std::isfinite(n)) std::abort();  // accepted input that simulates to nonsense
    const std::string back = (lwrl::fuzz::scratch_dir() / "roundtrip.yaml").string();
    lwrl::write_scenario_yaml(s, back);
    const lwrl::Scenario t = lwrl::load_scenario_yaml(back);
    if (t.cells.size() != s.cells.size() || t.on_ramps.size() != s.on_ramps.size() ||
        t.off_ramps.size() != s.off_ramps.size())
      std::abort();  // the writer and the reader disagree
  });
  return 0;
}
