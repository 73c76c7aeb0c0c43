#pragma once

#include <vector>


#include "core/job/job_result.h"
#include "core/job/job_runner.h"

namespace foid {

/// The spec `foid advise` runs: an advise job as it is; any other kind becomes one that
/// advises on its model_ora. A design or experiment spec's designed spectrum is the input
/// (an experiment's at its largest power bound: the bias power grows with the input's power
/// while λ n / N does not, so the largest bound is the one that decides); a simulate spec's
/// input power is the white input's. An identify spec has no noise variance to compare with
/// and is refused by the advisor ("noise_variance"). Checks RequireBoundedAdvice.
JobSpec AsAdviseSpec(JobSpec spec);

/// The `advise` job (core/design/ora_advisor.h; docs/design.md, "ORA advisor"): Φu from the spec's
/// design (solved here on `model`, the spec's model_ora) or a white input of advise.input_power;
/// the reference is plant_ora when it differs from model_ora and is finer than every candidate,
/// else the default. A design that fails makes the job fail with the design's error (and no
/// advice; `design` then shows the failed spectrum).
JobResult RunAdviseJob(const JobSpec& spec, const PlantModel& model, const std::vector<int>& free);

}  // namespace foid
