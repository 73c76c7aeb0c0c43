#pragma once

// One input design as a result reports it (docs/results.md, "design"): what the design job
// returns, what each row of an experiment and a min-power search's least-costly design reuse.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/design/design_objective.h"
#include "core/sdp/semidefinite_program.h"
#include "core/simulation/signal_family_name.h"
#include "core/job/result_enums.h"

namespace foid::result {

struct Spectrum {
  std::vector<double> c;  ///< Φu's FIR coefficients c_0 … c_{m−1}
  double power = 0.0;     ///< c_0, (input units)²
  double max = 0.0;       ///< max_ω Φu(ω)
  template <class Archive> void Serialize(Archive& a) {
    a.Field("c", c);
    a.Field("power", power);
    a.Field("max", max);
  }
};

struct Objective {
  DesignObjective name = DesignObjective::kMinPower;
  std::optional<double> value;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("name", name);
    a.Field("value", value);
  }
};

/// The application-set check, μ* − 1 as the margin.
struct ApplicationCheck {
  bool satisfied = false;
  double margin = 0.0;
  double power_needed = 0.0;  ///< (input units)²
  template <class Archive> void Serialize(Archive& a) {
    a.Field("satisfied", satisfied);
    a.Field("margin", margin);
    a.Field("power_needed", power_needed);
  }
};
struct Application {
  ApplicationCheck check;
  double lmi_min_eigenvalue = 0.0;
  template <class Archive> void Serialize(Archive& a) {
    a.Inline(check);
    a.Field("lmi_min_eigenvalue", lmi_min_eigenvalue);
  }
};

struct SolverAttempt {
  std::string name, variant;
  SdpStatus status = SdpStatus::kNumericalError;
  int iterations = 0;
  double seconds = 0.0;
  std::string message;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("name", name);
    a.Field("variant", variant);
    a.Field("status", status);
    a.Field("iterations", iterations);
    a.Field("seconds", seconds);
    a.Field("message", message);
  }
};

/// The accepted attempt's name, status and iterations; seconds summed over `attempts`.
struct Solver {
  std::string name;
  SdpStatus status = SdpStatus::kNumericalError;
  int iterations = 0;
  double seconds = 0.0;
  std::string message;
  std::vector<SolverAttempt> attempts;
  std::optional<double> least_costly_power;  ///< (input units)²
  std::optional<std::string> certificate;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("name", name);
    a.Field("status", status);
    a.Field("iterations", iterations);
    a.Field("seconds", seconds);
    a.Field("message", message);
    a.Field("attempts", attempts);
    a.Field("least_costly_power", least_costly_power);
    a.Field("certificate", certificate);
  }
};

struct RobustScenario {
  double alpha = 0.0;
  std::optional<ApplicationCheck> robust;   ///< the robust design's check, inlined
  std::optional<ApplicationCheck> nominal;  ///< the nominal design's check
  template <class Archive> void Serialize(Archive& a) {
    a.Field("alpha", alpha);
    a.Inline(robust);
    a.Field("nominal", nominal);
  }
};
struct RobustObjective {
  DesignObjective name = DesignObjective::kMinPower;
  std::optional<double> nominal, robust;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("name", name);
    a.Field("nominal", nominal);
    a.Field("robust", robust);
  }
};
struct Robust {
  std::vector<RobustScenario> scenarios;
  std::optional<double> nominal_power, robust_power, price_of_robustness;
  RobustObjective objective;
  SdpStatus nominal_status = SdpStatus::kNumericalError;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("scenarios", scenarios);
    a.Field("nominal_power", nominal_power);
    a.Field("robust_power", robust_power);
    a.Field("price_of_robustness", price_of_robustness);
    a.Field("objective", objective);
    a.Field("nominal_status", nominal_status);
  }
};

/// One solve of the search for the scale that keeps a signal within its amplitude bound.
struct AmplitudeStep {
  double bound = 0.0, power = 0.0, peak = 0.0, scale = 0.0;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("bound", bound);
    a.Field("power", power);
    a.Field("peak", peak);
    a.Field("scale", scale);
  }
};

