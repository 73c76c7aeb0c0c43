#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include "core/job/job_result.h"
#include "core/model/discrete_oe_model.h"

namespace foid::client {

/// The direct fit of k/(T s^α + 1) (an identify job's estimate.fractional).
struct FractionalFitEstimate {
  double gain = 0.0, time_constant_s = 0.0, alpha = 0.0;
  double gain_sd = 0.0, time_constant_sd_s = 0.0, alpha_sd = 0.0;
  std::vector<std::string> estimated;  ///< which of gain, time_constant, alpha were fitted
  Eigen::MatrixXd covariance;          ///< over `estimated`, in that order
  double loss = 0.0, noise_variance = 0.0;
  int iterations = 0;
  std::string status;
};

/// What an identify job estimated (result.estimate), for every reader of a result: the OE
/// model at θ̂, its covariance over the free parameters and how well it fits.
struct IdentifiedModel {
  DiscreteOeModel model;                ///< B̂(q)/F̂(q) with the result's nk and Ts
  std::vector<double> theta;            ///< θ̂ = [b…, f_1…], fixed entries at θ0
  std::vector<int> free;                ///< 0-based positions in θ that were estimated
  Eigen::MatrixXd covariance;           ///< Cov θ̂ over `free` (λ̂ (ψᵀψ)⁻¹ of the PEM)
  std::vector<double> standard_deviation;  ///< √ of its diagonal, one per free parameter
  double loss = 0.0;                    ///< V_N(θ̂), output units²
  double fit_percent = 0.0;             ///< 100 (1 − ‖y − ŷ‖/‖y − ȳ‖)
  double noise_variance = 0.0;          ///< λ̂, output units²
  int iterations = 0;
  std::string status;
  std::optional<FractionalFitEstimate> fractional;

  /// The standard deviation of θ̂[index], or nullopt for a fixed entry.
  std::optional<double> StandardDeviationOf(int index) const;
};

/// result.estimate of an identify job's result, or nullopt for another kind or a job without a
/// result. Throws InvalidArgument naming the field whose shape does not fit the estimate.
std::optional<IdentifiedModel> ReadIdentifiedModel(const JobResult& job);

}  // namespace foid::client
