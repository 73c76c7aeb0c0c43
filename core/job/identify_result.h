#pragma once

// What an identify job estimated (docs/results.md, "identify").

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/identification/fractional_order_fit.h"
#include "core/identification/identification_options.h"
#include "core/job/result_model.h"
#include "core/job/result_enums.h"

namespace foid::result {

struct InitialModel {
  OePolynomials oe;
  double loss = 0.0;
  template <class Archive> void Serialize(Archive& a) {
    a.Inline(oe);
    a.Field("loss", loss);
  }
};

/// The SRIV start of a structure-only identification.
struct Initialization {
  std::string method;  ///< "arx+sriv" | "least-squares"
  InitialModel arx, instrumental;
  int instrumental_iterations = 0;
  bool stabilized = false;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("method", method);
    a.Field("arx", arx);
    a.Field("instrumental", instrumental);
    a.Field("instrumental_iterations", instrumental_iterations);
    a.Field("stabilized", stabilized);
  }
};

/// k, T (s) and α of k / (T s^α + 1).
struct FractionalParameters {
  double gain = 0.0, time_constant = 0.0, alpha = 0.0;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("gain", gain);
    a.Field("time_constant", time_constant);
    a.Field("alpha", alpha);
  }
};

struct OraBias {
  FractionalParameters bias;
  Ora reference_ora;
  bool at_integer_order = false;
  template <class Archive> void Serialize(Archive& a) {
    a.Inline(bias);
    a.Field("reference_ora", reference_ora);
    a.Field("at_integer_order", at_integer_order);
  }
};

struct FractionalEstimate {
  FractionalParameters parameters;
  FractionalParameters standard_deviation;  ///< 0 for a fixed parameter
  std::vector<FractionalParameter> estimated;
  Eigen::MatrixXd covariance;
  double noise_variance = 0.0, loss = 0.0;
  int iterations = 0;
  IdentificationStatus status = IdentificationStatus::kConverged;
  Ora model_ora;
  OraBias ora_bias;
  template <class Archive> void Serialize(Archive& a) {
    a.Inline(parameters);
    a.Field("standard_deviation", standard_deviation);
    a.Field("estimated", estimated);
    a.Field("covariance", covariance);
    a.Field("noise_variance", noise_variance);
    a.Field("loss", loss);
    a.Field("iterations", iterations);
    a.Field("status", status);
    a.Field("model_ora", model_ora);
    a.Field("ora_bias", ora_bias);
  }
};

struct Estimate {
  OePolynomials oe;
  std::vector<double> theta;
  std::vector<int> free;
  Eigen::MatrixXd covariance;
  std::vector<double> standard_deviation;
  double noise_variance = 0.0, loss = 0.0;
  double fit = 0.0;  ///< %
  int iterations = 0;
  IdentificationStatus status = IdentificationStatus::kConverged;
  std::optional<Initialization> initialization;
  std::optional<FractionalEstimate> fractional;
  template <class Archive> void Serialize(Archive& a) {
    a.Inline(oe);
    a.Field("theta", theta);
    a.Field("free", free);
    a.Field("covariance", covariance);
    a.Field("standard_deviation", standard_deviation);
    a.Field("noise_variance", noise_variance);
    a.Field("loss", loss);
    a.Field("fit", fit);
    a.Field("iterations", iterations);
    a.Field("status", status);
    a.OmittableField("initialization", initialization);
    a.OmittableField("fractional", fractional);
  }
};

/// A trend removed from one measured channel.
struct Trend {
  double offset = 0.0;
  double slope_per_s = 0.0;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("offset", offset);
    a.Field("slope_per_s", slope_per_s);
  }
};
struct Preprocess {
  std::string method;
  std::optional<Trend> u, y;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("method", method);
    a.OmittableField("u", u);
    a.OmittableField("y", y);
  }
};

}  // namespace foid::result
