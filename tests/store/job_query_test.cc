// StoredJobs::Query and Count with every filter, and the query plans behind them.
#include <cmath>
#include <iostream>
#include <map>

#include <gtest/gtest.h>

#include "server/store/job_filter.h"
#include "server/store/job_store.h"
#include "tests/store/store_test_support.h"
#include "tests/support/refusal.h"

namespace foid::store {
namespace {

using test_support::Refusal;
using test_support::RefusalOf;
using testing::DesignJob;
using testing::QueryPlan;
using testing::TempDirectory;

struct Fixture {
  const char* name;
  JobKind kind;
  std::optional<double> alpha;
  const char* objective;
  std::optional<double> power_min, power_max;
};

// Submitted in this order, so newest first is the reverse.
const Fixture kJobs[] = {
    {"j1", JobKind::kDesign, 0.5, "A", 1000.0, 1000.0},
    {"j2", JobKind::kDesign, 0.9, "D", 10.0, 10.0},
    {"j3", JobKind::kExperiment, 0.9, "A", 1.0, 170.0},
    {"j4", JobKind::kSimulate, std::nullopt, "", std::nullopt, std::nullopt},
    {"j5", JobKind::kIdentify, 1.0, "", std::nullopt, std::nullopt},
    {"j6", JobKind::kDesign, 1.2, "E", 200.0, 200.0},
};

class JobQueryTest : public ::testing::Test {
 protected:
  JobQueryTest() : store_(JobStore::Open(directory_.File("jobs.sqlite"))) {
    for (const Fixture& fixture : kJobs) {
      NewJob job = DesignJob(fixture.name);
      job.kind = fixture.kind;
      job.alpha = fixture.alpha;
      job.objective = fixture.objective;
      job.power_bound_min = fixture.power_min;
      job.power_bound_max = fixture.power_max;
      const JobRecord stored = store_.jobs().Submit(job).job;
      ids_[fixture.name] = stored.id;
      names_[stored.id] = fixture.name;
      created_at_[fixture.name] = stored.created_at;
    }
    // j1 done, j2 running, j3 failed; the rest queued.
    store_.units().ClaimNext();
    store_.units().ClaimNext();
    store_.units().Complete(ids_["j1"], 0, "{}");
    store_.jobs().Finish(ids_["j1"], JobState::kDone, R"({"result":1})", "");
    store_.jobs().Finish(ids_["j3"], JobState::kFailed, "", R"({"field":"f","rule":"r"})");
  }

  // The names of the jobs Query returns, checking on the way that Count agrees.
  std::vector<std::string> Names(JobFilter filter) {
    std::vector<std::string> names;
    for (const JobRecord& job : store_.jobs().Query(filter)) names.push_back(names_[job.id]);
    filter.limit = 1000;
    filter.offset = 0;
    EXPECT_EQ(store_.jobs().Count(filter), static_cast<int>(store_.jobs().Query(filter).size()));
    return names;
  }

