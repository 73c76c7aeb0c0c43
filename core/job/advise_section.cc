#include "core/job/advise_section.h"

#include <cmath>
#include <string>

#include "core/design/ora_advisor.h"
#include "core/invalid_argument.h"

namespace foid {

void ReadAdviseSection(JsonObjectReader advise, JobSpec& spec) {
  if (auto pairs = advise.OptionalInteger("max_pairs")) {
    Require(*pairs >= 1 && *pairs <= 20, "advise.max_pairs",
            "must be an integer from 1 to 20 (the reference has 50 pairs; got " +
                std::to_string(*pairs) + ")");
    spec.advise.max_pairs = static_cast<int>(*pairs);
  }
  if (auto power = advise.OptionalNumber("input_power")) {
    Require(!spec.advise.has_design, "advise.input_power",
            "is for a spec without a design (with one, the designed spectrum is the input)");
    Require(*power > 0.0 && *power <= 1e12, "advise.input_power",
            "must be > 0 and at most 1e12 (input units)² (got " + FormatValue(*power) + ")");
    spec.advise.input_power = *power;
  }
  advise.Finish();
}

void RequireFinerReference(const JobSpec& spec) {
  Require(IsFinerReference(spec.plant_ora, spec.model_ora, spec.sampling_period_s, spec.samples,
                           spec.advise.max_pairs),
          "plant_ora",
          "is the advisor's reference: it needs more pairs than advise.max_pairs (" +
              std::to_string(spec.advise.max_pairs) +
              ") and a band containing every candidate band (the data band [2π/(N Ts), π/Ts] "
              "widened by 3 decades); omit it for the default, 50 pairs over 5 decades wider");
}

}  // namespace foid
