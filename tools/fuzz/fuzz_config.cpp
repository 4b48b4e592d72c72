// libFuzzer target: experiment-like YAML through lwrl::Config (core/config.hpp) and the env
// sections that the simulators read (bay_bridge, painter, freeway). A first line
// "#set key=value" is applied as a command-line override (--set).
#include <string>
#include <vector>

#include "core/config.hpp"
#include "envs/bay_bridge/bay_bridge.hpp"
#include "envs/freeway/freeway.hpp"
#include "envs/painter/painter.hpp"
#include "envs/scenario/builtin.hpp"
#include "fuzz_input.hpp"

namespace {

// Reads every key of a section with the typed getters, as a component would, recursing into
// sub-sections and lists; a key of the wrong kind is an InputError, the next getter is tried.
void walk(const lwrl::Config& c, int depth) {
  if (depth > 8) return;
  for (const std::string& k : c.keys()) {
    lwrl::fuzz::expect_input_error_or_success([&] { c.get<double>(k, 0.0, lwrl::positive()); });
    lwrl::fuzz::expect_input_error_or_success([&] { c.get<int>(k, 1, lwrl::between(0, 100)); });
    lwrl::fuzz::expect_input_error_or_success([&] { c.get<bool>(k, false); });
    lwrl::fuzz::expect_input_error_or_success([&] { c.get<std::string>(k, ""); });
    lwrl::fuzz::expect_input_error_or_success([&] { c.get<std::vector<double>>(k, {}); });
    lwrl::fuzz::expect_input_error_or_success([&] { c.choice(k, "a", {"a", "b"}); });
    lwrl::fuzz::expect_input_error_or_success([&] { walk(c.optional_section(k), depth + 1); });
    lwrl::fuzz::expect_input_error_or_success([&] {
      for (const lwrl::Config& item : c.list(k)) walk(item, depth + 1);
    });
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  if (text.rfind("#set ", 0) == 0) overrides.push_back(text.substr(5, text.find('\n') - 5));

  // The env section as the registry hands it to a simulator.
  lwrl::fuzz::expect_input_error_or_success([&] {
    const lwrl::Config c = lwrl::Config::from_string(text, "fuzz.yaml", overrides);
    const lwrl::Config env = c.optional_section("env");
    const std::string type = env.choice("type", "bay_bridge", {"bay_bridge", "painter", "freeway"});
    if (type == "bay_bridge") {
      lwrl::BayBridge e(lwrl::BayBridgeConfig::read(env));
    } else if (type == "painter") {
      lwrl::Painter e(lwrl::PainterConfig::read(env));
    } else {
      lwrl::FreewayConfig fc = lwrl::FreewayConfig::read(env);
      if (fc.scenario == "i210e") lwrl::Freeway e(fc, lwrl::builtin_i210e());
    }
    c.resolved_yaml();
  });
  // Every key with every getter, then the unknown-key check.
  lwrl::fuzz::expect_input_error_or_success([&] {
    const lwrl::Config c = lwrl::Config::from_string(text, "fuzz.yaml", overrides);
    walk(c, 0);
    c.resolved_yaml();
    c.finish();
  });
  return 0;
}
