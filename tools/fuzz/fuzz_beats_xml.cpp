// libFuzzer target: BeATS XML import (envs/scenario/beats_import.hpp), both re-gridding modes;
// an accepted import must give a scenario that the CTM accepts too.
#include "envs/ctm/ctm.hpp"
#include "envs/scenario/beats_import.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path = lwrl::fuzz::write_input(data, size, "input.xml");
  for (auto regrid : {lwrl::BeatsRegrid::uniform, lwrl::BeatsRegrid::per_link}) {
    lwrl::fuzz::expect_input_error_or_success([&] {
      lwrl::BeatsImportOptions opt;
      opt.regrid = regrid;
      const lwrl::Scenario s = lwrl::import_beats(path, opt);
      lwrl::Ctm ctm(s);
      ctm.step(0.0, {});
    });
  }
  return 0;
}
