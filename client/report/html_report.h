#pragma once

#include <string>

#include "client/plot/plot_input.h"
#include "core/job/job_result.h"

namespace foid::client {

/// One self-contained HTML page of a result: the setup (the spec's model part), the tables
/// (per power bound: MAPE, share inside Θapp, powers; or the design's numbers), every figure
/// that applies as inline SVG (gnuplot), and the solver diagnostics. No external files, no
/// scripts: it opens offline in any browser.
/// `input` is ReadPlotInput(job).
std::string HtmlReport(const JobResult& job, const PlotInput& input);

/// `text` with &, <, >, " and ' escaped for HTML.
std::string EscapeHtml(const std::string& text);

/// Writes `text` to `path`; throws InvalidArgument on "--out" if it cannot.
void WriteTextFile(const std::string& path, const std::string& text);

}  // namespace foid::client
