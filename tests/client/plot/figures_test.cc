// Each figure of `foid plot`, rendered by the real gnuplot from a real (small) experiment
// run in-process, read back from its SVG: the series drawn, their sizes, the axis labels and
// the ranges against the result's own numbers.

#include "client/plot/figures.h"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/client/plot/small_experiment.h"
#include "tests/client/plot/small_identification.h"
#include "tests/client/plot/svg_reader.h"
#include "tests/support/required_tool.h"
#include "core/simulation/input_realization.h"
#include "core/job/job_runner.h"
#include "core/job/job_spec.h"
#include "core/invalid_argument.h"
#include "client/plot/estimate_uncertainty.h"

namespace foid::client {
namespace {

using nlohmann::json;
using testing::HasText;
using testing::NumericTexts;
using testing::ReadGnuplotSvg;
using testing::SvgFigure;
using testing::SmallExperimentResult;

SvgFigure Draw(FigureKind kind, const std::vector<PlotInput>& inputs, const FigureOptions& options = {}) {
  const Figure figure = BuildFigure(kind, inputs, options);
  return ReadGnuplotSvg(RenderSvg(figure.script, figure.size));
}

class FiguresTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test_support::HaveProgram("gnuplot")) return testing::SkipOrFailWithoutGnuplot();
    ASSERT_EQ(SmallExperimentResult()["status"], "done");
    input_ = ReadPlotInput(SmallExperimentResult());
  }
  PlotInput input_;
};

TEST_F(FiguresTest, SpectrumDrawsOneCurvePerBoundOnALogFrequencyAxis) {
  const SvgFigure svg = Draw(FigureKind::kSpectrum, {input_});
  // Each bound's Φu, then the periodogram of the signal its row carries.
  ASSERT_EQ(svg.series.size(), 4u);
  EXPECT_EQ(svg.series[0].legend, "Φu(ω), δ = 1");
  EXPECT_EQ(svg.series[1].legend, "periodogram of the gaussian signal, δ = 1");
  EXPECT_EQ(svg.series[2].legend, "Φu(ω), δ = 100");
  EXPECT_EQ(svg.series[3].legend, "periodogram of the gaussian signal, δ = 100");
  for (int i : {0, 2}) EXPECT_GE(svg.series[i].line_points, 300);  // 400 ω, gaps at Φu = 0
  for (int i : {1, 3}) EXPECT_GE(svg.series[i].marks, 100);  // lines k = 1 … N/2 above 1e-300
  EXPECT_TRUE(HasText(svg, "ω (rad/s)"));
  EXPECT_TRUE(HasText(svg, "Φu(ω)"));
  // Φu(0) = Σ c over the design: the y ticks must reach past the larger design's peak.
  const double peak = SpectrumMaximum(input_.rows[1].c);
  const std::vector<double> ticks = NumericTexts(svg);
  EXPECT_GE(*std::max_element(ticks.begin(), ticks.end()), peak / 10.0);
}

// A multisine design under a bound: the signal panel draws u0 ± u_max, the spectrum the
// multisine's lines, which lie on Φu (checked in the data the script carries).
TEST_F(FiguresTest, AMultisineUnderABoundShowsTheBoundAndItsLinesOnTheSpectrum) {
  json spec = {{"kind", "design"}, {"plant", {{"alpha", 0.9}}}, {"samples", 500}, {"noise_variance", 0.1},
               {"model", {{"free", "numerator"}}},
               {"design", {{"objective", "A"}, {"signal", {{"type", "multisine"}, {"range", {0, 10}}}}}}};
  const PlotInput input = ReadPlotInput(RunJobJson(ParseJobSpec(spec)));
  const SvgFigure signal = Draw(FigureKind::kSignal, {input});
  EXPECT_TRUE(HasText(signal, "Input signal within u0 ± u_max = 5 ± 5 (dashed)"));
  EXPECT_EQ(signal.series.size(), 5u);  // u(t), the two bound lines; (u − u0)², mean power
  EXPECT_TRUE(HasText(signal, "(u(t) − u0)² (input units²)"));
  const SvgFigure spectrum = Draw(FigureKind::kSpectrum, {input});
  ASSERT_EQ(spectrum.series.size(), 2u);
  EXPECT_EQ(spectrum.series[1].legend, "periodogram of the multisine signal, no power bound");
  const Figure figure = BuildFigure(FigureKind::kSpectrum, {input}, {});
  const std::string& script = figure.script.text();
  EXPECT_NE(script.find("$spectrum0_periodogram"), std::string::npos);
}

