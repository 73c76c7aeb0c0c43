// `foid report`'s page, built from a real (small) experiment with the real gnuplot, checked
// as text (self-contained, every figure inline) and opened in headless Chromium: no console
// errors, and a screenshot whose coloured pixels (only the figures' series are coloured; the
// tables are black on white and grey) show that the figures render.

#include "client/report/html_report.h"

#include "client/plot/figures.h"

#include <png.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <cstdio>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/client/plot/small_experiment.h"
#include "tests/client/plot/small_identification.h"
#include "tests/support/headless_chromium.h"
#include "tests/support/required_tool.h"
#include "tests/support/temp_directory.h"

namespace foid::client {
namespace {

using testing::SmallExperimentResult;

int Count(const std::string& text, const std::string& what) {
  int count = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

// Pixels whose channels differ by more than 60: saturated colour, not black, grey or white.
long ColouredPixels(const std::filesystem::path& png) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, png.c_str())) return -1;
  image.format = PNG_FORMAT_RGB;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) return -1;
  long coloured = 0;
  for (std::size_t k = 0; k + 2 < pixels.size(); k += 3) {
    const int high = std::max({pixels[k], pixels[k + 1], pixels[k + 2]});
    const int low = std::min({pixels[k], pixels[k + 1], pixels[k + 2]});
    coloured += high - low > 60;
  }
  return coloured;
}

class HtmlReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test_support::HaveProgram("gnuplot")) return testing::SkipOrFailWithoutGnuplot();
    ASSERT_EQ(SmallExperimentResult()["status"], "done");
    // One page for all the tests: it takes seven gnuplot runs.
    static const JobResult job = JobResultFromJson(SmallExperimentResult());
    static const std::string html = HtmlReport(job, ReadPlotInput(job));
    html_ = html;
  }
  std::string html_;
};

