#include "core/job/monte_carlo_json.h"

#include <string>

#include "core/invalid_argument.h"

namespace foid {
namespace {

IdentificationStatus IdentificationStatusFromString(const std::string& name) {
  for (IdentificationStatus status :
       {IdentificationStatus::kConverged, IdentificationStatus::kMaxIterations,
        IdentificationStatus::kStalled}) {
    if (name == ToString(status)) return status;
  }
  throw InvalidArgument("runs[].status", "must be converged, max-iterations or stalled, not '" +
                                             name + "'");
}

}  // namespace

nlohmann::json ToJson(const MonteCarloRun& run) {
  return {{"index", run.index},
          {"theta", run.theta},
          {"status", ToString(run.status)},
          {"simulation_succeeded", run.simulation_succeeded},
          {"sample_power", run.sample_power},
          {"max_instantaneous_power", run.max_instantaneous_power},
          {"inside_application", run.inside_application}};
}

MonteCarloRun MonteCarloRunFromJson(const nlohmann::json& document) {
  try {
    MonteCarloRun run;
    run.index = document.at("index").get<int>();
    run.theta = document.at("theta").get<std::vector<double>>();
    run.status = IdentificationStatusFromString(document.at("status").get<std::string>());
    run.simulation_succeeded = document.at("simulation_succeeded").get<bool>();
    run.sample_power = document.at("sample_power").get<double>();
    run.max_instantaneous_power = document.at("max_instantaneous_power").get<double>();
    run.inside_application = document.at("inside_application").get<bool>();
    return run;
  } catch (const nlohmann::json::exception& error) {
    throw InvalidArgument("runs[]", std::string("malformed Monte-Carlo run: ") + error.what());
  }
}

}  // namespace foid
