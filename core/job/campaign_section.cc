#include "core/job/campaign_section.h"

#include <string>

#include "core/invalid_argument.h"
#include "core/job/design_section.h"

namespace foid {
namespace {

const std::vector<std::string> kCampaignFields = {"rounds", "samples_per_round", "stop", "guess",
                                                  "seed"};
const std::vector<std::string> kGuessFields = {"gain", "time_constant", "alpha"};

FractionalInertialParameters ReadGuess(JsonObjectReader guess) {
  guess.RejectUnknownFields(kGuessFields);
  FractionalInertialParameters out;
  out.gain = guess.Number("gain");
  Require(out.gain != 0.0, "campaign.guess.gain", "must be non-zero");
  out.time_constant_s = guess.Number("time_constant");
  Require(out.time_constant_s > 0.0, "campaign.guess.time_constant",
          "must be > 0 s (got " + FormatValue(out.time_constant_s) + ")");
  out.alpha = guess.Number("alpha");
  Require(out.alpha > 0.0 && out.alpha < 2.0, "campaign.guess.alpha",
          "must be in (0, 2), the range the fractional fit covers (got " + FormatValue(out.alpha) + ")");
  guess.Finish();
  return out;
}

}  // namespace

void ReadCampaignSection(JsonObjectReader campaign, JobSpec& spec) {
  campaign.RejectUnknownFields(kCampaignFields);
  CampaignSpec& out = spec.campaign;
  if (auto rounds = campaign.OptionalInteger("rounds")) {
    Require(*rounds >= 1 && *rounds <= kMaximumCampaignRounds, "campaign.rounds",
            "must be from 1 to " + std::to_string(kMaximumCampaignRounds) + " (got " +
                std::to_string(*rounds) + ")");
    out.rounds = static_cast<int>(*rounds);
  }
  if (auto samples = campaign.OptionalInteger("samples_per_round")) {
    // 10: enough samples for the three-parameter fit after the first round.
    Require(*samples >= 10 && *samples <= 1'000'000, "campaign.samples_per_round",
            "must be from 10 to 10^6 (got " + std::to_string(*samples) + ")");
    out.samples_per_round = *samples;
  }
  const std::string stop = campaign.OptionalString("stop").value_or("requirement");
  Require(stop == "requirement" || stop == "rounds", "campaign.stop",
          "must be \"requirement\" (stop at the first round that meets it) or \"rounds\" (run "
          "every round) (got \"" + stop + "\")");
  out.stop = stop == "requirement" ? CampaignStop::kRequirement : CampaignStop::kRounds;
  out.guess = ReadGuess(campaign.Object("guess"));
  Require(!out.on_rig || !campaign.Has("seed"), "campaign.seed",
          "seeds the simulated plant's noise; a campaign on a rig (no plant) measures its noise");
  out.seed = ReadSeed(campaign, "seed", 1);
  campaign.Finish();
  spec.samples = out.samples_per_round;
}

void RequireCampaignDesign(const JobSpec& spec) {
  Require(spec.alpha.has_value(), "plant",
          "a campaign needs the plant as {gain, time_constant, alpha} (the form it fits)");
  Require(spec.design.has_application, "design.application",
          "a campaign needs an application requirement (it stops when the estimate meets it; "
          "mode \"check\" lets an A-, D- or E-optimal round spend its power bound without it "
          "as a constraint)");
  Require(spec.design.criterion != DesignCriterion::kHessian, "design.application.criterion",
          "a campaign recomputes V''app at every estimate: use \"relative-frequency-error\" or "
          "\"frequency-error\"");
  Require(!spec.design.robust, "design.robust", "is not for campaigns");
  Require(!spec.design.prior_information, "design.prior_information",
          "is set by the campaign itself (the information of the rounds before)");
}

}  // namespace foid
