#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "client/identified_model.h"
#include "core/job/job_kind.h"

namespace foid::client {

/// A linear model in the form MATLAB's tf/ss and python-control's tf/ss take: transfer
/// function coefficients in descending powers of s (dt = 0) or z (dt = Ts > 0), and a
/// state-space realization x' = A x + B u (or x(k+1) = …), y = C x + D u.
struct ExportModel {
  std::vector<double> num;
  std::vector<double> den;
  double dt = 0.0;  ///< 0: continuous; > 0: sampling period in seconds (python-control's dt).
  Eigen::MatrixXd a;
  Eigen::MatrixXd b;
  Eigen::MatrixXd c;
  double d = 0.0;
};

/// One power bound of a design or experiment (or the one data set of a simulate job).
struct ExportBound {
  std::optional<double> power_bound;  ///< none for a simulate job or an unbounded design
  std::vector<double> u;              ///< realized (or simulated) input, one per sample
  std::vector<double> y;              ///< output, see ExportData::y_source
  std::vector<double> spectrum_c;     ///< c of Φu(ω) = c_0 + 2 Σ c_k cos kω; empty: none
};

/// One estimate θ̂ (full θ = [b…, f_1…]; fixed entries keep their nominal values).
struct ExportEstimate {
  std::optional<double> power_bound;
  int run = 0;
  std::vector<double> theta;
};

/// What `foid export` writes, taken from a result document (`foid run --json`, or a job's
/// result fetched from foidd). Every writer (csv, json, mat) reads only this.
struct ExportData {
  JobKind kind = JobKind::kSimulate;  ///< simulate, identify, design or experiment
  double sampling_period_s = 0.0;
  ExportModel continuous;  ///< the ORA model of the plant (rational, continuous time)
  ExportModel discrete;    ///< its ZOH discretization = the OE model q^-nk B(q)/F(q)
  std::vector<double> oe_b, oe_f, theta0;
  int delay = 0;
  std::vector<int> free;
  /// "simulation": y is the simulated plant output (with noise) of a simulate job;
  /// "model": y is the nominal OE model's noise-free response to the realized input
  /// (a design or experiment result holds no measured y); empty when there is no u.
  std::string y_source;
  std::vector<ExportBound> bounds;
  std::vector<ExportEstimate> estimates;
  /// An identify job's estimate θ̂ with its covariance and fit (and the fractional fit).
  std::optional<IdentifiedModel> identified;
  /// θ̂'s OE model as num/den in descending powers of z (dt = Ts), as `discrete` is θ0's.
  ExportModel identified_discrete;
};

/// Reads a result document. Throws InvalidArgument naming the missing or malformed field
/// ("result.model.continuous" …) for a document that is not a finished job's result.
ExportData ExportDataFromResult(const nlohmann::json& document);

/// The frequency grid of exported spectra: `points` values log-spaced over
/// [10⁻³ π/Ts, π/Ts] rad/s (three decades up to the Nyquist frequency).
std::vector<double> SpectrumGridRadS(double sampling_period_s, int points = 200);

/// Φu at ω rad/s for a sampling period Ts: c_0 + 2 Σ c_k cos(k ω Ts).
double SpectrumAtRadS(const std::vector<double>& c, double omega_rad_s, double sampling_period_s);

}  // namespace foid::client
