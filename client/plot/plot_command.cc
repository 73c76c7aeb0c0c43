#include "client/plot/plot_command.h"

#include <filesystem>
#include <iostream>

#include "client/exit_codes.h"
#include "client/plot/figures.h"
#include "client/report/html_report.h"
#include "client/result_source.h"
#include "core/invalid_argument.h"
#include "core/job/json_text.h"

namespace foid::client {
namespace {

using nlohmann::json;

std::vector<PlotInput> ReadInputs(const PlotCli& cli) {
  std::vector<PlotInput> inputs;
  for (const std::string& source : cli.sources)
    inputs.push_back(ReadPlotInput(LoadResultDocument(source, cli.connection)));
  return inputs;
}

int Plot(const PlotCli& cli) {
  const FigureKind kind = FigureKindFromName(cli.what);
  const FigureFormat format = FigureFormatOf(cli.out);
  FigureOptions options;
  if (!cli.parameters.empty()) {
    Require(cli.parameters.size() == 2, "--parameters", "takes two positions in the free set, e.g. 0 1");
    options.parameters = std::pair<int, int>{cli.parameters[0], cli.parameters[1]};
  }
  options.power_bound = cli.bound;
  const Figure figure = BuildFigure(kind, ReadInputs(cli), options);
  RenderFigure(figure.script, format, figure.size, cli.out);
  const auto bytes = std::filesystem::file_size(cli.out);
  if (cli.json_output)
    std::cout << json{{"out", cli.out}, {"what", cli.what}, {"bytes", bytes}}.dump(2) << "\n";
  else
    std::cout << "foid: wrote " << cli.what << " to " << cli.out << " (" << bytes << " bytes)\n";
  return kExitSuccess;
}

int Report(const PlotCli& cli) {
  Require(cli.sources.size() == 1, "RESULT", "report takes one result file or job id");
  const JobResult job = JobResultFromJson(LoadResultDocument(cli.sources.front(), cli.connection));
  const std::string html = HtmlReport(job, ReadPlotInput(job));
  WriteTextFile(cli.out, html);
  if (cli.json_output)
    std::cout << json{{"out", cli.out}, {"bytes", html.size()}}.dump(2) << "\n";
  else
    std::cout << "foid: wrote the report to " << cli.out << " (" << html.size() << " bytes)\n";
  return kExitSuccess;
}

}  // namespace

void AddPlotCommands(CLI::App& app, PlotCli& cli) {
  std::string kinds;
  for (FigureKind kind : AllFigureKinds()) kinds += std::string(kinds.empty() ? "" : ", ") + ToString(kind);
  cli.plot = app.add_subcommand("plot", "Draw a figure of a result with gnuplot (SVG or PNG)");
  cli.plot->add_option("RESULT", cli.sources,
                       "result file of `foid run --json`, or a job id of foidd (mape and power take several)")
      ->required();
  cli.plot->add_option("--what", cli.what, "the figure: " + kinds)->required();
  cli.plot->add_option("--out", cli.out, "the figure file, .svg or .png")->required();
  cli.plot->add_option("--parameters", cli.parameters,
                       "ellipses: two positions in the free set to draw (default 0 1)")
      ->expected(2);
  cli.plot->add_option("--bound", cli.bound, "signal: the power bound δ whose input is drawn (default: the first)");

  cli.report = app.add_subcommand("report", "Write a self-contained HTML report of a result");
  cli.report->add_option("RESULT", cli.sources, "result file of `foid run --json`, or a job id of foidd")
      ->required();
  cli.report->add_option("--out", cli.out, "the HTML file")->required();
}

std::optional<int> RunPlotCommands(PlotCli& cli) {
  if (cli.plot->parsed()) return Plot(cli);
  if (cli.report->parsed()) return Report(cli);
  return std::nullopt;
}

}  // namespace foid::client
