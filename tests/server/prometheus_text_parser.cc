#include "tests/server/prometheus_text_parser.h"

#include <cmath>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace foid::testing {
namespace {

[[noreturn]] void Malformed(const std::string& line, const std::string& why) {
  throw std::runtime_error("not Prometheus text format 0.0.4 (" + why + "): " + line);
}

double ParseValue(const std::string& text, const std::string& line) {
  if (text == "+Inf") return INFINITY;
  if (text == "-Inf") return -INFINITY;
  if (text == "NaN") return NAN;
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    Malformed(line, "bad value");
  }
  if (used != text.size()) Malformed(line, "bad value");
  return value;
}

// name{a="x",b="y"} → labels, reading the escapes \\, \" and \n.
std::map<std::string, std::string> ParseLabels(const std::string& text, const std::string& line) {
  std::map<std::string, std::string> labels;
  std::size_t at = 0;
  const std::regex name(R"([a-zA-Z_][a-zA-Z0-9_]*)");
  while (at < text.size()) {
    const std::size_t equals = text.find('=', at);
    if (equals == std::string::npos || equals + 1 >= text.size() || text[equals + 1] != '"')
      Malformed(line, "bad label");
    const std::string label = text.substr(at, equals - at);
    if (!std::regex_match(label, name)) Malformed(line, "bad label name");
    std::string value;
    std::size_t k = equals + 2;
    for (; k < text.size() && text[k] != '"'; ++k) {
      if (text[k] != '\\') {
        value += text[k];
        continue;
      }
      if (++k >= text.size()) Malformed(line, "bad escape");
      if (text[k] == 'n') value += '\n';
      else if (text[k] == '\\' || text[k] == '"') value += text[k];
      else Malformed(line, "bad escape");
    }
    if (k >= text.size()) Malformed(line, "unterminated label value");
    if (!labels.emplace(label, value).second) Malformed(line, "repeated label");
    at = k + 1;
    if (at < text.size()) {
      if (text[at] != ',') Malformed(line, "labels not separated by commas");
      ++at;
    }
  }
  return labels;
}

std::string FamilyOf(const std::string& sample, const std::map<std::string, PrometheusFamily>& families) {
  if (families.count(sample)) return sample;
  for (const char* suffix : {"_bucket", "_sum", "_count"}) {
    const std::string ending = suffix;
    if (sample.size() > ending.size() && sample.compare(sample.size() - ending.size(), ending.size(), ending) == 0) {
      const std::string base = sample.substr(0, sample.size() - ending.size());
      const auto family = families.find(base);
      if (family != families.end() && family->second.type == "histogram") return base;
    }
  }
  return "";
}

void CheckHistograms(const PrometheusScrape& scrape) {
  for (const auto& [family, description] : scrape.families) {
    if (description.type != "histogram") continue;
    // Per label set (without le): the buckets in order must not decrease, and +Inf is _count.
    std::map<std::map<std::string, std::string>, std::vector<std::pair<double, double>>> buckets;
    for (const PrometheusSample& sample : scrape.samples) {
      if (sample.name != family + "_bucket") continue;
      std::map<std::string, std::string> labels = sample.labels;
      if (!labels.count("le")) throw std::runtime_error(family + "_bucket without le");
      const double bound = ParseValue(labels["le"], family);
      labels.erase("le");
      buckets[labels].emplace_back(bound, sample.value);
    }
    for (const auto& [labels, series] : buckets) {
      for (std::size_t k = 1; k < series.size(); ++k)
        if (!(series[k].first > series[k - 1].first) || series[k].second < series[k - 1].second)
          throw std::runtime_error(family + ": buckets not ascending and cumulative");
      if (series.empty() || !std::isinf(series.back().first))
        throw std::runtime_error(family + ": no +Inf bucket");
      if (scrape.Value(family + "_count", labels) != series.back().second || !scrape.Value(family + "_sum", labels))
        throw std::runtime_error(family + ": _count is not the +Inf bucket, or no _sum");
    }
  }
}

}  // namespace

std::optional<double> PrometheusScrape::Value(const std::string& name,
                                              const std::map<std::string, std::string>& labels) const {
  for (const PrometheusSample& sample : samples)
    if (sample.name == name && sample.labels == labels) return sample.value;
  return std::nullopt;
}

PrometheusScrape ParsePrometheusText(const std::string& text) {
  PrometheusScrape scrape;
  std::istringstream lines(text);
  std::string line;
  const std::regex comment(R"(# (HELP|TYPE) ([a-zA-Z_:][a-zA-Z0-9_:]*) (.*))");
  const std::regex sample(R"(([a-zA-Z_:][a-zA-Z0-9_:]*)(\{(.*)\})? (\S+)( -?\d+)?)");
  std::map<std::string, bool> helped;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    std::smatch parts;
    if (line[0] == '#') {
      if (!std::regex_match(line, parts, comment)) continue;  // other comments are allowed
      PrometheusFamily& family = scrape.families[parts[2].str()];
      if (parts[1] == "HELP") {
        if (helped[parts[2].str()]) Malformed(line, "second HELP");
        helped[parts[2].str()] = true;
        family.help = parts[3].str();
      } else {
        if (!family.type.empty()) Malformed(line, "second TYPE");
        static const std::regex types("counter|gauge|histogram|summary|untyped");
        if (!std::regex_match(parts[3].str(), types)) Malformed(line, "unknown type");
        family.type = parts[3].str();
      }
      continue;
    }
    if (!std::regex_match(line, parts, sample)) Malformed(line, "not a sample");
    PrometheusSample parsed{parts[1].str(), ParseLabels(parts[3].str(), line), ParseValue(parts[4].str(), line)};
    const std::string family = FamilyOf(parsed.name, scrape.families);
    if (family.empty() || scrape.families[family].type.empty()) Malformed(line, "no TYPE before it");
    scrape.samples.push_back(std::move(parsed));
  }
  CheckHistograms(scrape);
  return scrape;
}

}  // namespace foid::testing