struct InformationCriteria {
  std::optional<double> trace_inverse, log_det;  ///< null when M is singular
  double min_eigenvalue = 0.0;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("trace_inverse", trace_inverse);
    a.Field("log_det", log_det);
    a.Field("min_eigenvalue", min_eigenvalue);
  }
};
struct SignalInformation {
  Eigen::MatrixXd fim;
  double kept = 0.0;
  InformationCriteria designed, realized;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("fim", fim);
    a.Field("kept", kept);
    a.Field("designed", designed);
    a.Field("realized", realized);
  }
};
/// What a signal realized for a design keeps of the designed information.
struct SignalCost {
  SignalInformation information;
  std::optional<Application> application;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("information", information);
    a.Field("application", application);
  }
};
struct PeriodicSignal {
  std::int64_t period = 0, lead_in = 0;
  double periods = 0.0;
  double schroeder_crest_factor = 0.0;
  int iterations = 0;
  std::optional<double> spectral_mismatch;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("period", period);
    a.Field("lead_in", lead_in);
    a.Field("periods", periods);
    a.Field("schroeder_crest_factor", schroeder_crest_factor);
    a.Field("iterations", iterations);
    a.Field("spectral_mismatch", spectral_mismatch);
  }
};
struct GaussianSignal {
  std::uint64_t seed = 0;
  std::vector<double> filter;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("seed", seed);
    a.Field("filter", filter);
  }
};

/// The signal a design ends in: `u` the L + N samples played, offset included.
struct Signal {
  SignalFamily type = SignalFamily::kGaussian;
  std::optional<std::vector<double>> u;  ///< absent where simulation.u holds the samples
  double offset = 0.0;
  std::optional<double> amplitude_bound;
  double scale = 0.0, sample_power = 0.0, peak = 0.0, max_instantaneous_power = 0.0,
         crest_factor = 0.0;
  std::optional<PeriodicSignal> periodic;
  std::optional<GaussianSignal> gaussian;
  std::optional<SignalCost> cost;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("type", type);
    a.OmittableField("u", u);
    a.Field("offset", offset);
    a.Field("amplitude_bound", amplitude_bound);
    a.Field("scale", scale);
    a.Field("sample_power", sample_power);
    a.Field("peak", peak);
    a.Field("max_instantaneous_power", max_instantaneous_power);
    a.Field("crest_factor", crest_factor);
    a.Inline(periodic);
    a.Inline(gaussian);
    a.Inline(cost);
  }
};

}  // namespace foid::result

namespace foid {

/// One input design: the spectrum, its information, the solver's account, the application
/// check and, where the design ends in one, the signal.
struct DesignResult {
  result::Spectrum spectrum;
  Eigen::MatrixXd fim;               ///< per sample
  Eigen::MatrixXd covariance_bound;  ///< M⁻¹/N
  result::Objective objective;
  std::optional<result::Application> application;
  std::optional<double> condition_number;
  result::Solver solver;
  std::optional<result::Robust> robust;
  std::optional<Eigen::MatrixXd> application_hessian;
  std::optional<std::vector<result::AmplitudeStep>> amplitude_search;
  std::optional<result::Signal> signal;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("spectrum", spectrum);
    a.Field("fim", fim);
    a.Field("covariance_bound", covariance_bound);
    a.Field("objective", objective);
    a.Field("application", application);
    a.Field("condition_number", condition_number);
    a.Field("solver", solver);
    a.OmittableField("robust", robust);
    a.OmittableField("application_hessian", application_hessian);
    a.OmittableField("amplitude_search", amplitude_search);
    a.OmittableField("signal", signal);
  }
  /// Whether the SDP produced a spectrum (a failed design reports an empty c).
  bool Solved() const { return !spectrum.c.empty(); }
};

}  // namespace foid