TEST_F(FiguresTest, SignalDrawsTheRealizedInputAndItsPower) {
  FigureOptions options;
  options.power_bound = 100.0;
  const SvgFigure svg = Draw(FigureKind::kSignal, {input_}, options);
  ASSERT_EQ(svg.series.size(), 3u);  // u(t); u(t)² and the mean-power line
  EXPECT_EQ(svg.series[0].legend, "");  // one series: its panel's title and y label name it
  EXPECT_GE(svg.series[0].line_points, 300);  // one step per sample
  EXPECT_TRUE(HasText(svg, "u(t) (input units)"));
  EXPECT_EQ(svg.series[1].legend, "u(t)²");
  EXPECT_TRUE(HasText(svg, "t (s)"));
  EXPECT_TRUE(HasText(svg, "δ = 100"));
  options.power_bound = 5.0;
  EXPECT_THROW(Draw(FigureKind::kSignal, {input_}, options), InvalidArgument);
}

TEST_F(FiguresTest, EllipsesDrawBothSetsAndEveryEstimatePerBound) {
  const SvgFigure svg = Draw(FigureKind::kEllipses, {input_});
  // Two panels (a, b), each: Θapp, ε_SI, the estimates, θ0. Every count includes the key's
  // sample of the series: a line of two vertices, or one mark.
  ASSERT_EQ(svg.series.size(), 8u);
  for (int panel = 0; panel < 2; ++panel) {
    const auto* s = &svg.series[4 * panel];
    EXPECT_EQ(s[0].legend, "Θapp (γ = 100)");
    EXPECT_EQ(s[0].line_points, 181 + 2);
    EXPECT_EQ(s[1].legend, "ε_SI (95 %)");
    EXPECT_EQ(s[1].line_points, 181 + 2);
    EXPECT_EQ(s[2].legend, "12 Monte-Carlo estimates");
    EXPECT_EQ(s[2].marks, 12 + 1);
    EXPECT_EQ(s[3].legend, "θ₀");
  }
  EXPECT_TRUE(HasText(svg, "b₀ (dimensionless)"));
  EXPECT_TRUE(HasText(svg, "projected from 4 free parameters"));
  FigureOptions options;
  options.parameters = std::pair<int, int>{2, 3};
  EXPECT_TRUE(HasText(Draw(FigureKind::kEllipses, {input_}, options), "f₂ (dimensionless)"));
  options.parameters = std::pair<int, int>{0, 4};
  EXPECT_THROW(Draw(FigureKind::kEllipses, {input_}, options), InvalidArgument);
}

// The numbers of data block `name` in a script, row by row.
std::vector<std::vector<double>> BlockRows(const std::string& script, const std::string& name) {
  std::vector<std::vector<double>> rows;
  const std::size_t start = script.find("$" + name + " << EOD\n");
  if (start == std::string::npos) return rows;
  std::istringstream lines(script.substr(start, script.find("EOD\n", start + name.size() + 8) - start));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) {
    std::istringstream numbers(line);
    rows.emplace_back();
    for (double x; numbers >> x;) rows.back().push_back(x);
  }
  return rows;
}

