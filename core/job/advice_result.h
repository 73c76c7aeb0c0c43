#pragma once

// The ORA advisor's answer (docs/results.md, "advise"; docs/methods.md, the ORA advisor).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/job/design_result.h"
#include "core/job/result_model.h"

namespace foid::result {

struct OraCandidate {
  Ora ora;
  int states = 0, parameters = 0;
  double bias_power = 0.0;  ///< (output units)²
  double quadrature_error = 0.0;
  double error_power = 0.0;  ///< (output units)²
  double ratio = 0.0;
  bool meets = false;
  template <class Archive> void Serialize(Archive& a) {
    a.Inline(ora);
    a.Field("states", states);
    a.Field("parameters", parameters);
    a.Field("bias_power", bias_power);
    a.Field("quadrature_error", quadrature_error);
    a.Field("error_power", error_power);
    a.Field("ratio", ratio);
    a.Field("meets", meets);
  }
};

struct AdviceUnits {
  std::string band, bias_power, error_power, input_power;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("band", band);
    a.Field("bias_power", bias_power);
    a.Field("error_power", error_power);
    a.Field("input_power", input_power);
  }
};

struct AdviceReference {
  Ora ora;
  std::string source;  ///< "plant_ora" | "default"
  double change = 0.0;
  template <class Archive> void Serialize(Archive& a) {
    a.Inline(ora);
    a.Field("source", source);
    a.Field("change", change);
  }
};

struct AdviceInput {
  std::string source;  ///< "design" | "white"
  double power = 0.0;  ///< (input units)²
  int fir_length = 0;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("source", source);
    a.Field("power", power);
    a.Field("fir_length", fir_length);
  }
};

struct Quadrature {
  int grid_points = 0;
  double max_error = 0.0;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("grid_points", grid_points);
    a.Field("max_error", max_error);
  }
};

struct Advice {
  std::string criterion;
  AdviceUnits units;
  AdviceReference reference;
  std::vector<double> data_band;  ///< rad/s
  AdviceInput input;
  double noise_variance = 0.0;
  std::int64_t samples = 0;
  Quadrature quadrature;
  std::vector<OraCandidate> candidates;
  std::optional<int> chosen;
  std::optional<OraCandidate> choice;
  OraCandidate model_ora;
  std::vector<std::string> warnings;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("criterion", criterion);
    a.Field("units", units);
    a.Field("reference", reference);
    a.Field("data_band", data_band);
    a.Field("input", input);
    a.Field("noise_variance", noise_variance);
    a.Field("samples", samples);
    a.Field("quadrature", quadrature);
    a.Field("candidates", candidates);
    a.Field("chosen", chosen);
    a.Field("choice", choice);
    a.Field("model_ora", model_ora);
    a.Field("warnings", warnings);
  }
};

/// The spectrum the advisor evaluated candidates along.
struct AdviceDesign {
  Spectrum spectrum;
  Objective objective;
  std::optional<double> power_bound;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("spectrum", spectrum);
    a.Field("objective", objective);
    a.Field("power_bound", power_bound);
  }
};

}  // namespace foid::result
