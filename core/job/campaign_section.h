#pragma once

// The "campaign" section of a campaign job (docs/job-spec.md, "campaign").

#include "core/job/job_spec.h"
#include "core/job/json_reader.h"

namespace foid {

/// Rounds of one campaign: each adds a design, a simulation of every sample so far and two
/// fits, so the work grows with rounds² (job_work_bounds.h bounds the total).
inline constexpr int kMaximumCampaignRounds = 50;

/// Reads {rounds, samples_per_round, stop, guess {gain, time_constant, alpha}, seed} into
/// spec.campaign and sets spec.samples to samples_per_round. Throws InvalidArgument naming
/// the field: "campaign.rounds" (1 … 50), "campaign.samples_per_round" (10 … 10^6),
/// "campaign.stop" ("requirement" or "rounds"), "campaign.guess.*" (k ≠ 0, T > 0,
/// 0 < α < 2), and the unknown fields.
void ReadCampaignSection(JsonObjectReader campaign, JobSpec& spec);

/// What a campaign needs of the rest of the spec: a plant k/(T s^α + 1) ("plant"), a design
/// with an application requirement ("design.application"; constraint or check) computed from
/// the model ("design.application.criterion": V''app changes with the estimate), no robust
/// scenarios ("design.robust") and no prior of its own ("design.prior_information").
void RequireCampaignDesign(const JobSpec& spec);

}  // namespace foid
