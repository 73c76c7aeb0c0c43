#pragma once

// What a campaign job reports (docs/results.md, "campaign"): one row per round of
// design → experiment → identification, and the totals.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/job/design_result.h"
#include "core/job/identify_result.h"
#include "core/job/result_model.h"

namespace foid {
namespace result {

struct CampaignRound {
  int round = 0;                          ///< 1, 2, …
  FractionalParameters design_point;      ///< The estimate this round designed at.
  double design_power = 0.0;              ///< c_0 of the round's design, (input units)².
  double sample_power = 0.0;              ///< Mean square of the round's N samples played.
  std::int64_t samples = 0;               ///< Played this round (lead-in included).
  /// The direct fit of k, T (s), α to every sample so far, with √diag of its covariance.
  FractionalParameters estimate;
  FractionalParameters standard_deviation;
  IdentificationStatus fit_status = IdentificationStatus::kConverged;
  /// The OE model fitted to every sample so far, from the model at `estimate`: its
  /// polynomials, its θ, the indices of the free parameters (the model at the estimate may
  /// have another structure than the plant's: α crossing an integer) and √diag of their
  /// covariance.
  OePolynomials oe;
  std::vector<double> theta;
  std::vector<int> free;
  std::vector<double> theta_standard_deviation;
  /// The information of every sample so far about the free θ of the model at `estimate`:
  /// N_record · RealizedFisherInformation (noise_variance λ0), the next round's prior.
  Eigen::MatrixXd information;
  /// ε_SI ⊂ Θapp at the model of `estimate` with that information (V''app there).
  ApplicationCheck application;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("round", round);
    a.Field("design_point", design_point);
    a.Field("design_power", design_power);
    a.Field("sample_power", sample_power);
    a.Field("samples", samples);
    a.Field("estimate", estimate);
    a.Field("standard_deviation", standard_deviation);
    a.Field("fit_status", fit_status);
    a.Field("oe", oe);
    a.Field("theta", theta);
    a.Field("free", free);
    a.Field("theta_standard_deviation", theta_standard_deviation);
    a.Field("information", information);
    a.Field("application", application);
  }
};

/// A campaign on a rig (no simulated plant) whose data ends before its last round: the round the
/// rig plays next, designed as the simulated campaign would design it.
struct CampaignNextRound {
  int round = 0;                       ///< The number of the round to play.
  FractionalParameters design_point;   ///< The estimate it was designed at.
  double design_power = 0.0;           ///< c_0 of its design, (input units)².
  Signal signal;                       ///< What to play, u (offset included), lead-in first.
  template <class Archive> void Serialize(Archive& a) {
    a.Field("round", round);
    a.Field("design_point", design_point);
    a.Field("design_power", design_power);
    a.Field("signal", signal);
  }
};

struct CampaignTotals {
  int rounds = 0;                 ///< Rounds run.
  std::int64_t samples = 0;       ///< Samples played in all.
  double energy = 0.0;            ///< Σ rounds N · sample_power, (input units)² · samples.
  double mean_power = 0.0;        ///< energy / samples, (input units)².
  bool satisfied = false;         ///< The last round's application check.
  /// "requirement met", "rounds exhausted", "failed", or on a rig "awaiting data" (next holds
  /// the round to play).
  std::string stopped;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("rounds", rounds);
    a.Field("samples", samples);
    a.Field("energy", energy);
    a.Field("mean_power", mean_power);
    a.Field("satisfied", satisfied);
    a.Field("stopped", stopped);
  }
};

}  // namespace result

struct CampaignResult {
  result::Model model;
  result::Setup setup;
  std::vector<result::CampaignRound> rounds;
  result::CampaignTotals totals;
  /// Only on a rig, while the campaign goes on: the next round's signal.
  std::optional<result::CampaignNextRound> next;
  template <class Archive> void Serialize(Archive& a) {
    a.Field("model", model);
    a.Field("setup", setup);
    a.Field("rounds", rounds);
    a.Field("totals", totals);
    a.OmittableField("next", next);
  }
};

}  // namespace foid
