#pragma once

#include <ostream>

#include "core/job/design_result.h"

namespace foid::client {

/// The text of a result's "signal" (core/job/design_result.h): the family and how it was
/// made, its power, peak, crest factor and scale, the share of the designed information it
/// keeps and the application check with its own information. Lines start with two spaces.
void PrintSignalSummary(const result::Signal& signal, std::ostream& out);

}  // namespace foid::client
