#include "core/identification/fractional_order_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/identification/sample_vector.h"
#include "core/invalid_argument.h"
#include "core/identification/oe_identification.h"
#include "core/model/continuous_model.h"
#include "core/model/fractional_plant.h"
#include "core/model/zero_order_hold.h"
#include "core/invariant.h"

namespace foid {
namespace {

constexpr double kAlphaLow = 0.001;
constexpr double kAlphaHigh = 1.999;
constexpr double kFitInitialDamping = 1e-3;
constexpr double kFitMaxDamping = 1e12;
constexpr double kFitMinDamping = 1e-12;
// A step may shrink T by at most this factor, which keeps T > 0 without a hard floor.
constexpr double kTimeConstantShrink = 10.0;

Eigen::VectorXd Simulate(const FractionalInertialParameters& p, const OraOptions& ora,
                         double sampling_period_s, const Eigen::VectorXd& input) {
  const ContinuousModel continuous = ApproximateFractionalPlant(
      FractionalInertialPlant(p.gain, p.time_constant_s, p.alpha), ora);
  const StateSpace discrete = DiscretizeZeroOrderHold(continuous.state_space, sampling_period_s);
  Eigen::VectorXd state = Eigen::VectorXd::Zero(discrete.states());
  Eigen::VectorXd output(input.size());
  for (Eigen::Index t = 0; t < input.size(); ++t) {
    output[t] = discrete.c.dot(state) + discrete.d * input[t];
    state = discrete.a * state + discrete.b * input[t];
  }
  return output;
}

struct Evaluation {
  FractionalInertialParameters parameters;
  Eigen::VectorXd prediction;
  double sum_squares = 0.0;
};

class Problem {
 public:
  Problem(const Eigen::VectorXd& input, const Eigen::VectorXd& output,
          const std::vector<FractionalParameter>& estimated, const OraOptions& ora,
          double sampling_period_s, const FractionalFitOptions& options)
      : input_(input), output_(output), estimated_(estimated), ora_(ora),
        sampling_period_s_(sampling_period_s), options_(options) {}

  Evaluation Evaluate(const FractionalInertialParameters& parameters) const {
    Evaluation out{parameters, Simulate(parameters, ora_, sampling_period_s_, input_), 0.0};
    out.sum_squares = (output_ - out.prediction).squaredNorm();
    return out;
  }

  Eigen::MatrixXd Jacobian(const Evaluation& at) const {
    Eigen::MatrixXd jacobian(input_.size(), static_cast<Eigen::Index>(estimated_.size()));
    for (std::size_t j = 0; j < estimated_.size(); ++j) {
      jacobian.col(static_cast<Eigen::Index>(j)) = Sensitivity(at, estimated_[j]);
    }
    return jacobian;
  }

 private:
  Eigen::VectorXd Sensitivity(const Evaluation& at, FractionalParameter parameter) const {
    const FractionalInertialParameters& p = at.parameters;
    if (parameter == FractionalParameter::kGain) return at.prediction / p.gain;  // ŷ is linear in k
    const double value = p.Get(parameter);
    const double step = parameter == FractionalParameter::kTimeConstant
                            ? options_.difference_step * value
                            : options_.difference_step;
    double low = value - step;
    double high = value + step;
    if (parameter == FractionalParameter::kAlpha && std::floor(low) != std::floor(high)) {
      // One side crosses an integer order, where the ORA model jumps: stay on α's side.
      if (std::floor(low) != std::floor(value)) low = value;
      else high = value;
    }
    FractionalInertialParameters lower = p;
    FractionalInertialParameters upper = p;
    lower.Set(parameter, low);
    upper.Set(parameter, high);
    const Eigen::VectorXd y_low = low == value ? at.prediction : Evaluate(lower).prediction;
    const Eigen::VectorXd y_high = high == value ? at.prediction : Evaluate(upper).prediction;
    return (y_high - y_low) / (high - low);
  }