// Every panel's axes hold both sets: at δ = 1 for α = 1.1 the ε_SI tip ran off the axes.
TEST_F(FiguresTest, EllipsesAxesHoldBothSetsAndTheEstimates) {
  const std::string script = BuildFigure(FigureKind::kEllipses, {input_}, {}).script.text();
  std::size_t at = 0;
  for (int panel = 0; panel < 2; ++panel) {
    double x_low, x_high, y_low, y_high;
    at = script.find("set xrange [", at);
    ASSERT_NE(at, std::string::npos) << panel;
    ASSERT_EQ(std::sscanf(script.c_str() + at, "set xrange [%lf:%lf]\nset yrange [%lf:%lf]", &x_low, &x_high,
                          &y_low, &y_high), 4);
    ++at;
    std::vector<std::vector<double>> points = BlockRows(script, "identification" + std::to_string(panel));
    ASSERT_EQ(points.size(), 181u);
    for (const auto& p : BlockRows(script, "application")) points.push_back(p);
    for (const auto& p : BlockRows(script, "estimates" + std::to_string(panel))) points.push_back(p);
    // Inside with room to spare: 6 % of the span on each side.
    const double x_room = 0.05 * (x_high - x_low), y_room = 0.05 * (y_high - y_low);
    for (const auto& p : points) {
      EXPECT_GT(p[0], x_low + x_room) << panel;
      EXPECT_LT(p[0], x_high - x_room) << panel;
      EXPECT_GT(p[1], y_low + y_room) << panel;
      EXPECT_LT(p[1], y_high - y_room) << panel;
    }
  }
}

// One panel: the title in two lines on a canvas wide enough for the longer (0.6 em a
// character at 14 px is a generous sans-serif average).
TEST_F(FiguresTest, SinglePanelEllipsesTitleFits) {
  PlotInput one = input_;
  one.rows.resize(1);
  const Figure figure = BuildFigure(FigureKind::kEllipses, {one}, {});
  const SvgFigure svg = ReadGnuplotSvg(RenderSvg(figure.script, figure.size));
  const std::string first = "Identification set ε_SI (95 %) inside Θapp (γ = 100)";
  const std::string second = "θ = (b₀, b₁), G(s) = 1 / (s^1.1 + 1), projected from 4 free parameters";
  EXPECT_TRUE(HasText(svg, first));
  EXPECT_TRUE(HasText(svg, second));
  std::size_t characters = 0;
  for (const char c : second) characters += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  EXPECT_GE(figure.size.width, 0.6 * 14 * static_cast<double>(characters));
}

TEST_F(FiguresTest, SignalPanelsShareTheirLeftAndRightEdges) {
  const SvgFigure svg = Draw(FigureKind::kSignal, {input_});
  ASSERT_EQ(svg.series.size(), 3u);
  // u(t) and u(t)² both span t = 0 … (N−1)Ts: their drawn extents are the panels' widths.
  EXPECT_NEAR(svg.series[0].x_min, svg.series[1].x_min, 1.0);
  EXPECT_NEAR(svg.series[0].x_max, svg.series[1].x_max, 1.0);
}

TEST_F(FiguresTest, SpectrumAxisHasTheUnitOfTheTextReportAndExport) {
  const SvgFigure svg = Draw(FigureKind::kSpectrum, {input_});
  EXPECT_TRUE(HasText(svg, "Φu(ω) ((input units)² per rad/sample)"));
  EXPECT_TRUE(HasText(svg, "ω (rad/s)"));
}

// Eight overlaid lines told apart without colour: no two share both dash and symbol.
TEST_F(FiguresTest, MapeOverlayDiffersInDashAndSymbolNotOnlyColour) {
  const SvgFigure svg = Draw(FigureKind::kMape, {input_, input_});
  ASSERT_EQ(svg.series.size(), 8u);
  std::set<std::pair<std::string, std::string>> styles;
  std::set<std::string> marks, dashes;
  for (const auto& series : svg.series) {
    EXPECT_FALSE(series.mark.empty()) << series.legend;
    styles.insert({series.dash, series.mark});
    marks.insert(series.mark);
    dashes.insert(series.dash);
  }
  EXPECT_EQ(styles.size(), 8u);
  EXPECT_EQ(marks.size(), 4u);   // one symbol per parameter
  EXPECT_EQ(dashes.size(), 2u);  // one dash pattern per result
}

