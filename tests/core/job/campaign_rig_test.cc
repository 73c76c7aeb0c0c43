// A campaign on a rig (core/job/campaign_jobs.h, campaign.on_rig): a spec without plant whose
// "data" are the rounds the rig played. Driven here with data the simulated campaign's true
// plant gives for the signals the job returns, it repeats the simulated campaign round for
// round; and its refusals by field.
#include <gtest/gtest.h>

#include "core/job/campaign_jobs.h"
#include "core/job/job_runner.h"
#include "core/job/json_archive.h"
#include "core/simulation/sampled_simulation.h"
#include "read_example.h"
#include "rejected_field.h"

namespace foid {
namespace {

using nlohmann::json;

const CampaignResult& Campaign(const JobResult& job) { return std::get<CampaignResult>(*job.result); }

// The rig of examples/campaign.json: its true plant, simulated from rest on the whole record
// with the campaign's noise seed, as the simulated campaign simulates it.
struct SimulatedRig {
  JobSpec simulated = ParseJobSpec(ReadExampleSpec("campaign.json"));
  PlantModel plant = BuildPlantModel(simulated.plant, simulated.plant_ora, simulated.sampling_period_s);
  std::vector<double> u;

  // Plays `signal` after everything played before; returns the whole record's y.
  std::vector<double> Play(const std::vector<double>& signal) {
    u.insert(u.end(), signal.begin(), signal.end());
    return SimulateSampled(plant.continuous.state_space, u, simulated.sampling_period_s,
                           simulated.noise_variance, simulated.campaign.seed, simulated.simulation)
        .output;
  }
};

TEST(CampaignRig, DataOfTheSimulatedPlantGiveTheSimulatedCampaignRoundForRound) {
  SimulatedRig rig;
  const JobResult simulated = RunJob(rig.simulated);
  ASSERT_TRUE(simulated.Done()) << simulated.error->rule;
  const CampaignResult& expected = Campaign(simulated);
  ASSERT_GE(expected.rounds.size(), 2u);  // the test needs a round after the first

  json spec = ReadExampleSpec("campaign_rig.json");
  for (std::size_t step = 0;; ++step) {
    ASSERT_LE(step, expected.rounds.size());
    const JobResult job = RunJob(ParseJobSpec(spec));
    ASSERT_TRUE(job.Done()) << job.error->field << ": " << job.error->rule;
    const CampaignResult& rig_campaign = Campaign(job);
    // Every round the data cover is the simulated campaign's, number for number: the same
    // code on the same doubles (u = the played signal, offset 0; y = the same simulation).
    ASSERT_EQ(rig_campaign.rounds.size(), step);
    for (std::size_t r = 0; r < step; ++r)
      EXPECT_EQ(WriteJsonValue(rig_campaign.rounds[r]), WriteJsonValue(expected.rounds[r]))
          << "round " << r + 1 << " after step " << step;
    if (!rig_campaign.next) {
      EXPECT_EQ(step, expected.rounds.size());
      EXPECT_EQ(WriteJsonValue(rig_campaign.totals), WriteJsonValue(expected.totals));
      break;
    }
    EXPECT_EQ(rig_campaign.totals.stopped, "awaiting data");
    EXPECT_EQ(rig_campaign.next->round, static_cast<int>(step) + 1);
    const std::vector<double> y = rig.Play(rig_campaign.next->signal.u.value());
    spec["data"] = {{"u", rig.u}, {"y", y}};
  }
}

TEST(CampaignRig, BadInputsAreRefusedByField) {
  const json rig = ReadExampleSpec("campaign_rig.json");
  json spec = rig;
  spec["campaign"]["rounds"] = 0;
  EXPECT_EQ(RejectedField(spec), "campaign.rounds");
  spec = rig;
  spec["plant_ora"] = {{"pairs", 8}};
  EXPECT_EQ(RejectedField(spec), "plant_ora");
  spec = rig;
  spec["simulation"] = {{"method", "exact"}};
  EXPECT_EQ(RejectedField(spec), "simulation");
  spec = rig;
  spec["campaign"]["seed"] = 3;
  EXPECT_EQ(RejectedField(spec), "campaign.seed");
  spec = rig;
  spec["data"] = {{"u", {1.0, 2.0}}, {"y", {1.0}}};
  EXPECT_EQ(RejectedField(spec), "data");
  spec = rig;
  spec["data"] = {{"u", {1.0, 2.0}}, {"y", {1.0, 2.0}}, {"t", {0.0, 0.1}}};
  EXPECT_EQ(RejectedField(spec), "data.t");  // sampling_time is 0.05 s
  json simulated = ReadExampleSpec("campaign.json");
  simulated["data"] = {{"u", {1.0}}, {"y", {1.0}}};
  EXPECT_EQ(RejectedField(simulated), "data");  // a simulated plant gives its own data
}

TEST(CampaignRig, DataEndingInsideARoundOrAfterTheCampaignFailTheJobNamingDataU) {
  json spec = ReadExampleSpec("campaign_rig.json");
  const JobResult first = RunJob(ParseJobSpec(spec));
  ASSERT_TRUE(first.Done());
  const std::vector<double>& signal = Campaign(first).next->signal.u.value();
  SimulatedRig rig;
  std::vector<double> y = rig.Play(signal);
  std::vector<double> u = rig.u;
  u.pop_back();
  y.pop_back();
  spec["data"] = {{"u", u}, {"y", y}};
  const JobResult short_data = RunJob(ParseJobSpec(spec));
  ASSERT_FALSE(short_data.Done());
  EXPECT_EQ(short_data.error->field, "data.u");

  json one_round = ReadExampleSpec("campaign_rig.json");
  one_round["campaign"]["rounds"] = 1;
  const std::vector<double> full_y = rig.Play({});
  std::vector<double> extra_u = rig.u, extra_y = full_y;
  extra_u.push_back(0.0);
  extra_y.push_back(0.0);
  one_round["data"] = {{"u", extra_u}, {"y", extra_y}};
  const JobResult too_long = RunJob(ParseJobSpec(one_round));
  ASSERT_FALSE(too_long.Done());
  EXPECT_EQ(too_long.error->field, "data.u");
}

}  // namespace
}  // namespace foid
