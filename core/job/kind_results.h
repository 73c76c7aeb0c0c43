#pragma once

// One struct per job kind: what `result` holds (docs/results.md). Each carries the model at
// model_ora and the spec's setup besides its own part.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/job/advice_result.h"
#include "core/job/design_result.h"
#include "core/job/experiment_result.h"
#include "core/job/identify_result.h"
#include "core/job/result_model.h"

namespace foid {

namespace result {

struct SimulationSolver {
  std::string name, method;
  std::int64_t steps = 0, rhs_evaluations = 0, jacobian_evaluations = 0;
  bool succeeded = true;
  std::string message;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("name", name);
    a.Field("method", method);
    a.Field("steps", steps);
    a.Field("rhs_evaluations", rhs_evaluations);
    a.Field("jacobian_evaluations", jacobian_evaluations);
    a.Field("succeeded", succeeded);
    a.Field("message", message);
  }
};

struct Simulation {
  std::vector<double> t;  ///< s
  std::vector<double> u, y, y_noiseless;
  int plant_states = 0;
  double noise_variance = 0.0;
  SimulationSolver solver;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("t", t);
    a.Field("u", u);
    a.Field("y", y);
    a.Field("y_noiseless", y_noiseless);
    a.Field("plant_states", plant_states);
    a.Field("noise_variance", noise_variance);
    a.Field("solver", solver);
  }
};

}  // namespace result

struct SimulateResult {
  result::Model model;
  result::Setup setup;
  result::Simulation simulation;
  std::optional<result::Signal> input_signal;  ///< a periodic input's account (no u)
  template <class Archive> void Serialize(Archive& a) {
    a.Field("model", model);
    a.Field("setup", setup);
    a.Field("simulation", simulation);
    a.OmittableField("input_signal", input_signal);
  }
};

struct IdentifyResult {
  result::Model model;
  result::Setup setup;
  result::Estimate estimate;
  result::Preprocess preprocess;
  std::vector<std::string> warnings;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("model", model);
    a.Field("setup", setup);
    a.Field("estimate", estimate);
    a.Field("preprocess", preprocess);
    a.Field("warnings", warnings);
  }
};

/// A design job's result: the design's fields at the top level, beside model and setup.
struct DesignJobResult {
  result::Model model;
  result::Setup setup;
  DesignResult design;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("model", model);
    a.Field("setup", setup);
    a.Inline(design);
  }
};

struct ExperimentResult {
  result::Model model;
  result::Setup setup;
  result::MonteCarlo monte_carlo;
  Eigen::MatrixXd application_hessian;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("model", model);
    a.Field("setup", setup);
    a.Field("monte_carlo", monte_carlo);
    a.Field("application_hessian", application_hessian);
  }
};

struct AdviseResult {
  result::Model model;
  result::Setup setup;
  std::optional<result::Advice> advice;  ///< absent when the design it needs failed
  std::optional<result::AdviceDesign> design;  ///< null for a white input
  template <class Archive> void Serialize(Archive& a) {
    a.Field("model", model);
    a.Field("setup", setup);
    a.OmittableField("advice", advice);
    a.Field("design", design);
  }
};

}  // namespace foid
