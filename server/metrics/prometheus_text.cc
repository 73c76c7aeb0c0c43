#include "server/metrics/prometheus_text.h"

#include <charconv>
#include <cmath>

namespace foid::server {
namespace {

// Help text: backslash and newline escaped; label values: double quote too.
std::string Escape(std::string_view text, bool quote) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else if (quote && c == '"') out += "\\\"";
    else out += c;
  }
  return out;
}

std::string LabelText(const MetricLabels& labels) {
  if (labels.empty()) return "";
  std::string text = "{";
  for (std::size_t k = 0; k < labels.size(); ++k) {
    text += (k ? "," : "") + labels[k].first + "=\"" + Escape(labels[k].second, true) + "\"";
  }
  return text + "}";
}

}  // namespace

std::string PrometheusText::FormatValue(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "+Inf" : "-Inf";
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return error == std::errc() ? std::string(buffer, end) : "NaN";
}

void PrometheusText::Family(std::string_view name, std::string_view type, std::string_view help) {
  text_ += "# HELP " + std::string(name) + " " + Escape(help, false) + "\n";
  text_ += "# TYPE " + std::string(name) + " " + std::string(type) + "\n";
}

void PrometheusText::Sample(std::string_view name, const MetricLabels& labels, double value) {
  text_ += std::string(name) + LabelText(labels) + " " + FormatValue(value) + "\n";
}

void PrometheusText::HistogramSamples(std::string_view name, const MetricLabels& labels,
                                      const Histogram& histogram) {
  const std::vector<std::uint64_t> cumulative = histogram.CumulativeCounts();
  const std::string bucket = std::string(name) + "_bucket";
  for (std::size_t k = 0; k < cumulative.size(); ++k) {
    MetricLabels with_bound = labels;
    with_bound.emplace_back("le", k < histogram.upper_bounds().size()
                                      ? FormatValue(histogram.upper_bounds()[k])
                                      : std::string("+Inf"));
    Sample(bucket, with_bound, static_cast<double>(cumulative[k]));
  }
  Sample(std::string(name) + "_sum", labels, histogram.sum());
  Sample(std::string(name) + "_count", labels, static_cast<double>(histogram.count()));
}

}  // namespace foid::server
