// foidd's dashboard in headless Chromium: the real foidd with --http, a real job through the
// real `foid` client; the page lists the job with its state and a link to its report, meets
// no problem (its own #problems list: failed fetches, script errors, blocked resources), and
// its screenshot is a drawn page of the window's size; the report the link names opens
// without console errors and shows its figures.

#include <png.h>

#include <algorithm>
#include <regex>

#include <gtest/gtest.h>

#include "tests/server/daemon_harness.h"
#include "tests/server/http_exchange.h"
#include "tests/support/headless_chromium.h"
#include "tests/support/required_tool.h"

namespace foid::testing {
namespace {

using nlohmann::json;

struct Screenshot {
  png_uint_32 width = 0, height = 0;
  long drawn_pixels = -1;  // pixels that are not (nearly) white
  long dark_pixels = -1;   // text: all channels below 100
};

Screenshot ReadScreenshot(const std::filesystem::path& png) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Screenshot shot;
  if (!png_image_begin_read_from_file(&image, png.c_str())) return shot;
  image.format = PNG_FORMAT_RGB;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) return shot;
  shot.width = image.width;
  shot.height = image.height;
  shot.drawn_pixels = shot.dark_pixels = 0;
  for (std::size_t k = 0; k + 2 < pixels.size(); k += 3) {
    const int low = std::min({pixels[k], pixels[k + 1], pixels[k + 2]});
    const int high = std::max({pixels[k], pixels[k + 1], pixels[k + 2]});
    shot.drawn_pixels += low < 240;
    shot.dark_pixels += high < 100;
  }
  return shot;
}

TEST(DaemonDashboard, ListsAJobInChromiumAndOpensItsReport) {
  if (!test_support::HaveProgram("chromium"))
    return test_support::SkipOrFailWithoutTool("chromium", "not installed (Debian: chromium)");
  if (!test_support::HaveProgram("gnuplot"))
    return test_support::SkipOrFailWithoutTool("gnuplot", "not installed (Debian: gnuplot-nox)");
  DaemonProcess daemon;
  daemon.Start({"--http", "127.0.0.1:0"});
  const int port = HttpPortInLog(daemon.Log());
  ASSERT_GT(port, 0) << daemon.Log();
  const ProgramRun submitted = RunClient(
      {"submit", std::string(FOID_EXAMPLES) + "/design_alpha_1.0.json", "--wait", "--json"},
      daemon.domain());
  ASSERT_EQ(submitted.exit_code, 0) << submitted.out;
  const std::string job = json::parse(submitted.out)["job"].get<std::string>();
  const std::string dashboard = "http://127.0.0.1:" + std::to_string(port) + "/";
  const std::filesystem::path scratch = daemon.folder();

  // Virtual time lets the page's fetches and first refreshes finish before the DOM is dumped
  // and the screenshot taken (one Chromium run does both).
  const std::filesystem::path png = scratch / "dashboard.png";
  const std::string dom = test_support::RunChromium(
      dashboard,
      "--window-size=1200,800 --virtual-time-budget=5000 --dump-dom --screenshot='" + png.string() + "'",
      scratch);
  EXPECT_NE(dom.find("data-loaded=\"true\""), std::string::npos) << dom;
  std::smatch row;
  ASSERT_TRUE(std::regex_search(dom, row, std::regex("<tr id=\"job-" + job + "\">(.*?)</tr>"))) << dom;
  const std::string cells = row[1].str();
  EXPECT_NE(cells.find("<td>design</td>"), std::string::npos) << cells;
  EXPECT_NE(cells.find("<td class=\"state-done\">done</td>"), std::string::npos) << cells;
  EXPECT_NE(cells.find("1/1 units"), std::string::npos) << cells;
  const std::string report_path = "/jobs/" + job + "/report";
  EXPECT_NE(cells.find("<a href=\"" + report_path + "\">report</a>"), std::string::npos) << cells;
  EXPECT_NE(dom.find("<pre id=\"problems\"></pre>"), std::string::npos) << dom;
  EXPECT_NE(dom.find(daemon.database()), std::string::npos);  // the health table

  const Screenshot shot = ReadScreenshot(png);
  EXPECT_EQ(shot.width, 1200u);
  EXPECT_EQ(shot.height, 800u);
  // Drawn: the text and table rules of a filled page are thousands of pixels, a blank or
  // unstyled error page far fewer; and not all of it (a black screen).
  EXPECT_GT(shot.drawn_pixels, 5000);
  EXPECT_GT(shot.dark_pixels, 1000);
  EXPECT_LT(shot.drawn_pixels, 1200L * 800 / 2);

  // The report the link names: a whole page, no console errors, its figures laid out.
  const HttpAnswer report = GetHttp(port, report_path);
  ASSERT_EQ(report.status, 200) << report.body;
  EXPECT_NE(report.headers.at("content-security-policy").find("default-src 'none'"), std::string::npos);
  EXPECT_NE(report.body.find("<td>" + job + "</td>"), std::string::npos);
  const json probe = test_support::ProbePage(report.body, scratch);
  ASSERT_TRUE(probe.is_object()) << "the probe wrote nothing";
  EXPECT_TRUE(probe["errors"].empty()) << probe["errors"].dump();
  EXPECT_GE(probe["svg"].size(), 2u);
  for (const json& box : probe["svg"]) EXPECT_GE(box[0].get<double>(), 600.0) << box.dump();
  // Drawn once: the second request is served the same page.
  EXPECT_EQ(GetHttp(port, report_path).body, report.body);
}

}  // namespace
}  // namespace foid::testing
