#pragma once

#include <ostream>

#include "core/job/advice_result.h"

namespace foid::client {

/// The text of an advise job's result.advice (core/job/advise_jobs.h): the criterion, the
/// input and reference, one row per candidate ORA with its units, the choice and warnings.
void PrintAdvice(const result::Advice& advice, std::ostream& out);

}  // namespace foid::client
