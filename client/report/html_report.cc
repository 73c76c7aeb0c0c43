#include "client/report/html_report.h"

#include <cstdio>
#include <fstream>
#include <optional>
#include <variant>
#include <vector>

#include "client/counted_noun.h"
#include "client/plot/figures.h"
#include "client/report/figure_captions.h"
#include "core/invalid_argument.h"

namespace foid::client {
namespace {

std::string Cell(const std::string& text) { return "<td>" + EscapeHtml(text) + "</td>"; }
std::string Head(const std::string& text) { return "<th>" + EscapeHtml(text) + "</th>"; }

std::string NumberOr(const std::optional<double>& value, const std::string& unit = "") {
  return value ? FormatNumber(*value) + unit : "—";
}

std::string Percent(double share) { return FormatNumber(100.0 * share) + " %"; }

// Four significant digits: a 100-run MAPE carries a ±6 % Monte-Carlo error anyway.
std::string Mape(double percent) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g %%", percent);
  return text;
}

std::string Vector(const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t k = 0; k < values.size(); ++k) text += (k ? ", " : "") + FormatNumber(values[k]);
  return text + "]";
}

// The setup lines that mean something for the job's kind: γ and the confidence of ε_SI
// belong to a design, the noise variance λ₀ to the jobs that simulate (an identify job
// estimates it instead, see EstimateTable).
std::string SetupTable(const JobResult& job, const PlotInput& input) {
  const JobSpec& s = input.setup;
  std::string free;
  for (int index : input.free) free += (free.empty() ? "" : ", ") + input.ParameterName(index);
  const auto ora = [](const OraOptions& o) {
    return CountedNoun(o.pairs, "pair") + " on [" + FormatNumber(o.band_low_rad_s) + ", " +
           FormatNumber(o.band_high_rad_s) + "] rad/s" +
           (o.method == OraMethod::kRefinedOustaloup ? " (refined)" : "");
  };
  const result::Setup& setup = SetupOf(*job.result);
  const bool designs = input.kind == JobKind::kDesign || input.kind == JobKind::kExperiment;
  const bool simulates = input.kind != JobKind::kIdentify;
  std::vector<std::pair<std::string, std::string>> lines{
      {"job", job.job.value_or("(in-process)")},
      {"kind", ToString(input.kind)},
      {"status", ToString(job.status)},
      {"plant", PlantLabel(input)},
      {"model ORA", ora(s.model_ora)}};
  if (simulates) lines.push_back({"simulated plant ORA", ora(s.plant_ora)});
  lines.push_back({"sampling time Ts", FormatNumber(s.sampling_period_s) + " s"});
  lines.push_back({"samples N", std::to_string(input.samples)});
  if (simulates)
    lines.push_back({"noise variance λ₀", NumberOr(setup.noise_variance, " (output units²)")});
  if (designs) {
    lines.push_back({"γ (allowed degradation 1/γ)", FormatNumber(input.gamma)});
    lines.push_back({"confidence of ε_SI", Percent(input.confidence)});
  }
  lines.push_back({"θ₀", Vector(input.theta0)});
  lines.push_back({"free parameters", free});
  std::string rows;
  for (const auto& [name, value] : lines) rows += "<tr>" + Head(name) + Cell(value) + "</tr>\n";
  return "<h2>Setup</h2>\n<table class=\"setup\">\n" + rows + "</table>\n";
}

