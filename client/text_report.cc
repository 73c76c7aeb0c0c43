#include "client/text_report.h"

#include "client/advice_report.h"
#include "client/campaign_report.h"
#include "client/counted_noun.h"
#include "client/min_power_report.h"
#include "client/parameter_names.h"
#include "client/robust_report.h"
#include "client/signal_report.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace foid::client {
namespace {

using nlohmann::json;

// Columns line up by what a terminal shows, not by bytes: θ and θ̂ take 2 and 4 bytes of
// UTF-8 for one column each.
std::size_t DisplayWidth(const std::string& text) {
  std::size_t width = 0;
  for (std::size_t at = 0; at < text.size(); ++at) {
    const unsigned char byte = static_cast<unsigned char>(text[at]);
    if ((byte & 0xC0) == 0x80) continue;  // a continuation byte
    // U+0300–U+036F (combining marks such as the hat of θ̂) start with 0xCC or 0xCD.
    if (byte == 0xCC || byte == 0xCD) continue;
    ++width;
  }
  return width;
}

std::string PadRight(const std::string& text, std::size_t width) {
  const std::size_t shown = DisplayWidth(text);
  return shown >= width ? text : text + std::string(width - shown, ' ');
}

std::string PadLeft(const std::string& text, std::size_t width) {
  const std::size_t shown = DisplayWidth(text);
  return shown >= width ? text : std::string(width - shown, ' ') + text;
}

constexpr std::size_t kParameterColumn = 10;  // "θ10 (f10)" and a space

std::string Number(double value, const char* format = "%.6g") {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

std::string ComplexNumber(const json& pair) {
  const double re = pair[0].get<double>();
  const double im = pair[1].get<double>();
  if (im == 0.0) return Number(re);
  return Number(re) + (im > 0 ? " + " : " - ") + Number(std::abs(im)) + "j";
}

std::string List(const json& values) {
  std::string text;
  for (const json& value : values) {
    if (!text.empty()) text += ", ";
    text += value.is_array() ? ComplexNumber(value) : Number(value.get<double>());
  }
  return text.empty() ? "none" : text;
}

double MeanSquare(const std::vector<double>& values) {
  double sum = 0.0;
  for (double value : values) sum += value * value;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

void PrintSimulation(const json& result, std::ostream& out) {
  const json& simulation = result["simulation"];
  const std::vector<double> u = simulation["u"];
  const std::vector<double> y = simulation["y"];
  const std::vector<double> t = simulation["t"];
  const json& solver = simulation["solver"];
  out << "Simulated " << CountedNoun(static_cast<long long>(u.size()), "sample") << " over " << Number(t.back()) << " s ("
      << simulation["plant_states"].get<int>() << "-state plant, solver "
      << solver["name"].get<std::string>() << ", "
      << CountedNoun(solver["steps"].get<long>(), "internal step") << ")\n";
  out << "  input mean square:  " << Number(MeanSquare(u)) << " (input units)^2\n";
  out << "  output mean square: " << Number(MeanSquare(y)) << " (output units)^2, noise variance "
      << Number(simulation["noise_variance"].get<double>()) << "\n";
  if (!solver["succeeded"].get<bool>()) out << "  FAILED: " << solver["message"].get<std::string>() << "\n";
}

// How a structure-only fit started (model.structure): ARX → SRIV → PEM with each loss.
void PrintInitialization(const json& estimate, std::ostream& out) {
  const json& start = estimate["initialization"];
  out << "  started from the data alone (" << start["method"].get<std::string>()
      << "): ARX loss " << Number(start["arx"]["loss"].get<double>()) << ", SRIV ("
      << start["instrumental_iterations"].get<int>()
      << (start["instrumental_iterations"].get<int>() == 1 ? " pass" : " passes") << ") loss "
      << Number(start["instrumental"]["loss"].get<double>()) << ", PEM loss "
      << Number(estimate["loss"].get<double>()) << " (output units)^2"
      << (start["stabilized"].get<bool>() ? "; unstable roots were reflected" : "") << "\n";
}

// The direct fit of k/(T s^α + 1) (identification.estimate), each value ± σ, and the bias
// that the model's ORA puts on it.
void PrintFractionalFit(const json& fit, std::ostream& out) {
  const json& ora = fit["model_ora"];
  const json& bias = fit["ora_bias"];
  out << "Fractional fit of k/(T s^alpha + 1) (model ORA " << CountedNoun(ora["pairs"].get<int>(), "pair")
      << " on [" << Number(ora["band"][0].get<double>()) << ", "
      << Number(ora["band"][1].get<double>()) << "] rad/s): " << fit["status"].get<std::string>()
      << " after " << CountedNoun(fit["iterations"].get<int>(), "iteration") << "\n";
  const char* rows[][3] = {{"gain", "gain k         ", ""},
                           {"time_constant", "time constant T", " s"},
                           {"alpha", "order alpha    ", ""}};
  for (const auto& row : rows) {
    out << "  " << row[1] << " = " << Number(fit[row[0]].get<double>()) << " +- "
        << Number(fit["standard_deviation"][row[0]].get<double>(), "%.3g") << row[2]
        << "   (ORA bias " << Number(bias[row[0]].get<double>(), "%+.3g") << row[2] << ")\n";
  }
  const json& reference = bias["reference_ora"];
  out << "  loss V = " << Number(fit["loss"].get<double>()) << " (output units)^2, noise variance "
      << Number(fit["noise_variance"].get<double>()) << "; bias measured against a "
      << reference["pairs"].get<int>() << "-pair ORA on [" << Number(reference["band"][0].get<double>())
      << ", " << Number(reference["band"][1].get<double>()) << "] rad/s\n";
  if (bias.value("at_integer_order", false)) {
    out << "  warning: alpha settled at an integer order, where the ORA model is exact; the bias\n"
           "  estimate cannot see a coarse ORA there (try more model_ora pairs or a wider band)\n";
  }
}

void PrintEstimate(const json& result, std::ostream& out) {
  const json& model = result["model"];
  const json& estimate = result["estimate"];
  const std::vector<double> theta0 = model["theta0"];
  const std::vector<double> theta = estimate["theta"];
  const std::vector<int> free = estimate["free"];
  const std::vector<double> deviation = estimate["standard_deviation"];
  out << "OE identification: " << estimate["status"].get<std::string>() << " after "
      << CountedNoun(estimate["iterations"].get<int>(), "iteration") << "\n";
  // A structure-only fit has no nominal model: its θ0 is where the data put the start.
  out << "  " << PadRight("parameter", kParameterColumn) << " "
      << PadLeft(estimate.contains("initialization") ? "SRIV start θ0" : "nominal θ0", 14) << " "
      << PadLeft("estimate θ̂", 14) << " " << PadLeft("std. dev.", 14) << "\n";
  const int nb = static_cast<int>(model["b"].size());
  for (std::size_t i = 0; i < theta.size(); ++i) {
    const int index = static_cast<int>(i);
    std::string sd = "(fixed)";
    for (std::size_t k = 0; k < free.size(); ++k) {
      if (free[k] == index) sd = Number(deviation[k], "%.3g");
    }
    char numbers[96];
    std::snprintf(numbers, sizeof numbers, " %14.6g %14.6g %14s\n", theta0[i], theta[i], sd.c_str());
    out << "  " << PadRight(IndexedParameterName(index, nb), kParameterColumn) << numbers;
  }
  out << "  G(q) = (" << FormatPolynomial(estimate["b"], estimate["nk"]) << ") / ("
      << FormatPolynomial(estimate["f"], 0) << ")\n";
  out << "  loss V_N = " << Number(estimate["loss"].get<double>())
      << " (output units)^2, noise variance estimate "
      << Number(estimate["noise_variance"].get<double>()) << ", fit "
      << Number(estimate["fit"].get<double>(), "%.2f") << " %\n";
  if (estimate.contains("initialization")) PrintInitialization(estimate, out);
  if (estimate.contains("fractional")) PrintFractionalFit(estimate["fractional"], out);
}

std::string ApplicationText(const json& application) {
  if (application.is_null()) return "not checked";
  const double margin = application["margin"].get<double>();
  return std::string(application["satisfied"].get<bool>() ? "satisfied" : "NOT satisfied") +
         " (margin " + Number(margin, "%+.3g") + ")";
}

// What core/design/input_design.h's objective_value is for each objective, M(c) being the
// per-sample information matrix and N the samples.
std::string ObjectiveQuantity(const std::string& objective) {
  if (objective == "A") return "tr M⁻¹/N (A-optimal, minimized)";
  if (objective == "D") return "log det M (D-optimal, maximized)";
  if (objective == "E") return "λmin M (E-optimal, maximized)";
  if (objective == "min-power") return "input power c0 (least costly, minimized)";
  return objective;
}

void PrintDesign(const json& design, std::ostream& out) {
  const json& solver = design["solver"];
  out << "Input design (" << design["objective"]["name"].get<std::string>() << "): "
      << solver["status"].get<std::string>() << ", " << solver["name"].get<std::string>() << " "
      << CountedNoun(solver["iterations"].get<int>(), "iteration") << ", " << Number(solver["seconds"].get<double>() * 1e3, "%.1f")
      << " ms\n";
  if (design["spectrum"]["c"].empty()) {
    out << "  no design: " << solver["message"].get<std::string>() << "\n";
    return;
  }
  out << "  input power c0 = " << Number(design["spectrum"]["power"].get<double>())
      << " (input units)^2, max spectrum " << Number(design["spectrum"]["max"].get<double>())
      << " (input units)^2 per rad/sample\n";
  out << "  objective: " << ObjectiveQuantity(design["objective"]["name"].get<std::string>()) << " = "
      << Number(design["objective"]["value"].get<double>()) << "\n";
  out << "  application set: " << ApplicationText(design["application"]);
  if (!design["application"].is_null()) {
    out << "; least power for this spectrum shape "
        << Number(design["application"]["power_needed"].get<double>()) << " (input units)^2";
  }
  out << "\n";
  if (design.contains("signal")) PrintSignalSummary(design["signal"], out);
  out << "  c = [" << List(design["spectrum"]["c"]) << "]\n";
  if (design.contains("robust")) PrintRobustDesign(design["robust"], out);
}

void PrintMonteCarlo(const json& model, const json& monte_carlo, std::ostream& out) {
  out << "Monte-Carlo: " << CountedNoun(monte_carlo["runs"].get<int>(), "run") << " per power bound (seed "
      << monte_carlo["seed"].get<std::uint64_t>() << "), simulated plant with "
      << CountedNoun(monte_carlo["plant_states"].get<int>(), "state") << "\n";
  const json& table = monte_carlo["table"];
  const int nb = static_cast<int>(model["b"].size());
  const std::vector<int> free = model["free"];
  // Every column has one width for its header and its cells, counted in what a terminal
  // shows (δ, Θ, ε and ⊂ are one column each but 2–3 bytes).
  constexpr std::size_t kBound = 13, kMape = 13, kInside = 11, kApplication = 34;
  out << "  " << PadRight("power bound δ", kBound);
  for (int index : free) out << PadLeft(ParameterName(index, nb) + " MAPE (%)", kMape);
  out << "  " << PadLeft("inside Θapp", kInside) << "  " << PadRight("ε_SI ⊂ Θapp", kApplication)
      << "  max u(t)^2\n";
  for (const json& row : table) {
    out << "  " << PadRight(row["power_bound"].is_null() ? "-" : Number(row["power_bound"].get<double>()), kBound);
    if (!row.contains("mape")) {
      out << "  design failed: " << row["error"]["rule"].get<std::string>() << "\n";
      continue;
    }
    for (const json& value : row["mape"]) out << PadLeft(Number(value.get<double>(), "%.3f"), kMape);
    out << "  " << PadLeft(Number(row["inside_share"].get<double>() * 100.0, "%.0f") + " %", kInside) << "  "
        << PadRight(ApplicationText(row["design"]["application"]), kApplication) << "  "
        << Number(row["max_instantaneous_power"].get<double>(), "%.4g") << "\n";
  }
  // A periodic or amplitude-limited signal is the same in every run: what each row played.
  for (const json& row : table) {
    if (!row.contains("signal") || !row["signal"].is_object()) continue;
    const json& signal = row["signal"];
    if (signal.value("type", "gaussian") == "gaussian" && signal.value("amplitude_bound", json()).is_null()) continue;
    out << "  power bound " << (row["power_bound"].is_null() ? "-" : Number(row["power_bound"].get<double>())) << ":\n";
    PrintSignalSummary(signal, out);
  }
}

}  // namespace

std::string FormatPolynomial(const std::vector<double>& coefficients, int delay) {
  std::string text;
  for (std::size_t i = 0; i < coefficients.size(); ++i) {
    const double c = coefficients[i];
    const int power = delay + static_cast<int>(i);
    if (i == 0) {
      if (c < 0) text.append("-");
    } else {
      text.append(c < 0 ? " - " : " + ");
    }
    text.append(Number(std::abs(c), "%.4g"));
    if (power > 0) text.append(" q^-").append(std::to_string(power));
  }
  return text;
}

void PrintModelReport(const json& report, std::ostream& out) {
  const json& continuous = report["model"]["continuous"];
  const json& discrete = report["model"]["discrete"];
  out << "Continuous model: " << CountedNoun(continuous["states"].get<int>(), "state") << ", DC gain "
      << Number(continuous["dc_gain"].get<double>()) << "\n";
  out << "  num (descending powers of s): " << List(continuous["num"]) << "\n";
  out << "  den (descending powers of s): " << List(continuous["den"]) << "\n";
  out << "  poles (rad/s): " << List(continuous["poles"]) << "\n";
  out << "  zeros (rad/s): " << List(continuous["zeros"]) << "\n";
  out << "Discrete OE model (zero-order hold, Ts = " << Number(discrete["ts"].get<double>())
      << " s):\n";
  out << "  G(q) = (" << FormatPolynomial(discrete["b"], discrete["nk"]) << ") / ("
      << FormatPolynomial(discrete["f"], 0) << ")\n";
  out << "  nk = " << discrete["nk"].get<int>() << " samples, DC gain "
      << Number(discrete["dc_gain"].get<double>()) << "\n";
}

void PrintJobResult(const json& result, std::ostream& out) {
  out << "Job " << result["kind"].get<std::string>() << ": " << result["status"].get<std::string>();
  if (result.contains("job") && result["job"].is_string()) out << " (job " << result["job"].get<std::string>() << ")";
  if (result.contains("timing") && result["timing"].is_object()) out << " in " << Number(result["timing"]["seconds"].get<double>(), "%.3f") << " s";
  out << "\n";
  if (!result["error"].is_null()) {
    out << "  error: " << result["error"]["field"].get<std::string>() << ": "
        << result["error"]["rule"].get<std::string>() << "\n";
  }
  const json& body = result["result"];
  if (body.is_null()) return;
  const json& model = body["model"];
  out << "Model: G(q) = (" << FormatPolynomial(model["b"], model["nk"]) << ") / ("
      << FormatPolynomial(model["f"], 0) << "), Ts = " << Number(model["ts"].get<double>())
      << " s\n";
  if (body.contains("simulation")) PrintSimulation(body, out);
  if (body.contains("estimate")) PrintEstimate(body, out);
  if (body.contains("spectrum")) PrintDesign(body, out);
  if (body.contains("monte_carlo")) {
    if (body["monte_carlo"].contains("min_power")) PrintMinPower(body["monte_carlo"], out);
    else PrintMonteCarlo(model, body["monte_carlo"], out);
  }
  if (body.contains("advice")) PrintAdvice(body["advice"], out);
  if (body.contains("rounds") && body.contains("totals")) PrintCampaign(body, out);
  if (body.contains("preprocess") && body["preprocess"]["method"] != "none")
    out << "  data preprocessed: " << body["preprocess"]["method"].get<std::string>() << "\n";
  for (const json& warning : body.value("warnings", json::array()))
    out << "  warning: " << warning.get<std::string>() << "\n";
}

}  // namespace foid::client
