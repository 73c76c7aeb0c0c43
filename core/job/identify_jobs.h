#pragma once

// The identify job's result pieces beyond the paper: an OE fit from the data alone
// ("model.structure") and the direct fit of k, T and α ("identification.estimate").

#include "core/job/identify_result.h"
#include "core/job/job_result.h"
#include "core/job/job_spec.h"

namespace foid {

/// An identify job with "model": {"structure": …} (no plant): ARX → SRIV → PEM on the data.
/// result.model is the SRIV start (OE polynomials, θ0, free, structure); result.estimate adds
/// the initialization (ARX and SRIV models with their losses, SRIV iterations, whether it
/// was stabilized); result.setup holds only the sampling time and the samples.
JobResult RunStructureIdentify(const JobSpec& spec);

/// estimate.fractional of an identify job with "identification.estimate": k, T, α with their
/// standard deviations, the covariance, the fit's loss and status, the model ORA it used, and
/// the bias that ORA puts on the fit. The fit starts at the plant's k, T, α.
result::FractionalEstimate FractionalEstimateResult(const JobSpec& spec);

}  // namespace foid