// An identify job's product: θ̂ beside θ₀ with its standard deviations, the fit, and the
// fractional fit of k, T, α when the job made one.
std::string EstimateTable(const PlotInput& input) {
  const IdentifiedModel& estimate = *input.identified;
  std::string rows;
  for (int i = 0; i < static_cast<int>(estimate.theta.size()); ++i) {
    const std::optional<double> deviation = estimate.StandardDeviationOf(i);
    rows += "<tr>" + Cell("θ" + std::to_string(i + 1) + " (" + input.ParameterName(i) + ")") +
            Cell(FormatNumber(input.theta0.at(i))) + Cell(FormatNumber(estimate.theta[i])) +
            Cell(deviation ? FormatNumber(*deviation) : "(fixed)") + "</tr>\n";
  }
  std::string html = "<h2>Identified model</h2>\n<table>\n<tr>" + Head("parameter") + Head("nominal θ₀") +
                     Head("estimate θ̂") + Head("standard deviation") + "</tr>\n" + rows + "</table>\n";
  char fit[32];
  std::snprintf(fit, sizeof fit, "%.2f %%", estimate.fit_percent);
  std::string summary;
  for (const auto& [name, value] : std::vector<std::pair<std::string, std::string>>{
           {"fit", fit},
           {"loss V_N(θ̂)", FormatNumber(estimate.loss) + " (output units²)"},
           {"noise variance estimate λ̂", FormatNumber(estimate.noise_variance) + " (output units²)"},
           {"search", estimate.status + " after " + CountedNoun(estimate.iterations, "iteration")}})
    summary += "<tr>" + Head(name) + Cell(value) + "</tr>\n";
  html += "<table class=\"setup\">\n" + summary + "</table>\n";
  if (!estimate.fractional) return html;
  const FractionalFitEstimate& f = *estimate.fractional;
  const auto row = [](const std::string& name, double value, double deviation, const std::string& unit) {
    return "<tr>" + Cell(name) + Cell(FormatNumber(value) + unit) + Cell(FormatNumber(deviation) + unit) + "</tr>\n";
  };
  return html + "<h3>Fractional fit of k/(T s^α + 1)</h3>\n<table>\n<tr>" + Head("parameter") +
         Head("estimate") + Head("standard deviation") + "</tr>\n" + row("gain k", f.gain, f.gain_sd, "") +
         row("time constant T", f.time_constant_s, f.time_constant_sd_s, " s") +
         row("order α", f.alpha, f.alpha_sd, "") + "</table>\n<p>loss " + EscapeHtml(FormatNumber(f.loss)) +
         " (output units²), " + EscapeHtml(f.status) + " after " + CountedNoun(f.iterations, "iteration") +
         "</p>\n";
}

// One line of the result and solver tables: a design job's design, or an experiment's row
// (whose design may have failed, leaving only its error).
struct TableRow {
  std::string design_label;  // "design", or the row's "δ = …"
  const DesignResult* design = nullptr;
  const result::RowStatistics* statistics = nullptr;
};

std::vector<TableRow> TableRows(const KindResult& result) {
  std::vector<TableRow> rows;
  if (const auto* experiment = std::get_if<ExperimentResult>(&result)) {
    for (const result::ExperimentRow& row : experiment->monte_carlo.table)
      rows.push_back({"δ = " + NumberOr(row.power_bound), row.design ? &*row.design : nullptr,
                      row.statistics ? &*row.statistics : nullptr});
  } else if (const auto* design = std::get_if<DesignJobResult>(&result)) {
    rows.push_back({"design", &design->design, nullptr});
  }
  return rows;
}

std::string ResultTable(const KindResult& result, const PlotInput& input) {
  std::string header = "<tr>" + Head("δ (input units²)");
  for (int index : input.free) header += Head("MAPE " + input.ParameterName(index));
  header += Head("inside Θapp") + Head("ε_SI ⊂ Θapp (margin)") + Head("mean sample power (input units²)") +
            Head("max u(t)² (input units²)") + Head("failed runs") + "</tr>\n";
  const std::vector<TableRow> table = TableRows(result);
  std::string rows;
  for (std::size_t b = 0; b < table.size(); ++b) {
    const TableRow& row = table[b];
    const DesignRow& parsed = input.rows.at(b);
    rows += "<tr>" + Cell(BoundLabel(parsed));
    for (std::size_t k = 0; k < input.free.size(); ++k)
      rows += Cell(k < parsed.mape_percent.size() ? Mape(parsed.mape_percent[k]) : "—");
    rows += Cell(parsed.inside_share ? Percent(*parsed.inside_share) : "—");
    const result::Application* application =
        row.design && row.design->application ? &*row.design->application : nullptr;
    rows += Cell(application ? std::string(application->check.satisfied ? "yes" : "no") + " (" +
                                   FormatNumber(application->check.margin) + ")"
                             : "—");
    // The power the runs played, or (a design alone) the spectrum's.
    rows += Cell(NumberOr(row.statistics ? std::optional(row.statistics->mean_sample_power)
                          : row.design   ? std::optional(row.design->spectrum.power)
                                         : std::nullopt));
    rows += Cell(parsed.max_instantaneous_power ? FormatNumber(*parsed.max_instantaneous_power) : "—");
    rows += Cell(row.statistics ? std::to_string(row.statistics->failed_runs) : "—") + "</tr>\n";
    if (!parsed.error.empty())
      rows += "<tr><td colspan=\"99\" class=\"error\">" + EscapeHtml(parsed.error) + "</td></tr>\n";
  }
  return "<h2>Results</h2>\n<table>\n" + header + rows + "</table>\n";
}