TEST_F(FiguresTest, MapeDrawsOneLinePerParameterAndResult) {
  const SvgFigure one = Draw(FigureKind::kMape, {input_});
  ASSERT_EQ(one.series.size(), 4u);
  EXPECT_EQ(one.series[0].legend, "MAPE of b₀");
  EXPECT_EQ(one.series[3].legend, "MAPE of f₂");
  for (const auto& series : one.series) EXPECT_EQ(series.marks, 2 + 1);  // δ = 1, 100 and the key
  const std::vector<double> ticks = NumericTexts(one);
  double low = 1e300, high = 0.0;
  for (const DesignRow& row : input_.rows)
    for (double m : row.mape_percent) low = std::min(low, m), high = std::max(high, m);
  EXPECT_LE(*std::min_element(ticks.begin(), ticks.end()), low);  // the y axis spans the data
  EXPECT_GE(*std::max_element(ticks.begin(), ticks.end()), high);
  EXPECT_TRUE(HasText(one, "(%)"));
  const SvgFigure two = Draw(FigureKind::kMape, {input_, input_});
  EXPECT_EQ(two.series.size(), 8u);
  EXPECT_NE(two.series[0].legend.find("G(s) = 1 / (s^1.1 + 1)"), std::string::npos);
}

TEST_F(FiguresTest, PowerDrawsThePeakAgainstTheBound) {
  const SvgFigure svg = Draw(FigureKind::kPower, {input_});
  ASSERT_EQ(svg.series.size(), 2u);
  EXPECT_EQ(svg.series[0].legend, "max u(t)² over all runs");
  EXPECT_EQ(svg.series[0].marks, 2 + 1);  // δ = 1, 100 and the key
  EXPECT_EQ(svg.series[1].legend, "mean power = δ");
  EXPECT_TRUE(HasText(svg, "power bound δ"));
}

TEST_F(FiguresTest, BodeAndStepCompareTheModelWithTheExactPlant) {
  const SvgFigure bode = Draw(FigureKind::kBode, {input_});
  ASSERT_EQ(bode.series.size(), 6u);  // exact, ORA, OE in each of two panels
  // One key for both panels, drawn with the phase panel's series.
  EXPECT_EQ(bode.series[0].legend, "");
  EXPECT_EQ(bode.series[3].legend, "exact G(s) = 1 / (s^1.1 + 1)");
  EXPECT_EQ(bode.series[4].legend, "continuous model (ORA, 1 pair on [0.1, 100] rad/s)");
  EXPECT_GE(bode.series[0].line_points, 400);
  EXPECT_TRUE(HasText(bode, "|G(jω)| (dB)"));
  EXPECT_TRUE(HasText(bode, "arg G(jω) (degrees)"));
  const SvgFigure step = Draw(FigureKind::kStep, {input_});
  ASSERT_EQ(step.series.size(), 3u);  // exact, model, and the spec's 4-pair simulated plant
  EXPECT_EQ(step.series[2].legend, "simulated plant (ORA, 4 pairs on [0.001, 1000] rad/s)");
  EXPECT_GE(step.series[1].line_points, 300);
}

