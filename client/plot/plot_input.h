#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "client/identified_model.h"
#include "core/job/job_result.h"
#include "core/job/job_runner.h"

namespace foid::client {

/// One designed input: a design job's result, or one power bound of an experiment.
struct DesignRow {
  std::optional<double> power_bound;        ///< δ (c_0 ≤ δ); unset: no power bound
  std::vector<double> c;                    ///< Φu autocovariances; empty if the SDP failed
  Eigen::MatrixXd covariance_bound;         ///< M(c)⁻¹/N over the free parameters
  std::vector<std::vector<double>> estimates;  ///< Monte-Carlo θ̂ (all of θ), experiments only
  std::vector<double> mape_percent;         ///< per free parameter, experiments only
  std::optional<double> max_instantaneous_power;
  std::optional<double> inside_share;
  std::string error;                        ///< why this row has no design, if it has none
  /// The signal the row's design ends in, as played; unset when the result carries none (an
  /// experiment too large to).
  std::optional<result::Signal> signal;
};

/// What the figures read from a result: its rows, θ0, the free set, the application
/// Hessian, the model the job reported (result.model) and the setup it ran with.
struct PlotInput {
  JobKind kind = JobKind::kDesign;           ///< design or experiment (or simulate, identify)
  std::vector<DesignRow> rows;
  std::vector<double> theta0;
  std::vector<int> free;
  int numerator_terms = 0;                   ///< b's in θ = [b…, f_1…]
  Eigen::MatrixXd application_hessian;       ///< V''app over the free parameters; may be empty
  JobSpec setup;                             ///< plant, model_ora, plant_ora, Ts
  PlantModel model;                          ///< result.model: the ORA model, ZOH, OE at Ts
  long samples = 0;                          ///< N
  double gamma = 100.0, confidence = 0.95;
  std::uint64_t signal_seed = 1;
  std::optional<IdentifiedModel> identified; ///< an identify job's θ̂, Cov θ̂ and fit

  /// "b₀", "f₁", … of θ[index] (client/parameter_names.h).
  std::string ParameterName(int index) const;
  /// Only the rows that have a design.
  std::vector<const DesignRow*> SolvedRows() const;
};

/// Reads a result document (docs/results.md) strictly through JobResultFromJson. Throws
/// InvalidArgument naming the field when the document breaks the contract or lacks what plots
/// need (a structure-only identification has no plant model).
PlotInput ReadPlotInput(const nlohmann::json& document);
PlotInput ReadPlotInput(const JobResult& job);

/// "δ = 170" or "no power bound".
std::string BoundLabel(const DesignRow& row);

}  // namespace foid::client
