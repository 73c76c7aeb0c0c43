#pragma once

#include <vector>

#include "core/job/job_result.h"
#include "core/job/job_runner.h"

namespace foid {

/// An experiment in mode "min-power" (docs/reproduction.md, "minimum power by Monte-Carlo"): the
/// least-costly design gives the spectrum shape c* and the asymptotic answer P* = c*_0;
/// SearchMinimumPower then finds the least power s·P* at which the share of the experiment.runs
/// Monte-Carlo estimates inside the application set reaches experiment.probability. One unit: the
/// levels run in sequence, each choosing the next. Result: monte_carlo.min_power {asymptotic_power,
/// monte_carlo_power, ratio, probability, runs, steps, confidence_interval, …}.
JobResult RunMinPowerExperiment(const JobSpec& spec, const PlantModel& model,
                                const std::vector<int>& free);

}  // namespace foid