std::string SolverTable(const KindResult& result) {
  std::string rows;
  for (const TableRow& row : TableRows(result)) {
    const result::Solver solver = row.design ? row.design->solver : result::Solver{};
    for (const result::SolverAttempt& attempt : solver.attempts)
      rows += "<tr>" + Cell(row.design_label) + Cell(attempt.name) + Cell(attempt.variant) +
              Cell(ToString(attempt.status)) + Cell(std::to_string(attempt.iterations)) +
              Cell(FormatNumber(attempt.seconds) + " s") + Cell(attempt.message) + "</tr>\n";
    const std::optional<double> condition_number =
        row.design ? row.design->condition_number : std::nullopt;
    const std::optional<double> objective = row.design ? row.design->objective.value : std::nullopt;
    rows += "<tr class=\"total\">" + Cell(row.design_label) + Cell(solver.name) + Cell("outcome") +
            Cell(row.design ? ToString(solver.status) : "") +
            Cell(row.design ? std::to_string(solver.iterations) : "—") +
            Cell(row.design ? FormatNumber(solver.seconds) + " s" : "—") +
            Cell("condition number " + NumberOr(condition_number) + "; objective " +
                 NumberOr(objective)) +
            "</tr>\n";
  }
  return "<h2>Solver diagnostics</h2>\n<table>\n<tr>" + Head("design") + Head("solver") + Head("step") +
         Head("status") + Head("iterations") + Head("time") + Head("message") + "</tr>\n" + rows +
         "</table>\n";
}

void ReplaceAll(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

// gnuplot's SVG without its XML prologue, ready to sit inside HTML. Every figure defines the
// same ids (its canvas, point symbols, the text-box filter); prefixed per figure they stay
// unique in the page, so each <use> and url(#…) finds its own figure's definition.
std::string InlineSvg(const std::string& svg, const std::string& prefix) {
  const std::size_t start = svg.find("<svg");
  std::string inline_svg = start == std::string::npos ? svg : svg.substr(start);
  for (const char* id : {"gpPt", "gpDot", "textbox", "greybox", "gnuplot_canvas", "gnuplot_plot_"})
    ReplaceAll(inline_svg, id, prefix + id);
  return inline_svg;
}

std::string Figures(const PlotInput& input) {
  std::string html = "<h2>Figures</h2>\n";
  for (FigureKind kind : AllFigureKinds()) {
    if (!FigureApplies(kind, input)) continue;
    const Figure figure = BuildFigure(kind, {input}, FigureOptions{});
    html += "<figure id=\"figure-" + std::string(ToString(kind)) + "\">\n" +
            InlineSvg(RenderSvg(figure.script, figure.size), std::string(ToString(kind)) + "_") +
            "\n<figcaption>" + EscapeHtml(FigureCaption(kind, input)) +
            "<br><code>foid plot RESULT --what " + ToString(kind) + "</code></figcaption></figure>\n";
  }
  return html;
}

constexpr const char* kStyle = R"(body{font-family:sans-serif;margin:2em;max-width:1400px;color:#222}
table{border-collapse:collapse;margin:0.5em 0 1.5em}th,td{border:1px solid #ccc;padding:0.25em 0.6em;text-align:left}
th{background:#f3f3f3}tr.total td{font-weight:bold}td.error{color:#b00}
figure{margin:1em 0;border:1px solid #eee;padding:0.5em;display:block;width:fit-content;max-width:100%}figcaption{color:#333;max-width:880px}figcaption code{color:#777}
svg{max-width:100%;height:auto})";

}  // namespace

std::string EscapeHtml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string HtmlReport(const JobResult& job, const PlotInput& input) {
  const std::string title = std::string("foid report: ") + ToString(input.kind) + ", " + PlantLabel(input);
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                     EscapeHtml(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>" +
                     EscapeHtml(title) + "</h1>\n";
  if (job.error)
    html += "<p class=\"error\">" + EscapeHtml(job.error->field + ": " + job.error->rule) + "</p>\n";
  html += SetupTable(job, input);
  if (input.identified) html += EstimateTable(input);
  if (!input.rows.empty()) html += ResultTable(*job.result, input);
  html += Figures(input);
  if (!input.rows.empty()) html += SolverTable(*job.result);
  return html + "</body>\n</html>\n";
}

void WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  Require(static_cast<bool>(out), "--out", "cannot write '" + path + "'");
}

}  // namespace foid::client
