// foidd's Prometheus text writer and histograms (server/metrics), against the lines the
// exposition format 0.0.4 prescribes, written out by hand.

#include "server/metrics/prometheus_text.h"

#include <cmath>

#include <gtest/gtest.h>

#include "server/metrics/histogram.h"
#include "server/metrics/service_metrics.h"

namespace foid::server {
namespace {

TEST(PrometheusText, WritesFamiliesSamplesAndEscapes) {
  PrometheusText text;
  text.Family("foid_x_total", "counter", "Things, with a \\ and a\nnewline.");
  text.Sample("foid_x_total", {{"method", "a\"b\\c\nd"}}, 3);
  text.Sample("foid_x_total", {}, 0.25);
  EXPECT_EQ(text.text(),
            "# HELP foid_x_total Things, with a \\\\ and a\\nnewline.\n"
            "# TYPE foid_x_total counter\n"
            "foid_x_total{method=\"a\\\"b\\\\c\\nd\"} 3\n"
            "foid_x_total 0.25\n");
  EXPECT_EQ(PrometheusText::FormatValue(INFINITY), "+Inf");
  EXPECT_EQ(PrometheusText::FormatValue(-INFINITY), "-Inf");
  EXPECT_EQ(PrometheusText::FormatValue(NAN), "NaN");
  EXPECT_EQ(PrometheusText::FormatValue(1e-3), "0.001");
}

TEST(PrometheusText, WritesAHistogramCumulativeWithInfSumAndCount) {
  Histogram histogram({0.1, 1});
  for (double value : {0.05, 0.1, 0.5, 7.0, -1.0}) histogram.Observe(value);  // -1 counts as 0
  PrometheusText text;
  text.HistogramSamples("foid_t_seconds", {{"state", "done"}}, histogram);
  EXPECT_EQ(text.text(),
            "foid_t_seconds_bucket{state=\"done\",le=\"0.1\"} 3\n"
            "foid_t_seconds_bucket{state=\"done\",le=\"1\"} 4\n"
            "foid_t_seconds_bucket{state=\"done\",le=\"+Inf\"} 5\n"
            "foid_t_seconds_sum{state=\"done\"} 7.65\n"
            "foid_t_seconds_count{state=\"done\"} 5\n");
  EXPECT_THROW(Histogram({1, 1}), std::invalid_argument);
  EXPECT_THROW(Histogram({}), std::invalid_argument);
}

TEST(ServiceMetrics, CountsEachEndOnceAndTimesRequestsFromTheirFirstCopy) {
  ServiceMetrics metrics;
  metrics.JobEvent({"j1", "running", 0.5, ""});
  metrics.JobEvent({"j1", "failed", 0.5, ""});
  metrics.JobEvent({"j1", "cancelled", 0.5, ""});  // a repeat for a job already ended
  EXPECT_EQ(metrics.TakeEndedJobs(), std::vector<std::string>{"j1"});
  EXPECT_TRUE(metrics.TakeEndedJobs().empty());

  using Clock = ServiceMetrics::Clock;
  const Clock::time_point start{};
  transport::RequestMessage request{"r1", "c1", "submit", "{}"};
  metrics.RequestTaken(request, start);
  metrics.RequestTaken(request, start + std::chrono::seconds(1));  // the client's resend
  transport::ReplyMessage reply{"r1", "c1", transport::ReplyStatus::kOk, "", "{}"};
  metrics.RequestAnswered(reply, start + std::chrono::seconds(2));
  metrics.RequestAnswered(reply, start + std::chrono::seconds(3));  // a second reply: not counted
  transport::RequestMessage hostile{"r2", "c1", "drop_tables", "{}"};
  metrics.RequestTaken(hostile, start);
  metrics.RequestAnswered({"r2", "c1", transport::ReplyStatus::kInvalidRequest, "", "{}"}, start);

  const ServiceMetrics::Snapshot counts = metrics.Read();
  EXPECT_EQ(counts.jobs_ended.at("failed"), 1u);
  EXPECT_EQ(counts.jobs_ended.count("cancelled"), 0u);
  EXPECT_EQ((counts.requests.at({"submit", "ok"})), 1u);
  EXPECT_EQ((counts.requests.at({"other", "invalid-request"})), 1u);
  EXPECT_DOUBLE_EQ(counts.request_seconds.at("submit").sum(), 2.0);
  EXPECT_EQ(counts.request_seconds.at("submit").count(), 1u);
}

}  // namespace
}  // namespace foid::server
