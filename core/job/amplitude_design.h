#pragma once

// A design that ends in a signal a rig can play: the SDP's spectrum realized in the spec's
// signal family and, under an amplitude bound |u − u0| ≤ u_max, the power chosen so that the
// realized signal both fits the bound and does what the objective asks of it.

#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Dense>
#include "core/design/input_design.h"
#include "core/job/design_result.h"
#include "core/job/job_error.h"
#include "core/job/job_spec.h"
#include "core/job/signal_jobs.h"
#include "core/simulation/signal_family.h"

namespace foid {

/// The design of a spec with the design job's descriptions (core/job/design_jobs.h).
struct SpecDesign {
  InputDesign design;
  DesignResult report;             ///< What the design job reports, less the signal.
  std::optional<JobError> error;   ///< Why no design was found.
};

/// A design and the signal it ends in.
struct SignalDesign {
  SpecDesign designed;
  RealizedSignal signal;  ///< Meaningful only when designed.error is null.
  SignalCost cost;        ///< Likewise.
  /// The amplitude-limited search, one entry a solve; empty without an amplitude bound.
  std::vector<result::AmplitudeStep> steps;
};

/// Solves the design by `solve` and realizes it with spec.design.signal:
/// - no amplitude bound: one solve, the signal at the spectrum's power;
/// - A-, D-, E-optimal with u_max: the largest power the family fits in the bound. The bound
///   the objective carries (design.power_bound and/or spectrum_bound, else a power bound of
///   u_max², above which no |u − u0| ≤ u_max signal has its mean square) is multiplied by
///   (u_max / peak)² and the design solved again while the realized peak exceeds u_max
///   (at most 6 solves; the shape of an A/D/E design with a power bound alone does not depend
///   on the bound, so the second solve is already the fixed point); the last signal is scaled
///   to touch the bound.
/// - min-power with u_max: the least-costly P* first; P* > u_max² is infeasible for every
///   family (design.signal.amplitude_bound names both numbers). Otherwise the family's signal
///   of c* is scaled to the least power at which its own information meets the application
///   requirement, and refused if its peak then exceeds u_max.
/// `requirement` is the application requirement the min-power search and the checks use.
SignalDesign DesignSignal(const JobSpec& spec, const DiscreteOeModel& model,
                          const std::vector<int>& free, InputDesignProblem problem,
                          const std::optional<ApplicationRequirement>& requirement,
                          const std::function<SpecDesign(const InputDesignProblem&)>& solve);

}  // namespace foid
