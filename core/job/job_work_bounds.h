#pragma once

#include <cstdint>

#include "core/job/job_spec.h"

namespace foid {

/// Bounds on the work one job may ask for, checked when a spec is parsed (so `foid run`,
/// `foid submit` and foidd's admission agree, and a spec foidd admits has bounded rows,
/// frames and run time). docs/limits-and-faults.md "Limits" lists them with their reasons.
inline constexpr std::int64_t kMaximumExperimentRuns = 100'000;        ///< runs × power bounds
inline constexpr std::int64_t kMaximumSimulatedSamples = 1'000'000'000;  ///< × samples
inline constexpr int kMaximumModelStates = 200;
/// An experiment's rows carry their realized inputs while power bounds × samples is at most
/// this (the longest simulation a spec may ask for), and none beyond.
inline constexpr std::int64_t kMaximumExperimentSignalSamples = 10'000'000;
/// The record a campaign fits in its last round: rounds × samples_per_round.
inline constexpr std::int64_t kMaximumCampaignRecordSamples = 10'000'000;

/// Upper bound of the states of the rational model ApproximateFractionalPlant builds for
/// `plant` with `pairs` ORA pairs: one integrator per unit of the highest order, and for each
/// distinct fractional part of the terms an operator of at most 2 · pairs states (the ORA
/// and the inverse of the leading one). Cheap: no realization is built.
int ModelStatesBound(const FractionalTransferFunction& plant, int pairs);

/// The models an advise job builds: "advise.max_pairs" (the largest candidate) and "plant"
/// (the default reference, kDefaultReferencePairs) within kMaximumModelStates.
void RequireBoundedAdvice(const JobSpec& spec);

/// Throws InvalidArgument naming the field and the bound a parsed spec exceeds:
/// "model_ora.pairs" / "plant_ora.pairs" (model states), "design.robust.scenarios" /
/// "design.robust.alpha" (at most 16 scenarios) and "design.robust.alpha[i]" (each
/// scenario's model states), "experiment.runs" (Monte-Carlo
/// identifications), "samples" (samples simulated by an experiment), and for a campaign
/// "campaign.samples_per_round" (its record) and "campaign.rounds" (samples simulated).
void RequireBoundedWork(const JobSpec& spec);

}  // namespace foid