  using Names_ = std::vector<std::string>;
  TempDirectory directory_;
  JobStore store_;
  std::map<std::string, std::string> ids_, names_;
  std::map<std::string, double> created_at_;
};

TEST_F(JobQueryTest, NewestFirstWithPaging) {
  EXPECT_EQ(Names({}), (Names_{"j6", "j5", "j4", "j3", "j2", "j1"}));
  JobFilter page{.limit = 2};
  EXPECT_EQ(Names(page), (Names_{"j6", "j5"}));
  page.offset = 2;
  EXPECT_EQ(Names(page), (Names_{"j4", "j3"}));
  page.offset = 4;
  EXPECT_EQ(Names(page), (Names_{"j2", "j1"}));
  page.offset = 6;
  EXPECT_EQ(Names(page), Names_{});
  EXPECT_EQ(store_.jobs().Count(page), 6);  // ignores limit and offset
  EXPECT_EQ(Names({.limit = 0}), Names_{});
}

TEST_F(JobQueryTest, FiltersByKindStateAndObjective) {
  EXPECT_EQ(Names({.kind = JobKind::kDesign}), (Names_{"j6", "j2", "j1"}));
  EXPECT_EQ(Names({.kind = JobKind::kCampaign}), Names_{});  // a kind no job has
  EXPECT_EQ(Names({.state = JobState::kQueued}), (Names_{"j6", "j5", "j4"}));
  EXPECT_EQ(Names({.state = JobState::kRunning}), (Names_{"j2"}));
  EXPECT_EQ(Names({.state = JobState::kDone}), (Names_{"j1"}));
  EXPECT_EQ(Names({.state = JobState::kFailed}), (Names_{"j3"}));
  EXPECT_EQ(Names({.objective = "A"}), (Names_{"j3", "j1"}));
  EXPECT_EQ(Names({.objective = ""}), (Names_{"j5", "j4"}));
}

TEST_F(JobQueryTest, FiltersByAlphaRangeInclusive) {
  EXPECT_EQ(Names({.alpha_min = 0.9, .alpha_max = 1.0}), (Names_{"j5", "j3", "j2"}));
  EXPECT_EQ(Names({.alpha_min = 0.9, .alpha_max = 0.9}), (Names_{"j3", "j2"}));
  EXPECT_EQ(Names({.alpha_min = 1.0}), (Names_{"j6", "j5"}));
  EXPECT_EQ(Names({.alpha_max = 0.5}), (Names_{"j1"}));  // j4 has no alpha: never matches
}

TEST_F(JobQueryTest, FiltersByPowerBoundOverlap) {
  // [100, 300] overlaps j3's sweep [1, 170] and j6's δ = 200, not j1's 1000 or j2's 10.
  EXPECT_EQ(Names({.power_bound_min = 100.0, .power_bound_max = 300.0}), (Names_{"j6", "j3"}));
  EXPECT_EQ(Names({.power_bound_min = 170.0, .power_bound_max = 170.0}),
            (Names_{"j3"}));  // ends inclusive
  EXPECT_EQ(Names({.power_bound_min = 1000.0}), (Names_{"j1"}));
  EXPECT_EQ(Names({.power_bound_max = 5.0}), (Names_{"j3"}));
  EXPECT_EQ(Names({.power_bound_min = 0.0}),
            (Names_{"j6", "j3", "j2", "j1"}));  // only jobs with a bound
  EXPECT_EQ(Names({.power_bound_min = 2000.0}), Names_{});
}

TEST_F(JobQueryTest, FiltersByCreationTimeExclusive) {
  EXPECT_EQ(Names({.created_after = created_at_["j2"], .created_before = created_at_["j5"]}),
            (Names_{"j4", "j3"}));
  EXPECT_EQ(Names({.created_after = created_at_["j5"]}), (Names_{"j6"}));
  EXPECT_EQ(Names({.created_before = created_at_["j2"]}), (Names_{"j1"}));
}

TEST_F(JobQueryTest, CombinesFiltersWithAnd) {
  EXPECT_EQ(Names({.kind = JobKind::kDesign, .alpha_min = 0.8}), (Names_{"j6", "j2"}));
  EXPECT_EQ(Names({.kind = JobKind::kDesign, .state = JobState::kQueued, .alpha_min = 0.8}),
            (Names_{"j6"}));
  EXPECT_EQ(Names({.objective = "A", .power_bound_max = 500.0}), (Names_{"j3"}));
  EXPECT_EQ(Names({.kind = JobKind::kDesign, .alpha_min = 0.8, .power_bound_min = 100.0, .limit = 1}),
            (Names_{"j6"}));
}

TEST_F(JobQueryTest, DocumentsOnlyWhenAskedFor) {
  const std::vector<JobRecord> summaries = store_.jobs().Query({.state = JobState::kDone});
  ASSERT_EQ(summaries.size(), 1u);
  EXPECT_EQ(summaries[0].spec_json, "");
  EXPECT_EQ(summaries[0].result_json, "");
  EXPECT_EQ(summaries[0].request_id, "j1");
  EXPECT_EQ(summaries[0].progress, 1.0);
  const std::vector<JobRecord> full =
      store_.jobs().Query({.state = JobState::kDone, .include_documents = true});
  EXPECT_EQ(full[0].spec_json, DesignJob("j1").spec_json);
  EXPECT_EQ(full[0].result_json, R"({"result":1})");
  // Errors are small and always included.
  EXPECT_EQ(store_.jobs().Query({.state = JobState::kFailed})[0].error_json,
            R"({"field":"f","rule":"r"})");
}

TEST_F(JobQueryTest, PartsOfSpreadExperimentsOnlyWhenAskedFor) {
  NewJob part = DesignJob("part:d1:0123456789abcdef:0");
  part.kind = JobKind::kExperiment;
  const JobRecord stored = store_.jobs().Submit(part).job;
  names_[stored.id] = "part";
  EXPECT_EQ(Names({}), (Names_{"part", "j6", "j5", "j4", "j3", "j2", "j1"}));
  EXPECT_EQ(Names({.include_parts = false}), (Names_{"j6", "j5", "j4", "j3", "j2", "j1"}));
  EXPECT_EQ(Names({.kind = JobKind::kExperiment, .include_parts = false}), (Names_{"j3"}));
  // A request id that merely contains the prefix, or spells it in capitals, is no part's.
  for (const char* id : {"xpart:1", "PART:d1:j:0"}) {
    const JobRecord other = store_.jobs().Submit(DesignJob(id)).job;
    names_[other.id] = id;
  }
  EXPECT_EQ(Names({.include_parts = false, .limit = 2}), (Names_{"PART:d1:j:0", "xpart:1"}));
}

TEST_F(JobQueryTest, RejectsBadPaging) {
  EXPECT_EQ(RefusalOf([&] { store_.jobs().Query({.limit = -1}); }),
            (Refusal{"JobFilter.limit", "must be >= 0 (got -1)"}));
  EXPECT_EQ(RefusalOf([&] { store_.jobs().Query({.offset = -1}); }),
            (Refusal{"JobFilter.offset", "must be >= 0 (got -1)"}));
  EXPECT_EQ(RefusalOf([&] { store_.jobs().Count({.alpha_min = std::nan("")}); }),
            (Refusal{"JobFilter.alpha_min", "must be a number (got NaN)"}));
}

// The plans that the indices exist for. Printed for the record; the assertions pin the parts
// that matter: which index, and no sort of the whole table.
class QueryPlanTest : public ::testing::Test {
 protected:
  QueryPlanTest() { JobStore::Open(directory_.File("jobs.sqlite")); }
  std::string Plan(const std::string& sql) {
    SqliteDatabase database = SqliteDatabase::Open(directory_.File("jobs.sqlite"));
    const std::string plan = QueryPlan(database, sql);
    std::cout << sql << "\n" << plan << "\n";
    return plan;
  }
  std::string ListPlan(const JobFilter& filter) { return Plan(JobListSql(filter, "id")); }
  TempDirectory directory_;
};

TEST_F(QueryPlanTest, ClaimReadsTheFirstEntryOfTheQueuedUnitIndex) {
  const std::string plan = Plan(std::string(NextQueuedUnitSql()));
  EXPECT_EQ(plan, "SCAN job_units USING INDEX job_units_queued\n");
}

TEST_F(QueryPlanTest, ListsWalkAnIndexInOrder) {
  EXPECT_EQ(ListPlan({}), "SCAN jobs USING INDEX jobs_by_created\n");
  // The jobs not done are few and have an index of their own (schema v7); the done ones,
  // nearly all, are walked newest first like the unfiltered list.
  for (const JobState state :
       {JobState::kQueued, JobState::kRunning, JobState::kFailed, JobState::kCancelled}) {
    EXPECT_EQ(ListPlan({.state = state}), "SEARCH jobs USING INDEX jobs_not_done (state=?)\n")
        << ToString(state);
  }
  EXPECT_EQ(ListPlan({.state = JobState::kDone}), "SCAN jobs USING INDEX jobs_by_created\n");
  EXPECT_EQ(ListPlan({.kind = JobKind::kDesign}), "SEARCH jobs USING INDEX jobs_by_kind (kind=?)\n");
  EXPECT_EQ(ListPlan({.objective = "A"}), "SCAN jobs USING INDEX jobs_by_created\n");
  EXPECT_EQ(ListPlan({.alpha_min = 0.8, .alpha_max = 1.0}),
            "SCAN jobs USING INDEX jobs_by_created\n");
  EXPECT_NE(ListPlan({.created_after = 0.0}).find("jobs_by_created (created_at>?)"),
            std::string::npos);
  ListPlan(
      {.kind = JobKind::kDesign, .state = JobState::kDone, .alpha_min = 0.8, .power_bound_min = 100.0});
  // Leaving out parts checks each row it walks, on the same index.
  EXPECT_EQ(ListPlan({.include_parts = false}), "SCAN jobs USING INDEX jobs_by_created\n");
  EXPECT_EQ(Plan(JobCountSql({.state = JobState::kQueued})),
            "SEARCH jobs USING COVERING INDEX jobs_not_done (state=?)\n");
}

}  // namespace
}  // namespace foid::store
