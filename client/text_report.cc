#include "client/text_report.h"

#include "client/advice_report.h"
#include "client/campaign_report.h"
#include "client/counted_noun.h"
#include "client/min_power_report.h"
#include "client/parameter_names.h"
#include "client/robust_report.h"
#include "client/signal_report.h"
#include "client/number_text.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>
#include <variant>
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

std::string Number(double value, const char* format = "%.6g") { return NumberText(value, format); }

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

std::string List(const std::vector<double>& values) {
  std::string text;
  for (const double value : values) {
    if (!text.empty()) text += ", ";
    text += Number(value);
  }
  return text.empty() ? "none" : text;
}

double MeanSquare(const std::vector<double>& values) {
  double sum = 0.0;
  for (double value : values) sum += value * value;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

void PrintSimulation(const result::Simulation& simulation, std::ostream& out) {
  const result::SimulationSolver& solver = simulation.solver;
  out << "Simulated " << CountedNoun(static_cast<long long>(simulation.u.size()), "sample")
      << " over " << Number(simulation.t.empty() ? 0.0 : simulation.t.back()) << " s ("
      << simulation.plant_states << "-state plant, solver " << solver.name << ", "
      << CountedNoun(solver.steps, "internal step") << ")\n";
  out << "  input mean square:  " << Number(MeanSquare(simulation.u)) << " (input units)^2\n";
  out << "  output mean square: " << Number(MeanSquare(simulation.y))
      << " (output units)^2, noise variance " << Number(simulation.noise_variance) << "\n";
  if (!solver.succeeded) out << "  FAILED: " << solver.message << "\n";
}

// How a structure-only fit started (model.structure): ARX → SRIV → PEM with each loss.
void PrintInitialization(const result::Estimate& estimate, std::ostream& out) {
  const result::Initialization& start = *estimate.initialization;
  out << "  started from the data alone (" << start.method << "): ARX loss "
      << Number(start.arx.loss) << ", SRIV (" << start.instrumental_iterations
      << (start.instrumental_iterations == 1 ? " pass" : " passes") << ") loss "
      << Number(start.instrumental.loss) << ", PEM loss " << Number(estimate.loss)
      << " (output units)^2" << (start.stabilized ? "; unstable roots were reflected" : "")
      << "\n";
}

std::string BandText(const result::Ora& ora) {
  if (ora.band.size() != 2) return "[]";
  return "[" + Number(ora.band[0]) + ", " + Number(ora.band[1]) + "]";
}

// The direct fit of k/(T s^α + 1) (identification.estimate), each value ± σ, and the bias
// that the model's ORA puts on it.
void PrintFractionalFit(const result::FractionalEstimate& fit, std::ostream& out) {
  const result::OraBias& bias = fit.ora_bias;
  out << "Fractional fit of k/(T s^alpha + 1) (model ORA "
      << CountedNoun(fit.model_ora.pairs, "pair") << " on " << BandText(fit.model_ora)
      << " rad/s): " << ToString(fit.status) << " after "
      << CountedNoun(fit.iterations, "iteration") << "\n";
  using Parameters = result::FractionalParameters;
  struct Row {
    double Parameters::*value;
    const char* label;
    const char* unit;
  };
  constexpr Row kRows[] = {{&Parameters::gain, "gain k         ", ""},
                           {&Parameters::time_constant, "time constant T", " s"},
                           {&Parameters::alpha, "order alpha    ", ""}};
  for (const Row& row : kRows) {
    out << "  " << row.label << " = " << Number(fit.parameters.*row.value) << " +- "
        << Number(fit.standard_deviation.*row.value, "%.3g") << row.unit << "   (ORA bias "
        << Number(bias.bias.*row.value, "%+.3g") << row.unit << ")\n";
  }
  out << "  loss V = " << Number(fit.loss) << " (output units)^2, noise variance "
      << Number(fit.noise_variance) << "; bias measured against a " << bias.reference_ora.pairs
      << "-pair ORA on " << BandText(bias.reference_ora) << " rad/s\n";
  if (bias.at_integer_order) {
    out << "  warning: alpha settled at an integer order, where the ORA model is exact; the bias\n"
           "  estimate cannot see a coarse ORA there (try more model_ora pairs or a wider band)\n";
  }
}

void PrintEstimate(const result::Model& model, const result::Estimate& estimate,
                   std::ostream& out) {
  out << "OE identification: " << ToString(estimate.status) << " after "
      << CountedNoun(estimate.iterations, "iteration") << "\n";
  // A structure-only fit has no nominal model: its θ0 is where the data put the start.
  out << "  " << PadRight("parameter", kParameterColumn) << " "
      << PadLeft(estimate.initialization ? "SRIV start θ0" : "nominal θ0", 14) << " "
      << PadLeft("estimate θ̂", 14) << " " << PadLeft("std. dev.", 14) << "\n";
  const int nb = static_cast<int>(model.oe.b.size());
  for (std::size_t i = 0; i < estimate.theta.size(); ++i) {
    const int index = static_cast<int>(i);
    std::string sd = "(fixed)";
    for (std::size_t k = 0; k < estimate.free.size() && k < estimate.standard_deviation.size(); ++k) {
      if (estimate.free[k] == index) sd = Number(estimate.standard_deviation[k], "%.3g");
    }
    const double nominal = i < model.theta0.size() ? model.theta0[i] : 0.0;
    char numbers[96];
    std::snprintf(numbers, sizeof numbers, " %14.6g %14.6g %14s\n", nominal, estimate.theta[i],
                  sd.c_str());
    out << "  " << PadRight(IndexedParameterName(index, nb), kParameterColumn) << numbers;
  }
  out << "  G(q) = (" << FormatPolynomial(estimate.oe.b, estimate.oe.nk) << ") / ("
      << FormatPolynomial(estimate.oe.f, 0) << ")\n";
  out << "  loss V_N = " << Number(estimate.loss)
      << " (output units)^2, noise variance estimate " << Number(estimate.noise_variance)
      << ", fit " << Number(estimate.fit, "%.2f") << " %\n";
  if (estimate.initialization) PrintInitialization(estimate, out);
  if (estimate.fractional) PrintFractionalFit(*estimate.fractional, out);
}

std::string ApplicationText(const std::optional<result::Application>& application) {
  if (!application) return "not checked";
  return std::string(application->check.satisfied ? "satisfied" : "NOT satisfied") +
         " (margin " + Number(application->check.margin, "%+.3g") + ")";
}

// What core/design/input_design.h's objective_value is for each objective, M(c) being the
// per-sample information matrix and N the samples.
std::string ObjectiveQuantity(DesignObjective objective) {
  switch (objective) {
    case DesignObjective::kAOptimal: return "tr M⁻¹/N (A-optimal, minimized)";
    case DesignObjective::kDOptimal: return "log det M (D-optimal, maximized)";
    case DesignObjective::kEOptimal: return "λmin M (E-optimal, maximized)";
    case DesignObjective::kMinPower: return "input power c0 (least costly, minimized)";
  }
  return ToString(objective);
}

void PrintDesign(const DesignResult& design, std::ostream& out) {
  const result::Solver& solver = design.solver;
  out << "Input design (" << ToString(design.objective.name) << "): " << ToString(solver.status)
      << ", " << solver.name << " " << CountedNoun(solver.iterations, "iteration") << ", "
      << Number(solver.seconds * 1e3, "%.1f") << " ms\n";
  if (!design.Solved()) {
    out << "  no design: " << solver.message << "\n";
    return;
  }
  out << "  input power c0 = " << Number(design.spectrum.power)
      << " (input units)^2, max spectrum " << Number(design.spectrum.max)
      << " (input units)^2 per rad/sample\n";
  out << "  objective: " << ObjectiveQuantity(design.objective.name) << " = "
      << NumberText(design.objective.value) << "\n";
  out << "  application set: " << ApplicationText(design.application);
  if (design.application) {
    out << "; least power for this spectrum shape "
        << Number(design.application->check.power_needed) << " (input units)^2";
  }
  out << "\n";
  if (design.signal) PrintSignalSummary(*design.signal, out);
  out << "  c = [" << List(design.spectrum.c) << "]\n";
  if (design.robust) PrintRobustDesign(*design.robust, out);
}

std::string PowerBoundText(const std::optional<double>& bound) {
  return bound ? Number(*bound) : "-";
}

void PrintMonteCarlo(const result::Model& model, const result::MonteCarlo& monte_carlo,
                     std::ostream& out) {
  out << "Monte-Carlo: " << CountedNoun(monte_carlo.runs, "run") << " per power bound (seed "
      << monte_carlo.seed << "), simulated plant with "
      << CountedNoun(monte_carlo.plant_states, "state") << "\n";
  const int nb = static_cast<int>(model.oe.b.size());
  // Every column has one width for its header and its cells, counted in what a terminal
  // shows (δ, Θ, ε and ⊂ are one column each but 2–3 bytes).
  constexpr std::size_t kBound = 13, kMape = 13, kInside = 11, kApplication = 34;
  out << "  " << PadRight("power bound δ", kBound);
  for (int index : model.free) out << PadLeft(ParameterName(index, nb) + " MAPE (%)", kMape);
  out << "  " << PadLeft("inside Θapp", kInside) << "  " << PadRight("ε_SI ⊂ Θapp", kApplication)
      << "  max u(t)^2\n";
  for (const result::ExperimentRow& row : monte_carlo.table) {
    out << "  " << PadRight(PowerBoundText(row.power_bound), kBound);
    if (!row.statistics) {
      out << "  design failed: " << (row.error ? row.error->rule : std::string("no statistics"))
          << "\n";
      continue;
    }
    for (const double value : row.statistics->mape) out << PadLeft(Number(value, "%.3f"), kMape);
    out << "  " << PadLeft(Number(row.statistics->inside_share * 100.0, "%.0f") + " %", kInside)
        << "  "
        << PadRight(ApplicationText(row.design ? row.design->application : std::nullopt),
                    kApplication)
        << "  " << Number(row.statistics->max_instantaneous_power, "%.4g") << "\n";
  }
  // A periodic or amplitude-limited signal is the same in every run: what each row played.
  for (const result::ExperimentRow& row : monte_carlo.table) {
    if (!row.signal) continue;
    if (row.signal->type == SignalFamily::kGaussian && !row.signal->amplitude_bound) continue;
    out << "  power bound " << PowerBoundText(row.power_bound) << ":\n";
    PrintSignalSummary(*row.signal, out);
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

void PrintJobResult(const JobResult& job, std::ostream& out) {
  out << "Job " << ToString(job.kind) << ": " << ToString(job.status);
  if (job.job) out << " (job " << *job.job << ")";
  if (job.timing) out << " in " << Number(job.timing->seconds, "%.3f") << " s";
  out << "\n";
  if (job.error) out << "  error: " << job.error->field << ": " << job.error->rule << "\n";
  if (!job.result) return;
  const result::OePolynomials& model = ModelOf(*job.result).oe;
  out << "Model: G(q) = (" << FormatPolynomial(model.b, model.nk) << ") / ("
      << FormatPolynomial(model.f, 0) << "), Ts = " << Number(model.ts) << " s\n";
  std::visit(
      [&out](const auto& kind_result) {
        using Kind = std::decay_t<decltype(kind_result)>;
        if constexpr (std::is_same_v<Kind, SimulateResult>) {
          PrintSimulation(kind_result.simulation, out);
        } else if constexpr (std::is_same_v<Kind, IdentifyResult>) {
          PrintEstimate(kind_result.model, kind_result.estimate, out);
          if (kind_result.preprocess.method != "none")
            out << "  data preprocessed: " << kind_result.preprocess.method << "\n";
          for (const std::string& warning : kind_result.warnings)
            out << "  warning: " << warning << "\n";
        } else if constexpr (std::is_same_v<Kind, DesignJobResult>) {
          PrintDesign(kind_result.design, out);
        } else if constexpr (std::is_same_v<Kind, ExperimentResult>) {
          if (kind_result.monte_carlo.min_power) PrintMinPower(kind_result.monte_carlo, out);
          else PrintMonteCarlo(kind_result.model, kind_result.monte_carlo, out);
        } else if constexpr (std::is_same_v<Kind, AdviseResult>) {
          // A failed advise holds the design it needed and no advice; its error says why.
          if (kind_result.advice) PrintAdvice(*kind_result.advice, out);
        } else {
          static_assert(std::is_same_v<Kind, CampaignResult>);
          PrintCampaign(kind_result, out);
        }
      },
      *job.result);
}

}  // namespace foid::client
