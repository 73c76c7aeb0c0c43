#include "client/realize/realize_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "client/exit_codes.h"
#include "client/plot/figures.h"
#include "client/plot/plot_input.h"
#include "client/result_source.h"
#include "core/design/fisher_information.h"
#include "core/invalid_argument.h"
#include "core/job/json_archive.h"
#include "core/job/result_parts.h"
#include "core/job/signal_jobs.h"
#include "core/job/signal_section.h"

namespace foid::client {
namespace {

using nlohmann::json;

// An experiment's rows differ: without --bound only a single designed row is taken.
const DesignRow& ChosenRow(const PlotInput& input, const std::optional<double>& bound) {
  const std::size_t rows = input.SolvedRows().size();
  Require(bound || rows <= 1, "--bound",
          "the result has " + std::to_string(rows) + " designed power bounds: choose one with --bound δ");
  return SolvedRowAt(input, bound);
}

SignalOptions OptionsOf(const RealizeCli& cli) {
  SignalOptions options;
  const std::optional<SignalFamily> family = SignalFamilyFromName(cli.type);
  Require(family.has_value(), "--type",
          "must be multisine, binary or gaussian (got " + cli.type + ")");
  options.family = *family;
  Require(cli.amplitude > 0.0 && std::isfinite(cli.amplitude), "--amplitude",
          "must be a finite number > 0 (got " + FormatValue(cli.amplitude) + ")");
  Require(std::isfinite(cli.offset), "--offset", "must be finite");
  options.amplitude_bound = cli.amplitude;
  options.offset = cli.offset;
  Require(cli.period == 0 || options.family != SignalFamily::kGaussian, "--period",
          "is for multisine and binary signals");
  options.period = cli.period;
  options.seed = cli.seed;
  return options;
}

// The signal's cost against the row's design, with the result's application requirement.
SignalCost CostAgainstDesign(const PlotInput& input, const json& setup, const DesignRow& row,
                             const RealizedSignal& signal) {
  const double noise_variance = setup.value("noise_variance", 0.0);
  Require(noise_variance > 0.0, "RESULT", "the result's setup has no noise variance > 0 (a design carries one)");
  const FisherInformationBasis basis = ComputeFisherInformationBasis(
      input.model.oe, input.free, noise_variance, static_cast<int>(row.c.size()));
  std::optional<ApplicationRequirement> requirement;
  if (input.application_hessian.size() > 0)
    requirement = ApplicationRequirement{input.gamma, input.confidence, input.application_hessian};
  return CostOfSignal(signal, input.model.oe, input.free, noise_variance,
                      FisherInformation(basis, row.c), requirement);
}

void PrintText(const RealizeCli& cli, const RealizedSignal& signal, const SignalCost& cost,
               double sampling_period_s) {
  const std::size_t n = signal.deviation.size();
  std::printf("wrote %s: %s signal, %zu samples played (t = 0 … %g s, Ts = %g s)\n", cli.out.c_str(),
              ToString(signal.family), n, sampling_period_s * static_cast<double>(n - 1),
              sampling_period_s);
  if (signal.period > 0) {
    std::printf("  period          %zu samples (%g period%s)\n", signal.period, signal.periods,
                signal.periods == 1.0 ? "" : "s");
    std::printf("  lead-in         %zu samples before the %zu measured (t = 0 … %g s): record from t = %g s\n",
                signal.lead_in, n - signal.lead_in,
                sampling_period_s * static_cast<double>(signal.lead_in) - sampling_period_s,
                sampling_period_s * static_cast<double>(signal.lead_in));
  }
  std::printf("  range           u0 = %g, |u − u0| ≤ %g (peak %.6g)\n", signal.offset,
              *signal.amplitude_bound, signal.peak);
  std::printf("  power           %.6g (input units)² (scale %.6g of the designed spectrum's signal)\n",
              signal.sample_power, signal.scale);
  std::printf("  crest factor    %.4f\n", signal.crest_factor);
  std::printf("  information     %.1f %% of the design kept (smallest eigenvalue of M_realized against M_designed)\n",
              100.0 * cost.kept.fraction);
  if (cost.application)
    std::printf("  application     %s with the realized information (margin %.4g, power needed %.6g (input units)²)\n",
                cost.application->satisfied ? "satisfied" : "NOT satisfied", cost.application->margin,
                cost.application->power_needed);
}

int Realize(const RealizeCli& cli) {
  const json document = LoadResultDocument(cli.source, cli.connection);
  const PlotInput input = ReadPlotInput(document);
  const json& result = document.contains("result") ? document["result"] : document;
  const DesignRow& row = ChosenRow(input, cli.bound);
  SignalOptions options = OptionsOf(cli);
  if (options.family != SignalFamily::kGaussian) {
    const std::size_t period = options.period == 0 ? static_cast<std::size_t>(input.samples) : options.period;
    options.lead_in = cli.lead_in.value_or(DefaultLeadIn(input.model.oe, period));
  } else {
    Require(!cli.lead_in, "--lead-in", "is for multisine and binary signals");
  }
  RealizedSignal signal = RealizeSignal(row.c, static_cast<std::size_t>(input.samples), options);
  if (cli.fill && signal.peak < cli.amplitude) signal = ScaleSignal(signal, cli.amplitude / signal.peak);
  const SignalCost cost = CostAgainstDesign(input, result.value("setup", json::object()), row, signal);
  const double ts = input.setup.sampling_period_s;
  WriteSignalCsv(cli.out, ts, PlayedSignal(signal));
  if (cli.json_output) {
    result::Signal summary = SignalResult(signal, cost);
    summary.u.reset();  // the CSV holds the samples
    std::cout << json{{"out", cli.out}, {"sampling_time", ts}, {"signal", ToJson(summary)}}.dump(2) << "\n";
  } else {
    PrintText(cli, signal, cost, ts);
  }
  return kExitSuccess;
}

}  // namespace

void WriteSignalCsv(const std::string& path, double sampling_period_s, const std::vector<double>& u) {
  Require(!std::filesystem::is_directory(path), "--out", path + " is a directory; give a file name");
  std::ofstream file(path);
  Require(file.good(), "--out", "cannot write " + path);
  file << "t_s,u\n";
  char line[64];
  for (std::size_t t = 0; t < u.size(); ++t) {
    // t to 12 digits (k·Ts, not a measured value: 0.05, not 0.050000000000000003), u to 17
    // (every double round-trips).
    std::snprintf(line, sizeof line, "%.12g,%.17g\n", sampling_period_s * static_cast<double>(t), u[t]);
    file << line;
  }
  file.close();
  Require(!file.fail(), "--out", "writing " + path + " failed");
}

void AddRealizeCommand(CLI::App& app, RealizeCli& cli) {
  cli.command = app.add_subcommand(
      "realize", "Write the time signal a rig plays for a stored design: multisine or binary within an amplitude bound");
  cli.command->add_option("SOURCE", cli.source, "a job id (fetched from foidd) or a result file of `foid run --json`")
      ->required();
  cli.command->add_option("--type", cli.type, "multisine, binary or gaussian")
      ->check(CLI::IsMember({"multisine", "binary", "gaussian"}))
      ->capture_default_str();
  cli.command->add_option("--amplitude", cli.amplitude, "u_max: the signal keeps |u(t) − u0| ≤ u_max (input units)")
      ->required();
  cli.command->add_option("--offset", cli.offset, "u0, the operating point (input units)")->capture_default_str();
  cli.command->add_option("--period", cli.period, "samples per period (multisine, binary; default: N, one period)");
  cli.command->add_option("--lead-in", cli.lead_in,
                          "samples played before the measured ones (multisine, binary; default: the model's settling)");
  cli.command->add_option("--seed", cli.seed, "gaussian: the noise seed")->capture_default_str();
  cli.command->add_flag("--fill", cli.fill,
                        "scale up to touch the bound too (default: keep the design's power unless it exceeds the bound)");
  cli.command->add_option("--bound", cli.bound, "an experiment's row: its power bound δ");
  cli.command->add_option("--out", cli.out, "the CSV file to write (columns t_s, u)")->required();
}

std::optional<int> RunRealizeCommand(const RealizeCli& cli) {
  if (!cli.command->parsed()) return std::nullopt;
  return Realize(cli);
}

}  // namespace foid::client
