#pragma once

// The identify job's result pieces beyond the paper: an OE fit from the data alone
// ("model.structure") and the direct fit of k, T and α ("identification.estimate").

#include <nlohmann/json.hpp>

#include "core/identification/oe_identification.h"
#include "core/job/job_spec.h"
#include "core/model/discrete_oe_model.h"
#include "core/model/ora.h"

namespace foid {

/// {b, f, nk, ts} of an OE model.
nlohmann::json OeModelJson(const DiscreteOeModel& model);

/// {band, pairs[, method, refined_b, refined_d]}.
nlohmann::json OraJson(const OraOptions& ora);

/// The "estimate" object of an identify result: {b, f, nk, ts, theta, free, covariance,
/// standard_deviation, noise_variance, loss, fit, iterations, status}.
nlohmann::json OeEstimateJson(const OeEstimate& estimate);

/// An identify job with "model": {"structure": …} (no plant): ARX → SRIV → PEM on the data.
/// result.model is the SRIV start {b, f, nk, ts, theta0, free, structure}; result.estimate
/// adds "initialization": {method, arx {b, f, loss}, instrumental {b, f, loss, iterations},
/// stabilized}; result.setup is {sampling_time, samples}.
nlohmann::json RunStructureIdentify(const JobSpec& spec);

/// estimate.fractional of an identify job with "identification.estimate": {gain,
/// time_constant, alpha, standard_deviation {…}, estimated, covariance, noise_variance, loss,
/// iterations, status, model_ora, ora_bias {gain, time_constant, alpha, reference_ora}}.
/// The fit starts at the plant's k, T, α and uses the model ORA (model_ora).
nlohmann::json FractionalEstimateJson(const JobSpec& spec);

}  // namespace foid
