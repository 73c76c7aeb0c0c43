// The campaign job (core/job/campaign_jobs.h): its stopping rule against the same campaign run
// to the end, its first round against a design job at the guess, and the refusals by field.
#include "core/job/campaign_jobs.h"

#include <fstream>

#include <gtest/gtest.h>

#include "core/invalid_argument.h"
#include "core/job/job_runner.h"
#include "core/job/json_archive.h"
#include "rejected_field.h"

namespace foid {
namespace {

using nlohmann::json;

json Example() {
  std::ifstream file(std::string(FOID_EXAMPLES) + "/campaign.json");
  return json::parse(file);
}

JobResult RunSpec(const json& spec) { return RunJob(ParseJobSpec(spec)); }

const CampaignResult& Campaign(const JobResult& job) {
  return std::get<CampaignResult>(*job.result);
}

// A design job at `point` (k, T, α) with the campaign's design section and N.
json DesignAt(const json& campaign, const result::FractionalParameters& point) {
  json design = campaign;
  design["kind"] = "design";
  design["plant"] = {{"gain", point.gain}, {"time_constant", point.time_constant}, {"alpha", point.alpha}};
  design["samples"] = campaign["campaign"]["samples_per_round"];
  for (const char* key : {"campaign", "simulation"}) design.erase(key);
  return design;
}

TEST(CampaignJob, StopsAtTheFirstRoundWhoseEstimateMeetsTheRequirement) {
  json to_the_end = Example();
  to_the_end["campaign"]["stop"] = "rounds";
  to_the_end["campaign"]["rounds"] = 4;
  const JobResult all = RunSpec(to_the_end);
  ASSERT_TRUE(all.Done()) << all.error->rule;
  const std::vector<result::CampaignRound>& rows = Campaign(all).rounds;
  ASSERT_EQ(rows.size(), 4u);
  std::size_t first = 0;
  while (first < rows.size() && !rows[first].application.satisfied) ++first;
  // From the wrong guess (α = 1, T 30 % high) the first design misses the requirement.
  ASSERT_GE(first, 1u);
  ASSERT_LT(first, rows.size()) << "no round met the requirement";

  const JobResult stopped = RunSpec(Example());
  ASSERT_TRUE(stopped.Done()) << stopped.error->rule;
  const CampaignResult& campaign = Campaign(stopped);
  ASSERT_EQ(campaign.rounds.size(), first + 1);
  for (std::size_t r = 0; r <= first; ++r)  // the same rounds, number for number
    EXPECT_EQ(WriteJsonValue(campaign.rounds[r]), WriteJsonValue(rows[r])) << "round " << r + 1;
  EXPECT_EQ(campaign.totals.stopped, "requirement met");
  EXPECT_TRUE(campaign.totals.satisfied);
  EXPECT_EQ(campaign.totals.samples, static_cast<std::int64_t>(500 * (first + 1)));
  double energy = 0.0;
  for (const result::CampaignRound& row : campaign.rounds)
    energy += row.sample_power * static_cast<double>(row.samples);
  EXPECT_NEAR(campaign.totals.energy, energy, 1e-12 * energy);
  // Each check's margin agrees with its verdict, and the satisfied estimate is near the plant
  // (k = 1, T = 1 s, α = 0.8) within 4 of its standard deviations.
  for (const result::CampaignRound& row : campaign.rounds)
    EXPECT_EQ(row.application.satisfied, row.application.margin >= 0.0) << row.round;
  const result::CampaignRound& last = campaign.rounds.back();
  EXPECT_LT(std::abs(last.estimate.alpha - 0.8), 4.0 * last.standard_deviation.alpha);
  EXPECT_LT(std::abs(last.estimate.time_constant - 1.0), 4.0 * last.standard_deviation.time_constant);
}

TEST(CampaignJob, TheFirstRoundIsTheOneShotDesignAtTheGuessAndLaterOnesUseTheRecord) {
  const json spec = Example();
  const JobResult job = RunSpec(spec);
  ASSERT_TRUE(job.Done()) << job.error->rule;
  const CampaignResult& campaign = Campaign(job);
  ASSERT_GE(campaign.rounds.size(), 2u);
  const result::CampaignRound& first = campaign.rounds[0];
  EXPECT_EQ(first.design_point.alpha, 1.0);
  EXPECT_EQ(first.design_point.time_constant, 1.3);
  const JobResult one_shot = RunSpec(DesignAt(spec, first.design_point));
  ASSERT_TRUE(one_shot.Done());
  EXPECT_EQ(std::get<DesignJobResult>(*one_shot.result).design.spectrum.power, first.design_power);
  // Round 2 designs on top of round 1's information: it needs less power than the same
  // design without it (the least-costly power falls with every PSD prior).
  const result::CampaignRound& second = campaign.rounds[1];
  const JobResult without_prior = RunSpec(DesignAt(spec, second.design_point));
  ASSERT_TRUE(without_prior.Done());
  EXPECT_LT(second.design_power, std::get<DesignJobResult>(*without_prior.result).design.spectrum.power);
}

TEST(CampaignJob, TheResultReadsBackAndRepeatsNumberForNumber) {
  const json first = RunJobJson(ParseJobSpec(Example()));
  EXPECT_EQ(ToJson(JobResultFromJson(first)), first);
  EXPECT_EQ(RunJobJson(ParseJobSpec(Example())), first);
}

TEST(CampaignJob, BadInputsAreRefusedByField) {
  json spec = Example();
  spec["campaign"]["rounds"] = 0;
  EXPECT_EQ(RejectedField(spec), "campaign.rounds");
  spec = Example();
  spec["campaign"]["samples_per_round"] = 5;
  EXPECT_EQ(RejectedField(spec), "campaign.samples_per_round");
  spec = Example();
  spec["campaign"]["rounds"] = 50;
  spec["campaign"]["samples_per_round"] = 1'000'000;
  EXPECT_EQ(RejectedField(spec), "campaign.samples_per_round");  // a record of 5·10^7 samples
  spec = Example();
  spec["campaign"]["guess"]["alpha"] = 2.5;
  EXPECT_EQ(RejectedField(spec), "campaign.guess.alpha");
  spec = Example();
  spec["campaign"].erase("guess");
  EXPECT_EQ(RejectedField(spec), "campaign.guess");
  spec = Example();
  spec["campaign"]["stop"] = "never";
  EXPECT_EQ(RejectedField(spec), "campaign.stop");
  spec = Example();
  spec["design"].erase("application");
  EXPECT_EQ(RejectedField(spec), "design.application");
  spec = Example();
  spec["samples"] = 500;
  EXPECT_EQ(RejectedField(spec), "samples");
  spec = Example();
  spec["design"]["prior_information"] = {{"fim", {{1.0, 0.0}, {0.0, 1.0}}}, {"samples", 10}};
  EXPECT_EQ(RejectedField(spec), "design.prior_information");
  spec = Example();
  spec.erase("campaign");
  EXPECT_EQ(RejectedField(spec), "campaign");
}

TEST(PriorInformationSpec, AnIndefiniteOrMisSizedPriorIsRefusedByField) {
  json design = DesignAt(Example(), {1.0, 1.0, 1.0});  // α = 1: θ = (b_1, f_1), two parameters
  design["design"]["prior_information"] = {{"fim", {{1.0, 2.0}, {2.0, 1.0}}}, {"samples", 100}};
  EXPECT_EQ(Refusal(design).rfind("design.prior_information.fim: must be positive semidefinite", 0), 0u)
      << Refusal(design);
  design["design"]["prior_information"] = {{"fim", {{1.0, 0.0}, {0.0, 1.0}}}, {"samples", 0}};
  EXPECT_EQ(RejectedField(design), "design.prior_information.samples");
  // The size is the model's: known when the job runs.
  design["design"]["prior_information"] = {
      {"fim", {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}}, {"samples", 100}};
  const JobSpec spec = ParseJobSpec(design);
  try {
    RunJob(spec);
    ADD_FAILURE() << "a 3×3 prior for two free parameters was accepted";
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "design.prior_information.fim");
    EXPECT_NE(error.rule().find("must be 2×2"), std::string::npos) << error.rule();
  }
}

}  // namespace
}  // namespace foid
