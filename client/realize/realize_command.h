#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "client/service_connection.h"

namespace foid::client {

/// The command line of `foid realize RESULT.json|JOB --type T --amplitude U [--offset U0]
/// [--period P] [--fill] [--bound δ] --out u.csv`, filled in by CLI11.
struct RealizeCli {
  std::string source;               ///< a result file of `foid run --json`, or a job id
  std::string type = "multisine";   ///< multisine, binary or gaussian
  double amplitude = 0.0;           ///< u_max: |u(t) − u0| ≤ u_max
  double offset = 0.0;              ///< u0
  std::size_t period = 0;           ///< P; 0: one period of N samples
  std::optional<std::size_t> lead_in;  ///< multisine, binary; default DefaultLeadIn
  std::uint64_t seed = 1;           ///< gaussian only
  bool fill = false;                ///< scale the signal up to touch the bound, too
  std::optional<double> bound;      ///< an experiment's row (its δ)
  std::string out;                  ///< the CSV file to write (t_s,u)
  bool json_output = false;         ///< from the global --json
  ConnectionOptions connection;     ///< from the global --domain, --timeout, --security
  CLI::App* command = nullptr;
};

/// Writes the signal a rig plays: the header `t_s,u`, then one row per sample, t = k·Ts to 12
/// significant digits and u to 17 (every double reads back as itself). Throws InvalidArgument
/// naming "--out" when the file cannot be written.
void WriteSignalCsv(const std::string& path, double sampling_period_s, const std::vector<double>& u);

/// Registers `realize` on the app.
void AddRealizeCommand(CLI::App& app, RealizeCli& cli);

/// Runs `foid realize` if the command line chose it (its exit code), else nullopt. The designed
/// spectrum of the result (a design job, or one power bound of an experiment) is realized as
/// the chosen family within the amplitude bound (core/simulation/signal_family.h) and written
/// as a two-column CSV, t in s (12 significant digits) and u in input units (offset included,
/// 17 significant digits);
/// the text (or --json) says the power, peak, crest factor, scale and the information the
/// signal keeps of the design. Errors are thrown for main to report (InvalidArgument naming
/// the option, ResultSourceError, NoDaemonError).
std::optional<int> RunRealizeCommand(const RealizeCli& cli);

}  // namespace foid::client
