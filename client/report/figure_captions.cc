#include "client/report/figure_captions.h"

namespace foid::client {
namespace {

std::string Bounds(const PlotInput& input) {
  std::string bounds;
  for (const DesignRow* row : input.SolvedRows()) bounds += (bounds.empty() ? "" : ", ") + BoundLabel(*row);
  return bounds;
}

std::string FirstPair(const PlotInput& input) {
  return input.ParameterName(input.free.at(0)) + " and " + input.ParameterName(input.free.at(1));
}

std::string EstimateClause(const PlotInput& input, const std::string& what) {
  if (!input.identified) return "";
  return std::string(input.identified->fractional ? ", the fitted fractional plant k/(T s^α + 1)" : "") +
         ", and the " + what + " of the estimate θ̂ with a band of ±" +
         FormatNumber(kEstimateBandStandardDeviations) +
         " standard deviations (first-order propagation of Cov θ̂)";
}

// The signal a design ends in: its family, how it was made, and its bound.
std::string SignalCaption(const DesignRow& row, const PlotInput& input) {
  const std::optional<result::Signal>& signal = row.signal;
  const std::string type = signal ? ToString(signal->type) : "gaussian";
  std::string making = signal && signal->periodic
                           ? "period " + std::to_string(signal->periodic->period) + " samples after a lead-in of " +
                                 std::to_string(signal->periodic->lead_in)
                           : "seed " + std::to_string(signal && signal->gaussian ? signal->gaussian->seed
                                                                                 : input.signal_seed);
  std::string text = "The " + type + " input u(t) the design for " + BoundLabel(row) + " ends in (" + making +
                     ") and its instantaneous power (u(t) − u0)² with the sample mean";
  if (signal && signal->amplitude_bound) text += "; dashed: the amplitude bound u0 ± u_max";
  return text + ".";
}

}  // namespace

std::string FigureCaption(FigureKind kind, const PlotInput& input) {
  switch (kind) {
    case FigureKind::kSpectrum:
      return "Designed input spectrum Φu(ω) in (input units)² per rad/sample against ω in rad/s, up to the "
             "Nyquist frequency π/Ts, for " + Bounds(input) +
             ", with the periodogram of the signal each design ends in (points).";
    case FigureKind::kSignal:
      return SignalCaption(*input.SolvedRows().front(), input);
    case FigureKind::kEllipses:
      return "Identification set ε_SI against the application set Θapp in the plane of " + FirstPair(input) +
             ", with the Monte-Carlo estimates and θ₀, for " + Bounds(input) +
             (input.free.size() > 2 ? " (projections of the " + std::to_string(input.free.size()) +
                                          "-dimensional sets)"
                                    : "") + ".";
    case FigureKind::kMape:
      return "Mean absolute percentage error of each free parameter's Monte-Carlo estimates against the power "
             "bound δ.";
    case FigureKind::kPower:
      return "Largest instantaneous input power max u(t)² over all Monte-Carlo runs against the power bound δ, "
             "beside the line mean power = δ.";
    case FigureKind::kBode:
      return "Magnitude and phase of the exact fractional plant, its continuous ORA model and the discrete OE "
             "model at θ₀" + EstimateClause(input, "frequency response") + ".";
    case FigureKind::kStep:
      return "Unit-step responses of the exact fractional plant (Grünwald–Letnikov) and of its ORA model" +
             EstimateClause(input, "step response") + ".";
  }
  return "";
}

}  // namespace foid::client