// An identify result draws θ̂'s model with its ±3 sd band beside the nominal θ0 model: the
// figure is not the nominal one alone, and the band's edges lie 3 sd from θ̂'s curve.
TEST(IdentifyFigures, BodeAndStepDrawTheEstimateWithItsBand) {
  if (!test_support::HaveProgram("gnuplot")) return testing::SkipOrFailWithoutGnuplot();
  const PlotInput input = ReadPlotInput(testing::SmallIdentificationResult());
  ASSERT_TRUE(input.identified.has_value());
  PlotInput nominal = input;
  nominal.identified.reset();
  for (FigureKind kind : {FigureKind::kBode, FigureKind::kStep}) {
    const Figure with = BuildFigure(kind, {input}, {});
    const Figure without = BuildFigure(kind, {nominal}, {});
    EXPECT_NE(RenderSvg(with.script, with.size), RenderSvg(without.script, without.size)) << ToString(kind);
  }
  const SvgFigure bode = Draw(FigureKind::kBode, {input});
  ASSERT_EQ(bode.series.size(), 10u);  // per panel: band, exact, ORA, θ0's OE, θ̂'s OE
  EXPECT_EQ(bode.series[5].legend, "θ̂ ± 3 sd (delta method, from Cov θ̂)");  // the phase panel's key
  EXPECT_EQ(bode.series[8].legend, "nominal θ₀: discrete OE model (ZOH, Ts = 0.05 s)");
  EXPECT_EQ(bode.series[9].legend, "estimate θ̂: discrete OE model (fit 94.5 %)");
  EXPECT_GE(bode.series[4].line_points, 300);  // ω below the Nyquist frequency 62.8 rad/s
  EXPECT_GE(bode.series[9].line_points, 300);
  const SvgFigure step = Draw(FigureKind::kStep, {input});
  ASSERT_EQ(step.series.size(), 4u);  // band, exact, θ0's model, θ̂'s model
  EXPECT_EQ(step.series[0].legend, "θ̂ ± 3 sd (delta method, from Cov θ̂)");
  EXPECT_EQ(step.series[3].legend, "estimate θ̂: discrete OE model (fit 94.5 %)");
  EXPECT_GE(step.series[3].line_points, 499);
  // The band's data: 3 sd either side of θ̂'s step response at every sample.
  const StepResponseSpread spread = StepResponseOf(*input.identified, input.samples);
  const std::string script = BuildFigure(FigureKind::kStep, {input}, {}).script.text();
  char row[160];
  std::snprintf(row, sizeof row, "%.10g %.10g %.10g\n", spread.response[200],
                spread.response[200] - 3.0 * spread.sd[200], spread.response[200] + 3.0 * spread.sd[200]);
  EXPECT_NE(script.find(row), std::string::npos) << row;
  EXPECT_GT(spread.sd[200], 0.0);
}

// With the direct fit of k, T, α the figures draw the fitted fractional plant too.
TEST(IdentifyFigures, BodeAndStepDrawTheFractionalFit) {
  if (!test_support::HaveProgram("gnuplot")) return testing::SkipOrFailWithoutGnuplot();
  const PlotInput input = ReadPlotInput(testing::SmallFractionalIdentificationResult());
  ASSERT_TRUE(input.identified && input.identified->fractional);
  const FractionalFitEstimate& fit = *input.identified->fractional;
  char label[160];
  std::snprintf(label, sizeof label, "fractional fit k/(T s^α + 1): k = %.4g, T = %.4g s, α = %.4g", fit.gain,
                fit.time_constant_s, fit.alpha);
  const SvgFigure bode = Draw(FigureKind::kBode, {input});
  ASSERT_EQ(bode.series.size(), 12u);  // per panel: band, exact, ORA, θ0's OE, the fit, θ̂'s OE
  EXPECT_EQ(bode.series[10].legend, label);
  EXPECT_GE(bode.series[4].line_points, 400);  // the fit over the whole ω grid, past Nyquist
  const SvgFigure step = Draw(FigureKind::kStep, {input});
  ASSERT_EQ(step.series.size(), 5u);
  EXPECT_EQ(step.series[3].legend, label);
  EXPECT_GE(step.series[3].line_points, 500);
}

TEST(IdentifyFigures, RefusalNamesTheResultKindWithItsArticle) {
  const PlotInput input = ReadPlotInput(testing::SmallIdentificationResult());
  try {
    BuildFigure(FigureKind::kSpectrum, {input}, {});
    ADD_FAILURE() << "an identify result has no spectrum";
  } catch (const InvalidArgument& error) {
    EXPECT_STREQ(error.what(), "--what: spectrum needs a design or experiment result, and this is an identify result");
  }
}

TEST_F(FiguresTest, RefusesFiguresTheResultCannotGive) {
  PlotInput design = input_;
  for (DesignRow& row : design.rows) row.mape_percent.clear();
  EXPECT_THROW(Draw(FigureKind::kMape, {design}), InvalidArgument);
  EXPECT_THROW(Draw(FigureKind::kBode, {input_, input_}), InvalidArgument);
  EXPECT_THROW(FigureKindFromName("nyquist"), InvalidArgument);
}

}  // namespace
}  // namespace foid::client
