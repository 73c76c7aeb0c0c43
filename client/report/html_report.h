#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "client/plot/plot_input.h"

namespace foid::client {

/// One self-contained HTML page of a result: the setup (the spec's model part), the tables
/// (per power bound: MAPE, share inside Θapp, powers; or the design's numbers), every figure
/// that applies as inline SVG (gnuplot), and the solver diagnostics. No external files, no
/// scripts: it opens offline in any browser.
std::string HtmlReport(const nlohmann::json& document, const PlotInput& input);

/// `text` with &, <, >, " and ' escaped for HTML.
std::string EscapeHtml(const std::string& text);

/// Writes `text` to `path`; throws InvalidArgument on "--out" if it cannot.
void WriteTextFile(const std::string& path, const std::string& text);

}  // namespace foid::client