TEST_F(HtmlReportTest, IsOneSelfContainedPageWithEveryFigureInline) {
  EXPECT_EQ(Count(html_, "<svg"), 7);  // spectrum, signal, ellipses, mape, power, bode, step
  EXPECT_EQ(Count(html_, "<figure"), 7);
  EXPECT_EQ(Count(html_, "<?xml"), 0);
  for (const char* external : {"<script", " src=", "href=\"http", "href='http", "url(http", "<link"})
    EXPECT_EQ(Count(html_, external), 0) << external;
  // Ids stay unique although every gnuplot SVG defines the same symbols.
  const std::regex id(R"re(\bid=['"]([^'"]+)['"])re");
  std::set<std::string> ids;
  for (std::sregex_iterator m(html_.begin(), html_.end(), id), end; m != end; ++m)
    EXPECT_TRUE(ids.insert((*m)[1].str()).second) << "duplicate id " << (*m)[1].str();
  for (const char* section : {"<h2>Setup</h2>", "<h2>Results</h2>", "<h2>Figures</h2>", "<h2>Solver diagnostics</h2>"})
    EXPECT_EQ(Count(html_, section), 1) << section;
  EXPECT_EQ(Count(html_, "G(s) = 1 / (s^1.1 + 1)") > 0, true);
  // δ = 100: its row of the results and its two of the solver table (the attempt, the outcome).
  EXPECT_EQ(Count(html_, "<td>δ = 100</td>"), 3);
}

// An identify job's page shows its product, θ̂ with standard deviations, fit and loss (and
// the fractional k, T, α), and none of the design's setup lines, which mean nothing here.
TEST(HtmlReport, IdentifyPageShowsTheEstimateAndNoDesignSetup) {
  if (!test_support::HaveProgram("gnuplot")) return testing::SkipOrFailWithoutGnuplot();
  const nlohmann::json& document = testing::SmallFractionalIdentificationResult();
  ASSERT_EQ(document["status"], "done");
  const JobResult job = JobResultFromJson(document);
  const std::string html = HtmlReport(job, ReadPlotInput(job));
  const nlohmann::json& estimate = document["result"]["estimate"];
  EXPECT_EQ(Count(html, "<h2>Identified model</h2>"), 1);
  for (int i = 0; i < 2; ++i) {
    const std::string row = "<td>θ" + std::to_string(i + 1) + " (b" + (i == 0 ? "₀" : "₁") + ")</td><td>" +
                            FormatNumber(document["result"]["model"]["theta0"][i].get<double>()) + "</td><td>" +
                            FormatNumber(estimate["theta"][i].get<double>()) + "</td><td>" +
                            FormatNumber(estimate["standard_deviation"][i].get<double>()) + "</td>";
    EXPECT_EQ(Count(html, row), 1) << row;
  }
  EXPECT_EQ(Count(html, "<td>(fixed)</td>"), 1);  // f1
  char fit[64];
  std::snprintf(fit, sizeof fit, "<tr><th>fit</th><td>%.2f %%</td></tr>", estimate["fit"].get<double>());
  EXPECT_EQ(Count(html, fit), 1) << fit;
  EXPECT_EQ(Count(html, "<tr><th>loss V_N(θ̂)</th><td>" + FormatNumber(estimate["loss"].get<double>()) +
                            " (output units²)</td></tr>"), 1);
  EXPECT_EQ(Count(html, "<td>order α</td><td>" + FormatNumber(estimate["fractional"]["alpha"].get<double>()) +
                            "</td>"), 1);
  for (const char* design_only : {"noise variance λ₀", "γ (allowed", "confidence of ε_SI", "simulated plant ORA",
                                  "<h2>Results</h2>", "<h2>Solver diagnostics</h2>"})
    EXPECT_EQ(Count(html, design_only), 0) << design_only;
  EXPECT_EQ(Count(html, "<svg"), 2);  // bode and step
  EXPECT_EQ(Count(html, "estimate θ̂: discrete OE model"), 2);
  EXPECT_EQ(Count(html, "<figcaption>Magnitude and phase of the exact fractional plant, its continuous ORA model and "
                        "the discrete OE model at θ₀, the fitted fractional plant k/(T s^α + 1), and the frequency "
                        "response of the estimate θ̂ with a band of ±3 standard deviations (first-order "
                        "propagation of Cov θ̂).<br><code>foid plot RESULT --what bode</code></figcaption>"), 1);
}

TEST_F(HtmlReportTest, KeepsTheDesignSetupAndSaysWhatEachFigureShows) {
  for (const char* line : {"<tr><th>noise variance λ₀</th><td>0.1 (output units²)</td></tr>",
                           "<tr><th>γ (allowed degradation 1/γ)</th><td>100</td></tr>",
                           "<tr><th>confidence of ε_SI</th><td>95 %</td></tr>"})
    EXPECT_EQ(Count(html_, line), 1) << line;
  EXPECT_EQ(Count(html_, "<figcaption>foid plot"), 0);
  EXPECT_EQ(Count(html_, "<figcaption>Designed input spectrum Φu(ω) in (input units)² per rad/sample against ω "
                         "in rad/s, up to the Nyquist frequency π/Ts, for δ = 1, δ = 100, with the periodogram "
                         "of the signal each design ends in (points)."), 1);
  EXPECT_EQ(Count(html_, "<figcaption>The gaussian input u(t) the design for δ = 1 ends in (seed 1) and its "
                         "instantaneous power (u(t) − u0)² with the sample mean."), 1);
  EXPECT_EQ(Count(html_, "<figcaption>Identification set ε_SI against the application set Θapp in the plane of "
                         "b₀ and b₁, with the Monte-Carlo estimates and θ₀, for δ = 1, δ = 100 (projections of "
                         "the 4-dimensional sets).<br><code>foid plot RESULT --what ellipses</code>"), 1);
  EXPECT_EQ(Count(html_, "<figcaption>"), 7);
}

TEST(HtmlReport, EscapesTextFromTheResult) {
  EXPECT_EQ(EscapeHtml("<b>&'\""), "&lt;b&gt;&amp;&#39;&quot;");
}

TEST_F(HtmlReportTest, OpensInHeadlessChromiumWithoutConsoleErrorsAndShowsTheFigures) {
  if (!test_support::HaveProgram("chromium")) {
    return test_support::SkipOrFailWithoutTool("chromium", "not installed (Debian: chromium)");
  }
  const test_support::TempDirectory directory("foid-report");

  // The probe itself sees an error and a missing file, so the checks below can fail.
  using test_support::ProbePage;
  const nlohmann::json control = ProbePage(
      "<!DOCTYPE html><html><head></head><body><script>console.error('probe')</script>"
      "<img src='missing.png'></body></html>", directory.path());
  ASSERT_TRUE(control.is_object());
  EXPECT_EQ(control["errors"].size(), 2u) << control.dump();

  const nlohmann::json probe = ProbePage(html_, directory.path());
  ASSERT_TRUE(probe.is_object()) << "the probe wrote nothing";
  EXPECT_TRUE(probe["errors"].empty()) << probe["errors"].dump();
  ASSERT_EQ(probe["svg"].size(), 7u);
  for (const nlohmann::json& box : probe["svg"]) {  // each figure laid out at a readable size
    EXPECT_GE(box[0].get<double>(), 600.0) << box.dump();
    EXPECT_GE(box[1].get<double>(), 400.0) << box.dump();
  }

  // The screenshot of the page as written (no probe): the figures' series are drawn in
  // colour, thousands of pixels; the tables are black, grey and white, with none.
  const std::filesystem::path page = directory.path() / "report.html";
  WriteTextFile(page.string(), html_);
  test_support::RunChromium("file://" + page.string(),
                            "--window-size=1400,6000 --screenshot='" +
                                (directory.path() / "report.png").string() + "'",
                            directory.path());
  EXPECT_GT(ColouredPixels(directory.path() / "report.png"), 5000);
}

}  // namespace
}  // namespace foid::client