  const Eigen::VectorXd& input_;
  const Eigen::VectorXd& output_;
  const std::vector<FractionalParameter>& estimated_;
  const OraOptions& ora_;
  double sampling_period_s_;
  const FractionalFitOptions& options_;
};

// p + δ with the bounds applied; false if the trial is not admissible (k = 0).
bool Step(const FractionalInertialParameters& from, const std::vector<FractionalParameter>& estimated,
          const Eigen::VectorXd& delta, FractionalInertialParameters& to) {
  to = from;
  for (std::size_t j = 0; j < estimated.size(); ++j) {
    const FractionalParameter parameter = estimated[j];
    double value = from.Get(parameter) + delta[static_cast<Eigen::Index>(j)];
    if (parameter == FractionalParameter::kAlpha) value = std::clamp(value, kAlphaLow, kAlphaHigh);
    if (parameter == FractionalParameter::kTimeConstant)
      value = std::max(value, from.time_constant_s / kTimeConstantShrink);
    to.Set(parameter, value);
  }
  return to.gain != 0.0 && std::isfinite(to.gain) && std::isfinite(to.time_constant_s);
}

void ValidateFit(const std::vector<double>& input, const std::vector<double>& output,
                 const FractionalInertialParameters& initial,
                 const std::vector<FractionalParameter>& estimated,
                 const FractionalFitOptions& options) {
  ValidateIdentificationData(input, output);
  Require(!estimated.empty(), "identification.estimate", "must name at least one parameter");
  for (std::size_t i = 0; i < estimated.size(); ++i) {
    Require(std::count(estimated.begin(), estimated.end(), estimated[i]) == 1,
            "identification.estimate", std::string("names \"") + ToString(estimated[i]) + "\" twice");
  }
  Require(estimated.size() < input.size(), "identification.estimate",
          "must name fewer parameters than there are samples");
  Require(std::isfinite(initial.gain) && initial.gain != 0.0, "plant.gain",
          "must be finite and non-zero (the start of the fit)");
  Require(std::isfinite(initial.time_constant_s) && initial.time_constant_s > 0.0,
          "plant.time_constant", "must be > 0 seconds (the start of the fit)");
  Require(initial.alpha > 0.0 && initial.alpha < 2.0, "plant.alpha",
          "must be in (0, 2) to fit the order (got " + FormatValue(initial.alpha) + ")");
  Require(options.max_iterations >= 1, "identification.max_iterations", "must be >= 1");
  Require(options.tolerance > 0.0 && options.tolerance < 1.0, "identification.tolerance",
          "must be in (0, 1)");
}

}  // namespace

const char* ToString(FractionalParameter parameter) {
  switch (parameter) {
    case FractionalParameter::kGain: return "gain";
    case FractionalParameter::kTimeConstant: return "time_constant";
    case FractionalParameter::kAlpha: return "alpha";
  }
  FOID_UNREACHABLE("a FractionalParameter outside the enum");
}

double FractionalInertialParameters::Get(FractionalParameter parameter) const {
  switch (parameter) {
    case FractionalParameter::kGain: return gain;
    case FractionalParameter::kTimeConstant: return time_constant_s;
    case FractionalParameter::kAlpha: return alpha;
  }
  FOID_UNREACHABLE("a FractionalParameter outside the enum");
}

void FractionalInertialParameters::Set(FractionalParameter parameter, double value) {
  switch (parameter) {
    case FractionalParameter::kGain: gain = value; return;
    case FractionalParameter::kTimeConstant: time_constant_s = value; return;
    case FractionalParameter::kAlpha: alpha = value; return;
  }
  FOID_UNREACHABLE("a FractionalParameter outside the enum");
}

std::vector<double> SimulateFractionalInertialModel(const FractionalInertialParameters& parameters,
                                                    const OraOptions& ora,
                                                    double sampling_period_s,
                                                    const std::vector<double>& input) {
  const Eigen::VectorXd output = Simulate(parameters, ora, sampling_period_s, ToEigen(input));
  return {output.data(), output.data() + output.size()};
}

FractionalFit FitFractionalInertialPlant(const std::vector<double>& input,
                                         const std::vector<double>& output,
                                         const FractionalInertialParameters& initial,
                                         const std::vector<FractionalParameter>& estimated,
                                         const OraOptions& ora, double sampling_period_s,
                                         const FractionalFitOptions& options) {
  ValidateFit(input, output, initial, estimated, options);
  const Eigen::VectorXd u = ToEigen(input);
  const Eigen::VectorXd y = ToEigen(output);
  const Problem problem(u, y, estimated, ora, sampling_period_s, options);
  Evaluation current = problem.Evaluate(initial);
  FractionalFit fit;
  fit.estimated = estimated;
  fit.status = IdentificationStatus::kMaxIterations;
  double damping = kFitInitialDamping;
  int iteration = 0;
  Eigen::MatrixXd jacobian;
  while (iteration < options.max_iterations) {
    ++iteration;
    jacobian = problem.Jacobian(current);
    const Eigen::VectorXd residual = y - current.prediction;
    const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
    const Eigen::VectorXd gradient = jacobian.transpose() * residual;
    const Eigen::VectorXd scale = normal.diagonal().cwiseMax(1e-300);
    bool accepted = false;
    bool finished = false;
    while (!accepted) {
      Eigen::MatrixXd damped = normal;
      damped.diagonal() += damping * scale;
      const Eigen::VectorXd delta = damped.ldlt().solve(gradient);
      const double scaled_step = delta.cwiseProduct(scale.cwiseSqrt()).norm();
      Eigen::VectorXd values(static_cast<Eigen::Index>(estimated.size()));
      for (std::size_t j = 0; j < estimated.size(); ++j)
        values[static_cast<Eigen::Index>(j)] = current.parameters.Get(estimated[j]);
      const bool small = scaled_step <= std::sqrt(options.tolerance) *
                                            std::max(values.cwiseProduct(scale.cwiseSqrt()).norm(), 1e-300);
      FractionalInertialParameters candidate;
      if (delta.allFinite() && Step(current.parameters, estimated, delta, candidate)) {
        Evaluation trial = problem.Evaluate(candidate);
        if (trial.sum_squares < current.sum_squares) {
          const double relative = (current.sum_squares - trial.sum_squares) / current.sum_squares;
          current = std::move(trial);
          damping = std::max(damping / 3.0, kFitMinDamping);
          accepted = true;
          finished = relative < options.tolerance && small;
          break;
        }
        if (small) {  // no decrease with a step below the resolution asked for
          finished = true;
          break;
        }
      }
      damping *= 4.0;
      if (damping > kFitMaxDamping) {
        fit.status = IdentificationStatus::kStalled;
        finished = true;
        break;
      }
    }
    if (finished) {
      if (fit.status != IdentificationStatus::kStalled) fit.status = IdentificationStatus::kConverged;
      break;
    }
  }
  jacobian = problem.Jacobian(current);
  const double samples = static_cast<double>(y.size());
  const double parameters = static_cast<double>(estimated.size());
  fit.parameters = current.parameters;
  fit.iterations = iteration;
  fit.loss = current.sum_squares / (2.0 * samples);
  fit.noise_variance = current.sum_squares / (samples - parameters);
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> information(
      jacobian.transpose() * jacobian);
  if (information.rank() < jacobian.cols()) fit.status = IdentificationStatus::kStalled;
  fit.covariance = fit.noise_variance * information.pseudoInverse();
  for (std::size_t j = 0; j < estimated.size(); ++j) {
    const auto index = static_cast<Eigen::Index>(j);
    fit.standard_deviation.Set(estimated[j], std::sqrt(std::max(0.0, fit.covariance(index, index))));
  }
  return fit;
}

OraOptions ReferenceOra(const OraOptions& ora) {
  OraOptions reference = ora;
  reference.band_low_rad_s = ora.band_low_rad_s / 100.0;
  reference.band_high_rad_s = ora.band_high_rad_s * 100.0;
  reference.pairs = std::min(50, std::max(16, 2 * ora.pairs));
  return reference;
}

FractionalOraBias EstimateOraBias(const std::vector<double>& input, const FractionalFit& fit,
                                  const OraOptions& ora, double sampling_period_s,
                                  const FractionalFitOptions& options) {
  FractionalOraBias out;
  out.reference = ReferenceOra(ora);
  const std::vector<double> reference_output =
      SimulateFractionalInertialModel(fit.parameters, out.reference, sampling_period_s, input);
  const FractionalFit refit = FitFractionalInertialPlant(input, reference_output, fit.parameters,
                                                         fit.estimated, ora, sampling_period_s,
                                                         options);
  for (FractionalParameter parameter : fit.estimated) {
    out.bias.Set(parameter, refit.parameters.Get(parameter) - fit.parameters.Get(parameter));
  }
  return out;
}

}  // namespace foid
