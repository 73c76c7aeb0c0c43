#pragma once

// An identify job's measured data on their way into the fit: the preprocessing the spec
// asks for ("identification.preprocess") and the warnings where the data and the model
// disagree. Warnings are values in the result ("result.warnings"), not errors: the fit runs.

#include <string>
#include <vector>

#include "core/job/identify_result.h"
#include "core/job/job_spec.h"

namespace foid {

/// Warnings on an identify job's data as given and its sampling:
/// - an output offset, ȳ − G(0)·ū (G the spec's plant; ȳ alone without one), exceeds a
///   quarter of the output's standard deviation while identification.preprocess is "none":
///   an operating point would be fitted as the plant's response;
/// - the Nyquist frequency π/Ts lies below model_ora's band: the data cannot show the
///   dynamics the ORA approximates.
std::vector<std::string> IdentifyDataWarnings(const JobSpec& spec);

/// Applies spec.data_preprocessing to spec.data_u and spec.data_y in place and returns what
/// was removed from each channel (only the method for "none", which changes nothing).
result::Preprocess PreprocessIdentifyData(JobSpec& spec);

}  // namespace foid
