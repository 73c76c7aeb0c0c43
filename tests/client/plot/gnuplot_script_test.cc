#include "client/plot/gnuplot_script.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "tests/client/plot/small_experiment.h"
#include "tests/client/plot/svg_reader.h"
#include "tests/support/required_tool.h"
#include "tests/support/temp_directory.h"

namespace foid::client {
namespace {

TEST(GnuplotScript, QuotesTextSoGnuplotExpandsNothing) {
  EXPECT_EQ(GnuplotScript::Quote("plain"), "'plain'");
  EXPECT_EQ(GnuplotScript::Quote("it's"), "'it''s'");
  EXPECT_EQ(GnuplotScript::Quote("two\nlines\r"), "'two lines '");  // a newline would end the command
  EXPECT_EQ(GnuplotScript::Quote("$data `cmd` \\n"), "'$data `cmd` \\n'");  // single quotes: no expansion
}

TEST(GnuplotScript, QuoteLinesJoinsQuotedLinesWithNewlines) {
  EXPECT_EQ(GnuplotScript::QuoteLines({"one", "it's two"}), "'one'.\"\\n\".'it''s two'");
  EXPECT_EQ(GnuplotScript::QuoteLines({}), "''");
}

// Text of 14 points on the 880–960 px canvases (12 read as about 10 px on screen), and a
// two-line title drawn as two lines.
TEST(GnuplotScript, FiguresUseTheLargerFontAndMultiLineTitles) {
  if (!test_support::HaveProgram("gnuplot")) return testing::SkipOrFailWithoutGnuplot();
  GnuplotScript script;
  script.Line("set title " + GnuplotScript::QuoteLines({"first line", "second line"})).Line("plot x");
  const std::string svg = RenderSvg(script, {400, 300});
  EXPECT_NE(svg.find("font-size=\"14.00\""), std::string::npos);
  EXPECT_EQ(svg.find("font-size=\"12.00\""), std::string::npos);
  const testing::SvgFigure figure = testing::ReadGnuplotSvg(svg);
  EXPECT_TRUE(testing::HasText(figure, "first line"));
  EXPECT_TRUE(testing::HasText(figure, "second line"));
  EXPECT_FALSE(testing::HasText(figure, "first line second line"));
}

TEST(GnuplotScript, WritesDataBlocksWithNaNForGaps) {
  GnuplotScript script;
  script.DataBlock("d", {{1.0, 0.5}, {2.0, std::nan("")}});
  EXPECT_EQ(script.text(), "$d << EOD\n1 0.5\n2 NaN\nEOD\n");
}

TEST(GnuplotScript, FigureFormatFollowsTheExtension) {
  EXPECT_EQ(FigureFormatOf("a.svg"), FigureFormat::kSvg);
  EXPECT_EQ(FigureFormatOf("dir/b.png"), FigureFormat::kPng);
  EXPECT_THROW(FigureFormatOf("c.pdf"), InvalidArgument);
  EXPECT_THROW(FigureFormatOf("svg"), InvalidArgument);
}

// A title that would run a shell command if gnuplot read it as code is drawn as text.
TEST(GnuplotScript, TextFromAResultCannotRunCommands) {
  if (!test_support::HaveProgram("gnuplot")) return testing::SkipOrFailWithoutGnuplot();
  const test_support::TempDirectory directory("foid-gnuplot");
  const std::filesystem::path witness = directory.path() / "witness";
  const std::filesystem::path hijacked = directory.path() / "hijacked.svg";
  const std::string title =
      "x'; system('touch " + witness.string() + "'); print '\nset output '" + hijacked.string() + "'";
  GnuplotScript script;
  script.DataBlock("d", {{0.0, 0.0}, {1.0, 1.0}})
      .Line("set title " + GnuplotScript::Quote(title))
      .Line("plot $d using 1:2 with lines title 'line'");
  const testing::SvgFigure svg = testing::ReadGnuplotSvg(RenderSvg(script, FigureSize{}));
  EXPECT_FALSE(std::filesystem::exists(witness));
  EXPECT_FALSE(std::filesystem::exists(hijacked));
  EXPECT_TRUE(testing::HasText(svg, "system('touch")) << "the title is drawn as it was written";
  ASSERT_EQ(svg.series.size(), 1u);
  EXPECT_EQ(svg.series[0].legend, "line");
}

TEST(GnuplotScript, WritesPngAndSvgFiles) {
  if (!test_support::HaveProgram("gnuplot")) return testing::SkipOrFailWithoutGnuplot();
  const test_support::TempDirectory directory("foid-gnuplot");
  GnuplotScript script;
  script.Line("plot x*x title 'x²'");
  const std::string png = (directory.path() / "f.png").string();
  RenderFigure(script, FigureFormat::kPng, FigureSize{400, 300}, png);
  std::FILE* file = std::fopen(png.c_str(), "rb");
  ASSERT_NE(file, nullptr);
  unsigned char signature[8] = {};
  EXPECT_EQ(std::fread(signature, 1, 8, file), 8u);
  std::fclose(file);
  EXPECT_EQ(signature[1], 'P');  // \x89PNG
  EXPECT_EQ(signature[2], 'N');
  EXPECT_THROW(RenderFigure(script, FigureFormat::kSvg, FigureSize{}, (directory.path() / "no/dir/f.svg").string()),
               InvalidArgument);
}

TEST(GnuplotScript, ReportsGnuplotsOwnErrorAndAMissingGnuplot) {
  if (!test_support::HaveProgram("gnuplot")) return testing::SkipOrFailWithoutGnuplot();
  GnuplotScript broken;
  broken.Line("plot $nosuchblock using 1:2");
  try {
    RenderSvg(broken, FigureSize{});
    ADD_FAILURE() << "a broken script must fail";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("gnuplot failed"), std::string::npos) << error.what();
  }
  const std::string path = std::getenv("PATH");
  setenv("PATH", "/nonexistent", 1);
  try {
    RenderSvg(broken, FigureSize{});
    ADD_FAILURE() << "without gnuplot on PATH the render must fail";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("gnuplot-nox"), std::string::npos) << error.what();
  }
  setenv("PATH", path.c_str(), 1);
}

}  // namespace
}  // namespace foid::client
