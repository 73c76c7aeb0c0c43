#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "client/service_connection.h"

namespace foid::client {

/// The command lines of `foid plot` and `foid report`, filled in by CLI11.
struct PlotCli {
  std::vector<std::string> sources;  ///< RESULT.json files or job ids
  std::string what;
  std::string out;
  std::vector<int> parameters;       ///< ellipses: two positions in the free set
  std::optional<double> bound;       ///< signal: which power bound
  bool json_output = false;          ///< from the global --json
  ConnectionOptions connection;      ///< from the global --domain, --timeout, --security
  CLI::App* plot = nullptr;
  CLI::App* report = nullptr;
};

/// Registers `plot` and `report` on the app (a self-contained addition to main's table).
void AddPlotCommands(CLI::App& app, PlotCli& cli);

/// Runs whichever of the two the command line chose and returns its exit code; nullopt if
/// neither was chosen. Errors are thrown, as every command's are, for main to report:
/// ResultSourceError, InvalidArgument (a bad option or result), NoDaemonError.
std::optional<int> RunPlotCommands(PlotCli& cli);

}  // namespace foid::client
