#include "client/identified_model.h"

#include "core/invalid_argument.h"

namespace foid::client {
namespace {

FractionalFitEstimate FractionalFitOf(const result::FractionalEstimate& fit) {
  FractionalFitEstimate out;
  out.gain = fit.parameters.gain;
  out.time_constant_s = fit.parameters.time_constant;
  out.alpha = fit.parameters.alpha;
  out.gain_sd = fit.standard_deviation.gain;
  out.time_constant_sd_s = fit.standard_deviation.time_constant;
  out.alpha_sd = fit.standard_deviation.alpha;
  for (FractionalParameter parameter : fit.estimated) out.estimated.emplace_back(ToString(parameter));
  Require(fit.covariance.rows() == static_cast<Eigen::Index>(fit.estimated.size()) &&
              fit.covariance.cols() == fit.covariance.rows(),
          "result.estimate.fractional.covariance", "must be square over the estimated parameters");
  out.covariance = fit.covariance;
  out.loss = fit.loss;
  out.noise_variance = fit.noise_variance;
  out.iterations = fit.iterations;
  out.status = ToString(fit.status);
  return out;
}

}  // namespace

std::optional<double> IdentifiedModel::StandardDeviationOf(int index) const {
  for (std::size_t k = 0; k < free.size(); ++k)
    if (free[k] == index) return standard_deviation.at(k);
  return std::nullopt;
}

std::optional<IdentifiedModel> ReadIdentifiedModel(const JobResult& job) {
  if (!job.result || !std::holds_alternative<IdentifyResult>(*job.result)) return std::nullopt;
  const result::Estimate& estimate = std::get<IdentifyResult>(*job.result).estimate;
  const std::string path = "result.estimate";
  IdentifiedModel out;
  out.model.b = estimate.oe.b;
  out.model.f = estimate.oe.f;
  out.model.delay = estimate.oe.nk;
  out.model.sampling_period_s = estimate.oe.ts;
  out.theta = estimate.theta;
  out.free = estimate.free;
  Require(static_cast<int>(out.theta.size()) == out.model.parameters(), path + ".theta",
          "must have one entry per b and f_1… of the estimate (" + std::to_string(out.model.parameters()) + ")");
  for (int index : out.free)
    Require(index >= 0 && index < static_cast<int>(out.theta.size()), path + ".free",
            "must hold positions in theta (0-based)");
  const Eigen::Index free_count = static_cast<Eigen::Index>(out.free.size());
  Require(estimate.covariance.rows() == free_count && estimate.covariance.cols() == free_count,
          path + ".covariance", "must be a square matrix over the free parameters");
  out.covariance = estimate.covariance;
  out.standard_deviation = estimate.standard_deviation;
  Require(out.standard_deviation.size() == out.free.size(), path + ".standard_deviation",
          "must have one entry per free parameter");
  out.loss = estimate.loss;
  out.fit_percent = estimate.fit;
  out.noise_variance = estimate.noise_variance;
  out.iterations = estimate.iterations;
  out.status = ToString(estimate.status);
  if (estimate.fractional) out.fractional = FractionalFitOf(*estimate.fractional);
  return out;
}

}  // namespace foid::client
