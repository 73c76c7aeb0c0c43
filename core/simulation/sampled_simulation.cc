#include "core/simulation/sampled_simulation.h"

#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "core/invalid_argument.h"
#include "core/model/zero_order_hold.h"
#include "core/sample_limit.h"
#include "core/simulation/arkode_simulation.h"
#include "core/simulation/sundials_support.h"
#include "core/simulation/white_noise.h"
#include "core/invariant.h"

namespace foid {
namespace {

void ValidateArguments(const StateSpace& plant, const std::vector<double>& input,
                       double sampling_period_s, double noise_variance,
                       const SimulationOptions& options) {
  // A discrete or malformed plant cannot come from user input, only from a caller bug.
  const int n = plant.states();
  FOID_INVARIANT(!plant.is_discrete() && plant.a.cols() == n && plant.b.size() == n &&
                 plant.c.size() == n);
  RequireFinite(sampling_period_s, "sampling_time");
  Require(sampling_period_s > 0.0, "sampling_time",
          "must be > 0 seconds (got " + FormatValue(sampling_period_s) + ")");
  RequireFinite(noise_variance, "noise_variance");
  Require(noise_variance >= 0.0, "noise_variance",
          "must be >= 0 (got " + FormatValue(noise_variance) + ")");
  Require(!input.empty(), "input", "must have at least one sample");
  Require(input.size() <= kMaxSignalSamples, "input",
          "must have at most 10^7 samples (got " + std::to_string(input.size()) + ")");
  for (std::size_t k = 0; k < input.size(); ++k) {
    // The field name is built only on failure: a string per sample would cost more than
    // the whole exact recursion.
    if (!std::isfinite(input[k])) {
      RequireFinite(input[k], "input.samples[" + std::to_string(k) + "]");
    }
  }
  RequireFinite(options.relative_tolerance, "options.relative_tolerance");
  Require(options.relative_tolerance > 0.0, "options.relative_tolerance",
          "must be > 0 (got " + FormatValue(options.relative_tolerance) + ")");
  RequireFinite(options.absolute_tolerance, "options.absolute_tolerance");
  Require(options.absolute_tolerance > 0.0, "options.absolute_tolerance",
          "must be > 0 (got " + FormatValue(options.absolute_tolerance) + ")");
  Require(options.max_steps_per_sample > 0, "options.max_steps_per_sample",
          "must be > 0 (got " + std::to_string(options.max_steps_per_sample) + ")");
}

using sundials::CaptureError;
using sundials::FailedCall;
using sundials::Fail;
using sundials::HeldInputSystem;
using sundials::Jacobian;
using sundials::RightHandSide;

struct CvodeDeleter {
  void operator()(void* memory) const { CVodeFree(&memory); }
};
using CvodeHandle = std::unique_ptr<void, CvodeDeleter>;

// Adds the counters of the integration since the last (re)initialization, which resets
// them. Returns the failing call's name or nullptr.
const char* AccumulateCounters(void* cvode, SimulationDiagnostics& diagnostics, int& flag) {
  long steps = 0;
  long rhs = 0;
  long jacobians = 0;
  long linear_solver_rhs = 0;  // difference-quotient Jacobians only; 0 with ours
  if ((flag = CVodeGetNumSteps(cvode, &steps)) < 0) return "CVodeGetNumSteps";
  if ((flag = CVodeGetNumRhsEvals(cvode, &rhs)) < 0) return "CVodeGetNumRhsEvals";
  if ((flag = CVodeGetNumJacEvals(cvode, &jacobians)) < 0) return "CVodeGetNumJacEvals";
  if ((flag = CVodeGetNumLinRhsEvals(cvode, &linear_solver_rhs)) < 0) {
    return "CVodeGetNumLinRhsEvals";
  }
  diagnostics.internal_steps += steps;
  diagnostics.rhs_evaluations += rhs + linear_solver_rhs;
  diagnostics.jacobian_evaluations += jacobians;
  return nullptr;
}

// Configures fresh CVODE memory `mem` to integrate `system` from `state`.
FailedCall ConfigureCvode(void* mem, N_Vector state, SUNLinearSolver linear_solver,
                          SUNMatrix matrix, HeldInputSystem& system, std::string& last_error,
                          const SimulationOptions& options) {
  int flag = 0;
  if ((flag = CVodeSetErrHandlerFn(mem, CaptureError, &last_error)) < 0) {
    return {"CVodeSetErrHandlerFn", flag};
  }
  if ((flag = CVodeInit(mem, RightHandSide, 0.0, state)) < 0) return {"CVodeInit", flag};
  if ((flag = CVodeSStolerances(mem, options.relative_tolerance, options.absolute_tolerance)) < 0) {
    return {"CVodeSStolerances", flag};
  }
  if ((flag = CVodeSetUserData(mem, &system)) < 0) return {"CVodeSetUserData", flag};
  if ((flag = CVodeSetMaxNumSteps(mem, options.max_steps_per_sample)) < 0) {
    return {"CVodeSetMaxNumSteps", flag};
  }
  if ((flag = CVodeSetLinearSolver(mem, linear_solver, matrix)) < 0) {
    return {"CVodeSetLinearSolver", flag, true};
  }
  if ((flag = CVodeSetJacFn(mem, Jacobian)) < 0) return {"CVodeSetJacFn", flag, true};
  return {};
}

// Integrates `state` from t_start to t_end with the input held at its current value. A
// restart (CVodeReInit) is needed only where the held input changed: there x' jumps, and
// BDF's history from the previous interval would straddle the kink (without the restart
// CVODE's error test fails repeatedly at the first step past it at the default tolerances).
// Where u(k) = u(k−1) the solution is smooth across t_start and CVODE goes on with its
// history, order and step size. The counters cover the integration since the last restart,
// which resets them, so they are added to `diagnostics` before each restart and, by the
// caller, at the end.
FailedCall IntegrateSample(void* mem, N_Vector state, double t_start, double t_end, bool restart,
                           SimulationDiagnostics& diagnostics) {
  int flag = 0;
  if (restart) {
    if (const char* call = AccumulateCounters(mem, diagnostics, flag)) return {call, flag};
    if ((flag = CVodeReInit(mem, t_start, state)) < 0) return {"CVodeReInit", flag};
  }
  // Never evaluate the right-hand side beyond the next sample, where u may be different.
  if ((flag = CVodeSetStopTime(mem, t_end)) < 0) return {"CVodeSetStopTime", flag};
  sunrealtype t_reached = t_start;
  const int solve_flag = CVode(mem, t_end, state, &t_reached, CV_NORMAL);
  if (solve_flag < 0) return {"CVode", solve_flag};
  return {};
}

// Adams-Moulton while the plant's fastest mode is at most this many times the sampling
// rate (spectral radius ρ(A)·Ts), BDF beyond. Every sample restarts the multistep method
// from order 1 (the held input jumps), and Adams climbs to high order in fewer steps where its
// smaller stability region does not bind. Measured on 500 white-input samples, Ts = 0.05 s,
// rtol 1e-10 (bench/simulation_bench), Adams against BDF steps: the paper's one pair (ρTs =
// 0.06) 7606 against 18580; 8 pairs to 10^3 rad/s (ρTs = 9.7) 43076 against 103864; 8 pairs to
// 10^5 rad/s (ρTs = 561) 218140 against 216867; 8 pairs to 10^7 rad/s 2.1·10^6 against 296000.
constexpr double kAdamsMaxStiffness = 500.0;

bool PrefersAdams(const StateSpace& plant, double sampling_period_s) {
  return sundials::Stiffness(plant, sampling_period_s) <= kAdamsMaxStiffness;
}

// Fills output[0..] with y(k) = C x(k·Ts) + D u(k); on failure `output` holds the samples
// reached and diagnostics say which call failed, with which flag, at which sample.
bool SimulateWithCvode(const StateSpace& plant, const std::vector<double>& input,
                       double sampling_period_s, const SimulationOptions& options,
                       std::vector<double>& output, SimulationDiagnostics& diagnostics) {
  const int n = plant.states();
  const bool adams = PrefersAdams(plant, sampling_period_s);
  diagnostics.solver = adams ? "cvode-adams" : "cvode-bdf";
  // Both outlive the CVODE memory that points at them.
  std::string last_error;
  HeldInputSystem system{&plant, 0.0};
  const auto failure = [&](const FailedCall& failed, const std::string& where) {
    char* name = failed.linear_solver ? CVodeGetLinReturnFlagName(failed.flag)
                                      : CVodeGetReturnFlagName(failed.flag);
    return Fail(diagnostics, sundials::DescribeFailedCall(failed, name, where), last_error);
  };
  const std::string setup = "during setup";

  int context_flag = 0;
  const sundials::ContextHandle context = sundials::CreateContext(context_flag);
  if (!context) {
    return Fail(diagnostics, "SUNContext_Create failed with " + std::to_string(context_flag), "");
  }
  // CVODE integrates in place in this Eigen vector (N_VMake_Serial does not copy it).
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  const sundials::VectorHandle state(N_VMake_Serial(n, x.data(), context.get()));
  const sundials::MatrixHandle matrix(SUNDenseMatrix(n, n, context.get()));
  if (!state || !matrix) return Fail(diagnostics, "SUNDIALS allocation failed " + setup, "");
  const sundials::LinearSolverHandle linear_solver(
      SUNLinSol_Dense(state.get(), matrix.get(), context.get()));
  // Both with Newton iterations on the exact Jacobian A (one iteration: the system is linear).
  const CvodeHandle cvode(CVodeCreate(adams ? CV_ADAMS : CV_BDF, context.get()));
  if (!linear_solver || !cvode) return Fail(diagnostics, "CVODE allocation failed " + setup, "");
  if (const FailedCall failed = ConfigureCvode(cvode.get(), state.get(), linear_solver.get(),
                                               matrix.get(), system, last_error, options);
      failed.call) {
    return failure(failed, setup);
  }

  // CVodeInit has just started the integration at t = 0; later samples restart only where
  // the held input jumps.
  FailedCall failed;
  const std::optional<sundials::SampleInterval> stopped = sundials::IntegrateSampleBySample(
      plant, input, sampling_period_s, x, system, output,
      [&](const sundials::SampleInterval& interval) {
        failed = IntegrateSample(cvode.get(), state.get(), interval.start_s, interval.end_s,
                                 interval.input_jumped, diagnostics);
        return failed.call == nullptr;
      });
  if (stopped) {
    int flag = 0;
    AccumulateCounters(cvode.get(), diagnostics, flag);  // best effort: the failure is reported
    return failure(failed, sundials::Describe(*stopped));
  }
  int flag = 0;
  if (const char* call = AccumulateCounters(cvode.get(), diagnostics, flag)) {
    return failure({call, flag}, "after the last sample");
  }
  return true;
}

void SimulateWithRecursion(const StateSpace& plant, const std::vector<double>& input,
                           double sampling_period_s, std::vector<double>& output) {
  const StateSpace discrete = DiscretizeZeroOrderHold(plant, sampling_period_s);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(plant.states());
  Eigen::VectorXd next(plant.states());
  for (const double u : input) {
    output.push_back((discrete.c * x)(0) + discrete.d * u);
    next.noalias() = discrete.a * x;
    next += discrete.b * u;
    x.swap(next);
  }
}

}  // namespace

SampledSimulation SimulateSampled(const StateSpace& continuous_plant,
                                  const std::vector<double>& input, double sampling_period_s,
                                  double noise_variance, std::uint64_t noise_seed,
                                  const SimulationOptions& options) {
  ValidateArguments(continuous_plant, input, sampling_period_s, noise_variance, options);
  SampledSimulation result;
  result.input = input;
  result.noiseless_output.reserve(input.size());
  SimulationDiagnostics& diagnostics = result.diagnostics;
  if (options.method == SimulationMethod::kExactRecursion) {
    diagnostics.solver = "exact-zoh";
    SimulateWithRecursion(continuous_plant, input, sampling_period_s, result.noiseless_output);
  } else if (continuous_plant.states() == 0) {
    // SUNDIALS cannot integrate an empty state; a static gain needs no integration.
    diagnostics.solver = options.method == SimulationMethod::kArkode ? "arkode-erk" : "cvode-bdf";
    for (const double u : input) result.noiseless_output.push_back(continuous_plant.d * u);
  } else if (options.method == SimulationMethod::kArkode) {
    SimulateWithArkode(continuous_plant, input, sampling_period_s, options,
                       result.noiseless_output, diagnostics);
  } else {
    SimulateWithCvode(continuous_plant, input, sampling_period_s, options, result.noiseless_output,
                      diagnostics);
  }

  // After a failure only the samples reached are reported; the noise of sample k does not
  // depend on how many samples were reached.
  const std::size_t reached = result.noiseless_output.size();
  const std::vector<double> noise = WhiteGaussianNoise(reached, noise_variance, noise_seed);
  result.time_s.resize(reached);
  result.output.resize(reached);
  for (std::size_t k = 0; k < reached; ++k) {
    result.time_s[k] = static_cast<double>(k) * sampling_period_s;
    result.output[k] = result.noiseless_output[k] + noise[k];
  }
  return result;
}

}  // namespace foid
