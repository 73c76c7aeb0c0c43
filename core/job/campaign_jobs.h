#pragma once

#include "core/job/job_result.h"
#include "core/job/job_spec.h"

namespace foid {

/// The `campaign` job: sequential design on the simulated plant. One record of samples grows
/// round by round; round r (1 … campaign.rounds)
///   1. builds the model (model_ora, ZOH) at the current estimate of k/(T s^α + 1) (round 1:
///      campaign.guess) and designs at it as a design job would (design section, N =
///      samples_per_round), with prior_information = the realized information of the record
///      so far at that model (RealizedFisherInformation with noise_variance; none in round 1);
///   2. appends the signal the design ends in (its deviation v, lead-in included) to the
///      record and simulates the true plant (plant, plant_ora) on the whole record from rest,
///      with campaign.seed's noise (the same seed every round, so earlier samples do not change);
///   3. fits k, T, α directly to the record (from the current estimate), builds the model at
///      the fit and fits the OE model's free parameters from it (identification settings);
///   4. checks ε_SI ⊂ Θapp at the estimate: N_record M ⪰ κ V''app, M the realized information
///      of the record at the model of the fit (λ0) and V''app there — the very prior and
///      requirement the next round would design with, so a failed check always leaves the
///      next design something to add.
/// It stops after the first round whose check holds (campaign.stop "requirement") or after
/// every round. A round whose design fails (an infeasible bound, or a model at the estimate
/// that no design can use) ends the job failed with the design's error, naming the round, and
/// the rounds before it. Deterministic: the same spec gives the same numbers.
///
/// On a rig (campaign.on_rig: the spec has no plant) step 2 takes the round's samples from
/// spec.data instead of simulating: u − design.signal.offset and y, as many as the round's
/// signal has (lead-in included). The rounds the data cover are run as above, with the same
/// designs, fits and checks; at the first round the data do not reach the job stops with
/// totals.stopped "awaiting data" and `next` holding that round's design point, power and
/// signal (what the rig plays next). Data ending inside a round, or going on after the
/// campaign ended, fail the job naming "data.u". So one function serves both: a rig whose data
/// are the simulated plant's gives the simulated campaign's numbers.
JobResult RunCampaignJob(const JobSpec& spec);

}  // namespace foid
