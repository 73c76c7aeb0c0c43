#pragma once

// An experiment's Monte-Carlo result (docs/results.md, "experiment"): the paper's table, one
// row per power bound, or a min-power search.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/job/design_result.h"
#include "core/job/job_error.h"

namespace foid::result {

/// A row's Monte-Carlo statistics (absent when its design failed).
struct RowStatistics {
  std::vector<double> mape;  ///< % per free parameter
  std::vector<double> mean_estimate, standard_deviation;
  double inside_share = 0.0;
  double mean_sample_power = 0.0;        ///< (input units)²
  double max_instantaneous_power = 0.0;  ///< (input units)²
  int failed_runs = 0;
  std::vector<std::vector<double>> estimates;  ///< θ̂ per run
  template <class Archive> void Serialize(Archive& a) {
    a.Field("mape", mape);
    a.Field("mean_estimate", mean_estimate);
    a.Field("standard_deviation", standard_deviation);
    a.Field("inside_share", inside_share);
    a.Field("mean_sample_power", mean_sample_power);
    a.Field("max_instantaneous_power", max_instantaneous_power);
    a.Field("failed_runs", failed_runs);
    a.Field("estimates", estimates);
  }
};

struct ExperimentRow {
  std::optional<double> power_bound;  ///< (input units)²; null for a least-costly row
  std::optional<DesignResult> design;
  std::optional<Signal> signal;  ///< one realization of the row's designed input
  std::optional<JobError> error;
  std::optional<RowStatistics> statistics;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("power_bound", power_bound);
    a.OmittableField("design", design);
    a.OmittableField("signal", signal);
    a.OmittableField("error", error);
    a.Inline(statistics);
  }
};

struct MinPowerStep {
  double power = 0.0, scale = 0.0;
  int grid_index = 0, inside = 0, failed_runs = 0;
  double inside_fraction = 0.0;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("power", power);
    a.Field("scale", scale);
    a.Field("grid_index", grid_index);
    a.Field("inside", inside);
    a.Field("failed_runs", failed_runs);
    a.Field("inside_fraction", inside_fraction);
  }
};

struct ConfidenceInterval {
  std::string method;  ///< "wilson"
  double level = 0.0, low = 0.0, high = 0.0;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("method", method);
    a.Field("level", level);
    a.Field("low", low);
    a.Field("high", high);
  }
};

struct MinPower {
  bool found = false;
  std::string message;
  double asymptotic_power = 0.0;  ///< (input units)²
  double probability = 0.0, relative_tolerance = 0.0;
  int max_steps = 0, runs = 0;
  std::vector<MinPowerStep> steps;
  std::optional<double> monte_carlo_power, ratio;
  std::optional<double> inside_fraction;
  std::optional<MinPowerStep> below;
  std::optional<ConfidenceInterval> confidence_interval;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("found", found);
    a.Field("message", message);
    a.Field("asymptotic_power", asymptotic_power);
    a.Field("probability", probability);
    a.Field("relative_tolerance", relative_tolerance);
    a.Field("max_steps", max_steps);
    a.Field("runs", runs);
    a.Field("steps", steps);
    a.Field("monte_carlo_power", monte_carlo_power);
    a.Field("ratio", ratio);
    a.OmittableField("inside_fraction", inside_fraction);
    a.Field("below", below);
    a.Field("confidence_interval", confidence_interval);
  }
};

struct MonteCarlo {
  int runs = 0;
  std::uint64_t seed = 0;
  int plant_states = 0;
  std::vector<ExperimentRow> table;
  std::optional<std::vector<double>> mape;  ///< the last solved row's
  std::optional<double> inside_share;
  std::optional<DesignResult> least_costly_design;  ///< mode min-power
  std::optional<MinPower> min_power;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("runs", runs);
    a.Field("seed", seed);
    a.Field("plant_states", plant_states);
    a.Field("table", table);
    a.OmittableField("mape", mape);
    a.OmittableField("inside_share", inside_share);
    a.OmittableField("least_costly_design", least_costly_design);
    a.OmittableField("min_power", min_power);
  }
};

}  // namespace foid::result
