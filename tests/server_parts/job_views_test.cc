#include "server/job_views.h"

#include <gtest/gtest.h>

namespace foid::server {
namespace {

using nlohmann::json;

// 2026-12-14T14:03:07Z is 1797256987 unix seconds (date -u -d 2026-12-14T14:03:07Z +%s).
constexpr double kReference = 1797256987.0;

TEST(JobViews, AStatusShowsEveryFieldOfARunningPart) {
  store::JobRecord job;
  job.id = "j-1";
  job.request_id = "part:daemon-a:j-0:2";
  job.kind = JobKind::kExperiment;
  job.state = store::JobState::kRunning;
  job.message = "unit 3 of 4";
  job.progress = 0.5;
  job.error_json = R"({"field":"x","rule":"y"})";
  job.created_at = kReference + 0.125;
  job.started_at = kReference + 1.5;
  job.attempts = 2;
  job.alpha = 0.9;
  job.objective = "A";
  job.power_bound_min = 1.0;
  job.power_bound_max = 170.0;
  job.time_limit_s = 60;
  job.units_total = 4;
  job.units_done = 2;
  EXPECT_EQ(JobStatusJson(job), json::parse(R"({
    "job": "j-1", "kind": "experiment", "state": "running", "progress": 0.5,
    "message": "unit 3 of 4", "error": {"field": "x", "rule": "y"},
    "created_at": "2026-12-14T14:03:07.125Z", "started_at": "2026-12-14T14:03:08.500Z",
    "finished_at": null, "attempts": 2, "units": {"total": 4, "done": 2}, "alpha": 0.9,
    "objective": "A", "power_bound": {"min": 1.0, "max": 170.0}, "time_limit_s": 60.0,
    "part_of": "daemon-a:j-0"})"));
}

TEST(JobViews, AStatusOfAFreshJobHasNullsWhereNothingIsKnown) {
  store::JobRecord job;
  job.id = "j-2";
  job.request_id = "client-chosen";
  job.kind = JobKind::kDesign;
  job.created_at = 0;
  EXPECT_EQ(JobStatusJson(job), json::parse(R"({
    "job": "j-2", "kind": "design", "state": "queued", "progress": 0.0, "message": "",
    "error": null, "created_at": "1970-01-01T00:00:00.000Z", "started_at": null,
    "finished_at": null, "attempts": 0, "units": {"total": 0, "done": 0}, "alpha": null,
    "objective": null, "power_bound": {"min": null, "max": null}, "time_limit_s": null,
    "part_of": null})"));
}

}  // namespace
}  // namespace foid::server
