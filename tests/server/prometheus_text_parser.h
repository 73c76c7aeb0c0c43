#pragma once

// A reader of Prometheus's text exposition format 0.0.4, written from the format's
// description (prometheus.io/docs/instrumenting/exposition_formats), independent of foidd's
// writer: the tests read /metrics with it as a scraper would.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace foid::testing {

struct PrometheusSample {
  std::string name;
  std::map<std::string, std::string> labels;
  double value = 0;
};

struct PrometheusFamily {
  std::string help, type;
};

struct PrometheusScrape {
  std::map<std::string, PrometheusFamily> families;
  std::vector<PrometheusSample> samples;

  /// The value of the one sample with this name and exactly these labels; nullopt if none.
  std::optional<double> Value(const std::string& name,
                              const std::map<std::string, std::string>& labels = {}) const;
};

/// Parses `text`; throws std::runtime_error naming the line for anything the format does not
/// allow: a malformed line, a label value with a bad escape, a sample whose family has no TYPE
/// before it (a histogram's _bucket, _sum and _count belong to its family), a repeated HELP
/// or TYPE, a histogram whose buckets are not cumulative or whose +Inf bucket is not _count.
PrometheusScrape ParsePrometheusText(const std::string& text);

}  // namespace foid::testing
