#include "core/job/amplitude_design.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>

#include "core/invalid_argument.h"
#include "core/job/signal_section.h"
#include "core/invariant.h"

namespace foid {
namespace {

// A/D/E solves under an amplitude bound: the second is the fixed point when only a power bound
// binds (the design's shape does not change with it); an application constraint or a spectrum
// bound may move the shape, and a few more solves settle it.
constexpr int kMaxAmplitudeSolves = 6;
// The min-power signal is scaled this much above the exact power its information needs, so
// that the check with the realized information is satisfied after rounding.
constexpr double kRequirementSafety = 1.0 + 1e-9;

const char* FamilyName(const JobSpec& spec) { return ToString(spec.design.signal.family); }

// The family's signal of the design's c at its own power, without the bound's scaling.
RealizedSignal Realize(const JobSpec& spec, const DiscreteOeModel& model, const InputDesign& design,
                       bool fit_to_bound) {
  SignalOptions options = spec.design.signal;
  if (!fit_to_bound) options.amplitude_bound.reset();
  if (options.family != SignalFamily::kGaussian) {
    const std::size_t period = options.period == 0 ? static_cast<std::size_t>(spec.samples) : options.period;
    options.lead_in = spec.design.signal_lead_in.value_or(DefaultLeadIn(model, period));
  }
  RealizedSignal signal = RealizeSignal(design.c, static_cast<std::size_t>(spec.samples), options);
  signal.amplitude_bound = spec.design.signal.amplitude_bound;
  return signal;
}

void Finish(const JobSpec& spec, const DiscreteOeModel& model, const std::vector<int>& free,
            const std::optional<ApplicationRequirement>& requirement, SignalDesign& out) {
  out.cost = CostOfSignal(out.signal, model, free, spec.noise_variance, out.designed.design.fim,
                          requirement, PriorInformationOf(spec));
}

// The least-costly design, then the family's signal scaled to the least power whose realized
// information meets the requirement.
void DesignMinPower(const JobSpec& spec, const DiscreteOeModel& model, const std::vector<int>& free,
                    const InputDesignProblem& problem,
                    const std::optional<ApplicationRequirement>& requirement,
                    const std::function<SpecDesign(const InputDesignProblem&)>& solve,
                    SignalDesign& out) {
  // An invariant, not a caller error: ParseJobSpec refuses a min-power design without its
  // application set, which is what the signal's power is scaled to meet.
  FOID_INVARIANT(requirement);
  const double bound = *spec.design.signal.amplitude_bound;
  out.designed = solve(problem);
  if (out.designed.error) return;
  const double least_power = out.designed.design.power;
  if (least_power > bound * bound) {
    out.designed.error = JobError(
        "design.signal.amplitude_bound",
        "no signal with |u − u0| ≤ u_max = " + FormatValue(bound) +
            " has a mean square above u_max² = " + FormatValue(bound * bound) +
            " (input units)², and the least-costly design needs P* = " + FormatValue(least_power) +
            " (input units)²: raise the amplitude bound to at least √P* = " +
            FormatValue(std::sqrt(least_power)) + " or relax the application requirement");
    return;
  }
  RealizedSignal signal = Realize(spec, model, out.designed.design, false);
  const Eigen::MatrixXd fim =
      RealizedFisherInformation(model, free, spec.noise_variance, signal.deviation, signal.lead_in);
  const ApplicationCheck check =
      CheckApplicationInformation(fim, signal.sample_power, spec.samples, *requirement,
                                  problem.prior_information);
  if (check.power_needed == 0.0 && problem.prior_information.size() > 0) {
    out.designed.error = JobError("design.prior_information",
                                  "the prior information alone meets the application "
                                  "requirement: no new experiment is needed");
    return;
  }
  if (!std::isfinite(check.power_needed) || check.power_needed <= 0.0) {
    out.designed.error = JobError(
        "design.signal.type",
        std::string("the ") + FamilyName(spec) +
            " signal of the least-costly spectrum carries no information in some direction of θ "
            "(its realized Fisher information is singular): no scale of it meets the requirement");
    return;
  }
  const double factor = std::sqrt(check.power_needed / signal.sample_power) * kRequirementSafety;
  out.signal = ScaleSignal(signal, factor);
  out.steps.push_back({least_power, out.signal.sample_power, out.signal.peak, factor});
  if (out.signal.peak > bound) {
    out.designed.error = JobError(
        "design.signal.amplitude_bound",
        std::string("the ") + FamilyName(spec) +
            " signal that meets the application requirement (power " +
            FormatValue(out.signal.sample_power) + " (input units)², crest factor " +
            FormatValue(out.signal.crest_factor) + ") peaks at |u − u0| = " +
            FormatValue(out.signal.peak) + " > u_max = " + FormatValue(bound) +
            ": a family of lower crest factor (binary: 1) or a larger bound is needed");
    return;
  }
  Finish(spec, model, free, requirement, out);
}

// A/D/E: the bound the objective carries, scaled by (u_max/peak)² until the signal fits.
void DesignLargestFit(const JobSpec& spec, const DiscreteOeModel& model, const std::vector<int>& free,
                      InputDesignProblem problem,
                      const std::optional<ApplicationRequirement>& requirement,
                      const std::function<SpecDesign(const InputDesignProblem&)>& solve,
                      SignalDesign& out) {
  const double bound = *spec.design.signal.amplitude_bound;
  // The amplitude limits the power unless the spec's own power bound is below what fits.
  bool amplitude_limited = !problem.power_bound || *problem.power_bound > bound * bound;
  if (!problem.power_bound && !problem.spectrum_bound) problem.power_bound = bound * bound;
  if (problem.power_bound) problem.power_bound = std::min(*problem.power_bound, bound * bound);
  for (int solve_count = 1;; ++solve_count) {
    out.designed = solve(problem);
    if (out.designed.error) return;
    out.signal = Realize(spec, model, out.designed.design, true);
    const double fit = out.signal.scale;  // u_max / peak when the bound scaled it, else 1
    out.steps.push_back({problem.power_bound ? *problem.power_bound : *problem.spectrum_bound,
                         out.designed.design.power, out.signal.peak / fit, fit});
    // Within a part in 10^6 of the bound, or out of solves: the scaled signal is the answer.
    if (fit >= 1.0 - 1e-6 || solve_count == kMaxAmplitudeSolves) break;
    amplitude_limited = true;
    if (problem.power_bound) *problem.power_bound *= fit * fit;
    if (problem.spectrum_bound) *problem.spectrum_bound *= fit * fit;
  }
  // The solves settle the power to a part in 10^6; the largest signal that fits touches u_max.
  if (amplitude_limited) out.signal = TouchBound(out.signal, bound);
  Finish(spec, model, free, requirement, out);
}

}  // namespace

SignalDesign DesignSignal(const JobSpec& spec, const DiscreteOeModel& model,
                          const std::vector<int>& free, InputDesignProblem problem,
                          const std::optional<ApplicationRequirement>& requirement,
                          const std::function<SpecDesign(const InputDesignProblem&)>& solve) {
  SignalDesign out;
  if (!spec.design.signal.amplitude_bound) {
    out.designed = solve(problem);
    if (out.designed.error) return out;
    out.signal = Realize(spec, model, out.designed.design, false);
    Finish(spec, model, free, requirement, out);
  } else if (problem.objective == DesignObjective::kMinPower) {
    DesignMinPower(spec, model, free, problem, requirement, solve, out);
  } else {
    DesignLargestFit(spec, model, free, std::move(problem), requirement, solve, out);
  }
  return out;
}

}  // namespace foid
