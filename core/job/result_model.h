#pragma once

// The parts every job result carries: the model at model_ora and the spec's setup
// (docs/results.md, "model" and "setup"). Fields are named as in the JSON.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace foid::result {

/// An ORA's options in spec form: {band, pairs} and, for the refined filter, its weights.
struct OraRefinement {
  std::string method;  ///< "refined"
  double refined_b = 0.0;
  double refined_d = 0.0;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("method", method);
    a.Field("refined_b", refined_b);
    a.Field("refined_d", refined_d);
  }
};
struct Ora {
  std::vector<double> band;  ///< [ω_b, ω_h] in rad/s
  int pairs = 0;
  std::optional<OraRefinement> refinement;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("band", band);
    a.Field("pairs", pairs);
    a.Inline(refinement);
  }
};

/// {a, b, c, d}: A n×n, B n×1, C 1×n, D a number (MATLAB's and python-control's ss()).
struct StateSpace {
  Eigen::MatrixXd a, b, c;
  double d = 0.0;
  template <class Archive> void Serialize(Archive& a_) {
    a_.Field("a", a);
    a_.Field("b", b);
    a_.Field("c", c);
    a_.Field("d", d);
  }
};

struct ContinuousModel {
  std::vector<double> num, den;  ///< descending powers of s
  StateSpace state_space;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("num", num);
    a.Field("den", den);
    a.Field("state_space", state_space);
  }
};

/// What a model built from a plant adds to its OE polynomials (absent for a structure-only
/// identification, which has no plant).
struct ModelRealization {
  std::optional<double> dc_gain;  ///< null when infinite (an integrating plant)
  int states = 0;
  ContinuousModel continuous;
  StateSpace state_space;  ///< the ZOH discretization
  template <class Archive> void Serialize(Archive& a) {
    a.Field("dc_gain", dc_gain);
    a.Field("states", states);
    a.Field("continuous", continuous);
    a.Field("state_space", state_space);
  }
};

struct OeStructure {
  int nb = 0, nf = 0, nk = 0;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("nb", nb);
    a.Field("nf", nf);
    a.Field("nk", nk);
  }
};

/// The OE polynomials B(q)/F(q) with their delay and sampling period.
struct OePolynomials {
  std::vector<double> b, f;
  int nk = 0;
  double ts = 0.0;  ///< s
  template <class Archive> void Serialize(Archive& a) {
    a.Field("b", b);
    a.Field("f", f);
    a.Field("nk", nk);
    a.Field("ts", ts);
  }
};

/// result.model: the OE model at model_ora, θ0 and the free set.
struct Model {
  OePolynomials oe;
  std::vector<double> theta0;
  std::vector<int> free;
  std::optional<ModelRealization> realization;
  std::optional<OeStructure> structure;
  template <class Archive> void Serialize(Archive& a) {
    a.Inline(oe);
    a.Field("theta0", theta0);
    a.Field("free", free);
    a.Inline(realization);
    a.OmittableField("structure", structure);
  }
};

struct FractionalPlant {
  std::vector<std::vector<double>> num, den;  ///< [coefficient, order] terms
  template <class Archive> void Serialize(Archive& a) {
    a.Field("num", num);
    a.Field("den", den);
  }
};

struct DesignSetup {
  double gamma = 0.0;
  double confidence = 0.0;
  std::optional<double> power_bound;  ///< (input units)²
  std::uint64_t signal_seed = 0;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("gamma", gamma);
    a.Field("confidence", confidence);
    a.Field("power_bound", power_bound);
    a.Field("signal_seed", signal_seed);
  }
};

/// result.setup: the spec's model part in spec form, so that a stored result stands alone.
struct Setup {
  std::optional<FractionalPlant> plant;
  std::optional<Ora> model_ora, plant_ora;
  double sampling_time = 0.0;  ///< s
  std::int64_t samples = 0;
  std::optional<double> noise_variance;
  std::optional<DesignSetup> design;
  template <class Archive> void Serialize(Archive& a) {
    a.OmittableField("plant", plant);
    a.OmittableField("model_ora", model_ora);
    a.OmittableField("plant_ora", plant_ora);
    a.Field("sampling_time", sampling_time);
    a.Field("samples", samples);
    a.OmittableField("noise_variance", noise_variance);
    a.OmittableField("design", design);
  }
};

}  // namespace foid::result
