#include "client/plot/figures.h"

#include <cmath>
#include <cstdio>

#include "client/counted_noun.h"
#include "core/invalid_argument.h"

namespace foid::client {
namespace {

constexpr FigureKind kKinds[] = {FigureKind::kSpectrum, FigureKind::kSignal, FigureKind::kEllipses,
                                 FigureKind::kMape,     FigureKind::kPower,  FigureKind::kBode,
                                 FigureKind::kStep};

// "s^0.9", "2·s", "3" (sorted by the plant's own order, highest first as written).
std::string Side(const std::vector<FractionalTerm>& terms) {
  std::string text;
  for (auto term = terms.rbegin(); term != terms.rend(); ++term) {
    if (!text.empty()) text += term->coefficient < 0 ? " − " : " + ";
    const double magnitude = text.empty() ? term->coefficient : std::abs(term->coefficient);
    const bool unit = magnitude == 1.0 && term->order != 0.0;
    if (!unit) text += FormatNumber(magnitude);
    if (term->order != 0.0) {
      if (!unit) text += "·";
      text += term->order == 1.0 ? "s" : "s^" + FormatNumber(term->order);
    }
  }
  return text;
}

}  // namespace

const char* ToString(FigureKind kind) {
  switch (kind) {
    case FigureKind::kSpectrum: return "spectrum";
    case FigureKind::kSignal: return "signal";
    case FigureKind::kEllipses: return "ellipses";
    case FigureKind::kMape: return "mape";
    case FigureKind::kPower: return "power";
    case FigureKind::kBode: return "bode";
    case FigureKind::kStep: return "step";
  }
  return "?";
}

FigureKind FigureKindFromName(const std::string& name) {
  std::string names;
  for (FigureKind kind : kKinds) {
    if (name == ToString(kind)) return kind;
    names += std::string(names.empty() ? "" : ", ") + ToString(kind);
  }
  throw InvalidArgument("--what", "must be one of " + names + " (got '" + name + "')");
}

std::vector<FigureKind> AllFigureKinds() { return {std::begin(kKinds), std::end(kKinds)}; }

bool FigureApplies(FigureKind kind, const PlotInput& input) {
  const bool designed = !input.SolvedRows().empty();
  bool estimated = false;
  for (const DesignRow* row : input.SolvedRows()) estimated = estimated || !row->mape_percent.empty();
  switch (kind) {
    case FigureKind::kSpectrum:
    case FigureKind::kSignal: return designed;
    case FigureKind::kEllipses: return designed && input.free.size() >= 2;
    case FigureKind::kMape:
    case FigureKind::kPower: return estimated;
    case FigureKind::kBode:
    case FigureKind::kStep: return true;
  }
  return false;
}

Figure BuildFigure(FigureKind kind, const std::vector<PlotInput>& inputs, const FigureOptions& options) {
  Require(!inputs.empty(), "RESULT", "give at least one result");
  const bool several = kind == FigureKind::kMape || kind == FigureKind::kPower;
  Require(several || inputs.size() == 1, "RESULT",
          std::string("--what ") + ToString(kind) + " draws one result (only mape and power overlay several)");
  for (const PlotInput& input : inputs)
    Require(FigureApplies(kind, input), "--what",
            std::string(ToString(kind)) + " needs " +
                (kind == FigureKind::kMape || kind == FigureKind::kPower
                     ? "an experiment result (Monte-Carlo estimates)"
                     : kind == FigureKind::kEllipses ? "a design or experiment with two or more free parameters"
                                                     : "a design or experiment result") +
                ", and this is " + WithArticle(ToString(input.kind)) + " result");
  switch (kind) {
    case FigureKind::kSpectrum: return SpectrumFigure(inputs.front());
    case FigureKind::kSignal: return SignalFigure(inputs.front(), options);
    case FigureKind::kEllipses: return EllipsesFigure(inputs.front(), options);
    case FigureKind::kMape: return MapeFigure(inputs);
    case FigureKind::kPower: return PowerFigure(inputs);
    case FigureKind::kBode: return BodeFigure(inputs.front());
    case FigureKind::kStep: return StepFigure(inputs.front());
  }
  throw InvalidArgument("--what", "unknown figure");
}

std::string FormatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::string PlantLabel(const PlotInput& input) {
  return "G(s) = " + Side(input.setup.plant.numerator) + " / (" + Side(input.setup.plant.denominator) + ")";
}

std::vector<double> LogSpace(double low, double high, int count) {
  std::vector<double> points(count);
  const double step = std::log(high / low) / (count - 1);
  for (int k = 0; k < count; ++k) points[k] = low * std::exp(step * k);
  points.back() = high;
  return points;
}

void AlignPanel(GnuplotScript& script, double left, double right) {
  char margins[96];
  std::snprintf(margins, sizeof margins, "set lmargin at screen %g\nset rmargin at screen %g", left, right);
  script.Line(margins);
}

const DesignRow& SolvedRowAt(const PlotInput& input, const std::optional<double>& bound) {
  const std::vector<const DesignRow*> solved = input.SolvedRows();
  Require(!solved.empty(), "RESULT", "the result has no designed spectrum");
  if (!bound) return *solved.front();
  std::string bounds;
  for (const DesignRow* row : solved) {
    if (row->power_bound && *row->power_bound == *bound) return *row;
    bounds += (bounds.empty() ? "" : ", ") + (row->power_bound ? FormatNumber(*row->power_bound) : "none");
  }
  throw InvalidArgument("--bound", "must be one of the result's solved power bounds (" + bounds + "), not " +
                                       FormatNumber(*bound));
}

void StyleAxes(GnuplotScript& script, const std::string& title) {
  script.Line("set title " + GnuplotScript::Quote(title))
      .Line("set grid xtics ytics mxtics mytics lc rgb '#dddddd'")
      .Line("set key outside right top box")
      .Line("set border lw 1")
      .Line("set tics nomirror");
}

}  // namespace foid::client
