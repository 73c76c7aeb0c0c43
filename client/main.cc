// foid — the command-line client. `model` and `run` work in-process; they translate the
// command line into the job layer and print its JSON (--json) or a readable report.
//
// Exit codes: 0 success, 1 the job ran but failed (the integrator gave up, an infeasible design),
// 2 invalid input (command line, spec, data), 3 internal error.

#include <chrono>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "client/csv_data.h"
#include "client/spec_file.h"
#include "client/text_report.h"
#include "core/invalid_argument.h"
#include "core/job/job_runner.h"
#include "core/job/job_spec.h"

namespace {

using nlohmann::json;

constexpr int kExitJobFailed = 1;
constexpr int kExitInvalidInput = 2;
constexpr int kExitInternalError = 3;

struct Options {
  std::string spec_path;
  bool json_output = false;
  std::string data_out;
  std::string data_in;
};

int ReportError(const Options& options, const std::string& field, const std::string& rule,
                int code) {
  if (options.json_output) {
    std::cout << json{{"error", {{"field", field}, {"rule", rule}}}}.dump(2) << "\n";
  } else {
    std::cerr << "foid: error: " << field << ": " << rule << "\n";
  }
  return code;
}

int RunModel(const Options& options) {
  const json report = foid::ModelReport(foid::ParseModelSpec(foid::client::LoadSpecFile(options.spec_path)));
  if (options.json_output) std::cout << report.dump(2) << "\n";
  else foid::client::PrintModelReport(report, std::cout);
  return 0;
}

int RunJobInProcess(const Options& options) {
  const foid::JobSpec spec = foid::ParseJobSpec(foid::client::LoadSpecFile(options.spec_path, options.data_in));
  const auto start = std::chrono::steady_clock::now();
  json result = foid::RunJob(spec);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result["job"] = nullptr;  // in-process: no job id
  result["timing"] = {{"seconds", seconds}};
  if (!options.data_out.empty()) {
    foid::Require(spec.kind == foid::JobKind::kSimulate, "--data-out",
                  "only a simulate job produces data to write");
    const json& simulation = result["result"]["simulation"];
    foid::client::WriteInputOutputCsv(options.data_out, simulation["t"], simulation["u"],
                                      simulation["y"]);
  }
  if (options.json_output) std::cout << result.dump(2) << "\n";
  else foid::client::PrintJobResult(result, std::cout);
  return result["status"] == "done" ? 0 : kExitJobFailed;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"foid: optimal input design and identification of fractional-order systems"};
  app.require_subcommand(1);
  Options options;

  CLI::App* model = app.add_subcommand(
      "model", "Print the rational (ORA) and discrete OE models of a spec's plant");
  model->add_option("SPEC", options.spec_path, "Job spec (JSON)")->required();
  model->add_flag("--json", options.json_output, "Print JSON instead of text");

  CLI::App* run = app.add_subcommand("run", "Run a job in this process (no daemon)");
  run->add_option("SPEC", options.spec_path, "Job spec (JSON)")->required();
  run->add_flag("--json", options.json_output, "Print the result JSON");
  run->add_option("--data-out", options.data_out,
                  "simulate: also write t,u,y to this CSV file (input for identify)");
  run->add_option("--data", options.data_in,
                  "identify: read u,y from this CSV file instead of the spec's data");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : kExitInvalidInput;
  }
  try {
    if (*model) return RunModel(options);
    return RunJobInProcess(options);
  } catch (const foid::InvalidArgument& error) {
    return ReportError(options, error.field(), error.rule(), kExitInvalidInput);
  } catch (const std::exception& error) {
    return ReportError(options, "(internal)", error.what(), kExitInternalError);
  }
}
