#include "tests/support/headless_chromium.h"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <utility>

#include <gtest/gtest.h>

namespace foid::test_support {
namespace {

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

constexpr const char* kProbe = R"(<script>(function(){var errors=[];
var keep=function(m){errors.push(String(m));};var original=console.error;
console.error=function(){keep(Array.prototype.join.call(arguments,' '));original.apply(console,arguments);};
window.addEventListener('error',function(e){keep(e.message||('cannot load '+(e.target&&(e.target.src||e.target.href))));},true);
window.addEventListener('load',function(){var boxes=[];document.querySelectorAll('svg').forEach(function(s){
var r=s.getBoundingClientRect();boxes.push([r.width,r.height]);});var p=document.createElement('pre');
p.id='probe';p.textContent=JSON.stringify({errors:errors,svg:boxes});document.body.appendChild(p);});})();</script>)";

}  // namespace

std::string RunChromium(const std::string& target, const std::string& mode,
                        const std::filesystem::path& scratch) {
  const std::filesystem::path out = scratch / "chromium.out", log = scratch / "chromium.log";
  const std::string command = "timeout 180 chromium --headless --no-sandbox --disable-gpu "
                              "--user-data-dir='" + (scratch / "profile").string() + "' " + mode +
                              " '" + target + "' >'" + out.string() + "' 2>'" + log.string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << ReadText(log);
  return ReadText(out);
}

nlohmann::json ProbePage(const std::string& html, const std::filesystem::path& scratch) {
  std::string instrumented = html;
  const std::size_t head = instrumented.find("<head>");
  instrumented.insert(head == std::string::npos ? 0 : head + 6, kProbe);
  const std::filesystem::path page = scratch / "probed.html";
  std::ofstream(page, std::ios::binary) << instrumented;
  const std::string dom =
      RunChromium("file://" + page.string(), "--window-size=1400,6000 --dump-dom", scratch);
  std::smatch found;
  if (!std::regex_search(dom, found, std::regex(R"(<pre id="probe">([^<]*)</pre>)"))) return nullptr;
  std::string text = found[1].str();
  for (const auto& [entity, plain] : {std::pair<std::string, std::string>{"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}})
    for (std::size_t at = text.find(entity); at != std::string::npos; at = text.find(entity, at))
      text.replace(at, entity.size(), plain);
  return nlohmann::json::parse(text, nullptr, false);
}

}  // namespace foid::test_support
