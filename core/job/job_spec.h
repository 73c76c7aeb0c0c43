#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/design/input_design.h"
#include "core/design/fisher_information.h"
#include "core/experiment/min_power_search.h"
#include "core/model/fractional_plant.h"
#include "core/identification/data_preprocessing.h"
#include "core/identification/fractional_order_fit.h"
#include "core/identification/oe_identification.h"
#include "core/identification/oe_initialization.h"
#include "core/job/job_kind.h"
#include "core/job/placement_section.h"
#include "core/model/ora.h"
#include "core/job/robust_spec.h"
#include "core/simulation/sampled_simulation.h"
#include "core/simulation/signal_family.h"
#include "core/simulation/test_input.h"

namespace foid {

/// The objective named `name` (one of ToString(DesignObjective)'s names), or nullopt.
std::optional<DesignObjective> DesignObjectiveFromName(std::string_view name);

/// The names of every objective, quoted and joined for an error message:
/// "\"min-power\", \"A\", \"D\" or \"E\"".
std::string DesignObjectiveNames();

/// The excitation of a `simulate` job: explicit samples, or a generated test signal.
struct InputSpec {
  std::optional<std::vector<double>> samples;
  TestInputType type = TestInputType::kWhite;
  double power = 1.0;
  std::uint64_t seed = 1;
  /// "type": "multisine" or "binary": the periodic signal of `spectrum` (RealizeSignal).
  std::optional<SignalOptions> periodic;  ///< lead_in: "input.lead_in", default 0
  std::vector<double> spectrum;  ///< "input.c", or {power}: a flat spectrum.
};

/// The `design` section: objective, FIR length, bounds, application set, backend.
/// Where the application set's Hessian V''app comes from ("design.application.criterion"):
/// computed from the model by a frequency-error criterion, or given in the spec.
enum class DesignCriterion { kRelativeFrequencyError, kFrequencyError, kHessian };

/// Information gathered before a design: the per-sample Fisher information `fim` over the
/// free parameters (in model.free's order) of `samples` samples; the total is samples · fim.
struct PriorInformationSpec {
  Eigen::MatrixXd fim;
  std::int64_t samples = 0;
};

struct DesignSpec {
  DesignObjective objective = DesignObjective::kAOptimal;
  int fir_length = 20;
  std::optional<double> power_bound;
  std::optional<double> spectrum_bound;
  bool has_application = false;
  /// "constrain": ε_SI ⊂ Θapp is a constraint of the SDP; "check": the design ignores it
  /// and the result only reports whether it holds (the paper's Tables 1-3).
  bool constrain_application = true;
  double gamma = 100.0;
  double confidence = 0.95;
  DesignCriterion criterion = DesignCriterion::kRelativeFrequencyError;
  Eigen::MatrixXd hessian;  ///< Only for DesignCriterion::kHessian.
  SdpBackend solver = SdpBackend::kCsdp;  ///< DesignSolverOptions says why CSDP first.
  std::uint64_t signal_seed = 1;  ///< Seed of the time signal realized from a design.
  /// "design.signal": the family, amplitude bound, offset and period of the signal the design
  /// ends in (signal.seed = signal_seed).
  SignalOptions signal;
  /// "design.signal.lead_in"; unset: DefaultLeadIn of the model (core/job/signal_section.h).
  std::optional<std::size_t> signal_lead_in;
  std::optional<RobustSpec> robust;  ///< "design.robust": scenarios of α (robust design).
  /// "design.prior_information": what earlier experiments told about the free parameters.
  std::optional<PriorInformationSpec> prior_information;
};

/// What an experiment computes: a table of Monte-Carlo rows, one per power bound, or the
/// least power at which the estimates land in the application set (core/job/min_power_section.h).
enum class ExperimentMode { kTable, kMinPower };

/// The `experiment` section: Monte-Carlo runs, seed, and an optional sweep of δ.
struct ExperimentSpec {
  int runs = 100;
  std::uint64_t seed = 1;
  std::vector<double> power_bounds;  ///< Empty: one row at design.power_bound.
  ExperimentMode mode = ExperimentMode::kTable;
  MinPowerSearchOptions min_power;   ///< Mode "min-power" only.
};

/// The `advise` section (core/job/advise_section.h): the ORA advisor's search and its input
/// when the spec has no design.
struct AdviseSpec {
  int max_pairs = 20;        ///< P: candidates have 1 … P pairs.
  double input_power = 1.0;  ///< Φu of a white input without a design, (input units)².
  bool has_design = false;   ///< The spec's design section gives Φu (its designed c).
};

/// When a campaign stops: at the first round whose estimate meets the application requirement,
/// or after every round.
enum class CampaignStop { kRequirement, kRounds };

/// The `campaign` section (core/job/campaign_section.h): sequential design on the simulated plant.
struct CampaignSpec {
  int rounds = 5;
  std::int64_t samples_per_round = 500;  ///< N of each round's experiment (JobSpec::samples).
  CampaignStop stop = CampaignStop::kRequirement;
  FractionalInertialParameters guess;    ///< "campaign.guess": the user's prior (k, T s, α).
  std::uint64_t seed = 1;                ///< Of the measurement noise.
  /// No plant in the spec: the rig is the plant. JobSpec::data holds what the rig measured in
  /// the rounds played so far (none before round 1), and the job designs the next round.
  bool on_rig = false;
};

/// Which parameters of θ = [b…, f_1…] are identified ("model.free"): a named part, or the
/// listed indices (JobSpec::free).
enum class FreeSet { kAll, kNumerator, kDenominator, kIndices };

/// A validated job, parsed from the JSON contract of docs/design.md §4. One schema serves the
/// CLI and the daemon.
struct JobSpec {
  JobKind kind = JobKind::kSimulate;
  FractionalTransferFunction plant;
  std::optional<double> alpha;  ///< Set for the inertial form k/(T s^α + 1).
  OraOptions model_ora;         ///< Fidelity of the model (design, identification).
  OraOptions plant_ora;         ///< Fidelity of the simulated plant (default: model_ora).
  double sampling_period_s = 0.05;
  std::int64_t samples = 500;
  double noise_variance = 0.0;
  std::uint64_t noise_seed = 1;
  FreeSet free_set = FreeSet::kAll;
  std::vector<int> free;       ///< FreeSet::kIndices: indices into θ, checked against the model.
  /// "model.structure" of an identify job without a plant: fit these orders from the data.
  std::optional<OeStructure> structure;
  /// "identification.estimate": the parameters of k/(T s^α + 1) fitted directly (empty: none).
  std::vector<FractionalParameter> fractional_estimate;
  InputSpec input;
  SimulationOptions simulation;
  IdentificationOptions identification;
  std::vector<double> data_u;  ///< `identify` data (inline; the client turns CSV into this).
  std::vector<double> data_y;
  /// "identification.preprocess": what is removed from data_u and data_y before the fit.
  DataPreprocessing data_preprocessing = DataPreprocessing::kNone;
  DesignSpec design;
  ExperimentSpec experiment;
  AdviseSpec advise;
  CampaignSpec campaign;
  double time_limit_s = 0.0;  ///< "limits.time_s": the daemon stops the job after this; 0 = none.
  PlacementSpec placement;    ///< "placement": spread over daemons, or a part of a spread job.
};

/// Parses and validates a job. Throws InvalidArgument naming the field and the rule for
/// any violation: unknown fields, wrong types, values out of range (see docs/job-spec.md "Fields").
JobSpec ParseJobSpec(const nlohmann::json& document);

/// Total prior information samples · fim of the spec's design (InputDesignProblem::
/// prior_information), or an empty matrix without one.
Eigen::MatrixXd PriorInformationOf(const JobSpec& spec);

/// Parses only what `foid model` needs: plant, model_ora and sampling_time (other fields
/// of a full job spec are accepted, so one file serves both commands).
JobSpec ParseModelSpec(const nlohmann::json& document);

}  // namespace foid
