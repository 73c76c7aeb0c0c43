#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "server/metrics/histogram.h"

namespace foid::server {

/// Label name → value of one sample.
using MetricLabels = std::vector<std::pair<std::string, std::string>>;

/// Writes Prometheus's text exposition format, version 0.0.4 (prometheus.io/docs/instrumenting/
/// exposition_formats): per family one `# HELP` and one `# TYPE` line, then its samples.
/// Label values and help texts are escaped as the format says (\\, \" and \n), so text from
/// a request (a method name) cannot break a line.
class PrometheusText {
 public:
  /// The content type a scraper expects for this format.
  static constexpr std::string_view kContentType = "text/plain; version=0.0.4; charset=utf-8";

  /// Starts a family; `type` is counter, gauge or histogram.
  void Family(std::string_view name, std::string_view type, std::string_view help);
  void Sample(std::string_view name, const MetricLabels& labels, double value);
  /// NAME_bucket{…,le="…"} for every bound and +Inf, NAME_sum and NAME_count.
  void HistogramSamples(std::string_view name, const MetricLabels& labels,
                        const Histogram& histogram);

  const std::string& text() const { return text_; }

  /// A sample value: integers without a fraction, others in shortest round-trip form,
  /// +Inf, -Inf and NaN as the format spells them.
  static std::string FormatValue(double value);

 private:
  std::string text_;
};

}  // namespace foid::server
