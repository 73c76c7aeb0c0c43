#pragma once

// What the tests of several daemons on one domain share (multi_daemon_service_test,
// multi_daemon_spread_test): three daemons d1..d3, the client's --json output, and
// experiments of many small units.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/server/daemon_harness.h"

namespace foid::testing {

inline nlohmann::json ClientJson(std::vector<std::string> arguments, std::uint32_t domain) {
  arguments.push_back("--json");
  const ProgramRun run = RunClient(arguments, domain);
  EXPECT_EQ(run.exit_code, 0) << arguments[0] << ": " << run.out;
  return nlohmann::json::parse(run.out, nullptr, /*allow_exceptions=*/false);
}

// An experiment of many small units: `runs` 400 keeps two workers busy for about a second,
// 3000 for far longer than the test looks at it.
inline nlohmann::json LongExperiment(int seed, int runs = 400) {
  nlohmann::json spec = ReadExample("paper_experiment_alpha_0.9.json");
  spec["simulation"]["method"] = "exact";
  spec["experiment"] = {{"runs", runs}, {"seed", seed}, {"power_bounds", {10, 1000}}};
  return spec;
}

struct ThreeDaemons {
  ThreeDaemons() {
    for (int i = 0; i < 3; ++i) {
      daemons[i].UseDaemonId("d" + std::to_string(i + 1));
      daemons[i].Start(arguments);
    }
  }
  std::uint32_t domain() const { return daemons[0].domain(); }
  const std::filesystem::path& folder() const { return daemons[0].folder(); }
  std::vector<std::string> arguments = {"--runs-per-unit", "4"};
  DaemonProcess daemons[3];
};

}  // namespace foid::testing
