// The "design" and "experiment" sections of a job spec (split from job_spec.cc to keep each
// file to one size a reader takes in).
#include "core/job/design_section.h"

#include "core/design/prior_information.h"
#include "core/invalid_argument.h"
#include "core/job/min_power_section.h"
#include "core/job/robust_section.h"
#include "core/job/signal_section.h"
#include "core/job/spec_enums.h"

namespace foid {

std::uint64_t ReadSeed(JsonObjectReader& reader, const std::string& key, std::uint64_t fallback) {
  const auto seed = reader.OptionalInteger(key);
  if (!seed) return fallback;
  Require(*seed >= 0, reader.PathOf(key), "must be a whole number >= 0");
  return static_cast<std::uint64_t>(*seed);
}

namespace {

// A square matrix of finite numbers at `field` (a list of rows).
Eigen::MatrixXd ReadSquareMatrix(const nlohmann::json& rows, const std::string& field) {
  Require(rows.is_array() && !rows.empty(), field, "must be a square matrix (a list of rows)");
  const auto n = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixXd matrix(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::string row_path = field + "[" + std::to_string(i) + "]";
    Require(rows[i].is_array() && static_cast<Eigen::Index>(rows[i].size()) == n, row_path,
            "must have " + std::to_string(n) + " entries (the matrix must be square)");
    for (Eigen::Index j = 0; j < n; ++j)
      matrix(i, j) = ReadFiniteElement(rows[i], static_cast<std::size_t>(j), row_path);
  }
  return matrix;
}

// "design.prior_information": {"fim": n×n per sample, "samples": N_p}. Its size against the
// model's free parameters is checked when the model is built (ValidateDesignProblem).
void ReadPriorInformation(JsonObjectReader prior, JobSpec& spec) {
  PriorInformationSpec out;
  out.fim = ReadSquareMatrix(prior.Value("fim"), "design.prior_information.fim");
  RequirePriorInformation(out.fim, static_cast<int>(out.fim.rows()), "design.prior_information.fim");
  const std::int64_t samples = prior.Integer("samples");
  Require(samples >= 1 && samples <= 1'000'000'000, "design.prior_information.samples",
          "must be a whole number of samples from 1 to 10^9 (got " + std::to_string(samples) + ")");
  out.samples = samples;
  prior.Finish();
  Require(!spec.design.robust, "design.prior_information",
          "cannot be combined with design.robust (the prior is information about the nominal "
          "model's parameters, not the scenarios')");
  Require(!(spec.design.objective == DesignObjective::kMinPower && spec.design.signal.amplitude_bound),
          "design.prior_information",
          "a min-power design under design.signal.amplitude_bound is not supported with prior "
          "information yet; use design.power_bound or no amplitude bound");
  spec.design.prior_information = std::move(out);
}

}  // namespace

void ReadDesignSection(JsonObjectReader design, JobSpec& spec) {
  DesignSpec& out = spec.design;
  const std::string objective = design.OptionalString("objective").value_or("A");
  const std::optional<DesignObjective> named = DesignObjectiveFromName(objective);
  Require(named.has_value(), "design.objective",
          "must be " + DesignObjectiveNames() + " (got \"" + objective + "\")");
  out.objective = *named;
  if (auto m = design.OptionalInteger("fir_length")) {
    Require(*m >= 2 && *m <= 1000, "design.fir_length",
            "must be an integer from 2 to 1000 (got " + std::to_string(*m) + ")");
    out.fir_length = static_cast<int>(*m);
  }
  out.power_bound = design.OptionalNumber("power_bound");
  if (out.power_bound) {
    Require(*out.power_bound > 0.0, "design.power_bound",
            "must be > 0 (got " + FormatValue(*out.power_bound) + ")");
  }
  out.spectrum_bound = design.OptionalNumber("spectrum_bound");
  if (out.spectrum_bound) {
    Require(*out.spectrum_bound > 0.0, "design.spectrum_bound",
            "must be > 0 (got " + FormatValue(*out.spectrum_bound) + ")");
  }
  out.signal_seed = ReadSeed(design, "signal_seed", 1);
  if (design.Has("signal")) {
    JsonObjectReader signal = design.Object("signal");
    Require(!design.Has("signal_seed") || !signal.Has("seed"), "design.signal.seed",
            "give the seed once: design.signal.seed or design.signal_seed");
    out.signal = ReadSignalFields(signal, out.signal_seed, true, out.signal_lead_in);
    out.signal_seed = out.signal.seed;
    signal.Finish();
  } else {
    out.signal.seed = out.signal_seed;
  }
  design.Accept("signal");
  if (auto solver = design.OptionalString("solver")) {
    out.solver = RequireEnumName<SdpBackend>(*solver, "design.solver");
  }
  if (design.Has("application")) {
    JsonObjectReader application = design.Object("application");
    out.has_application = true;
    out.gamma = application.OptionalNumber("gamma").value_or(100.0);
    Require(out.gamma > 0.0, "design.application.gamma",
            "must be > 0 (got " + FormatValue(out.gamma) + ")");
    out.confidence = application.OptionalNumber("confidence").value_or(0.95);
    Require(out.confidence > 0.0 && out.confidence < 1.0, "design.application.confidence",
            "must be in (0, 1) (got " + FormatValue(out.confidence) + ")");
    const std::string mode = application.OptionalString("mode").value_or("constrain");
    Require(mode == "constrain" || mode == "check", "design.application.mode",
            "must be \"constrain\" or \"check\" (got \"" + mode + "\")");
    out.constrain_application = mode == "constrain";
    Require(out.constrain_application || out.objective != DesignObjective::kMinPower,
            "design.application.mode",
            "a min-power design needs the application set as a constraint");
    if (auto criterion = application.OptionalString("criterion")) {
      out.criterion = RequireEnumName<DesignCriterion>(*criterion, "design.application.criterion");
    }
    if (out.criterion == DesignCriterion::kHessian) {
      out.hessian = ReadSquareMatrix(application.Value("hessian"), "design.application.hessian");
    } else {
      Require(!application.Has("hessian"), "design.application.hessian",
              "is only used with criterion \"hessian\"");
      application.Accept("hessian");
    }
    application.Finish();
  }
  design.Accept("application");
  if (design.Has("robust")) ReadRobustSection(design.Object("robust"), spec);
  design.Accept("robust");
  if (design.Has("prior_information")) ReadPriorInformation(design.Object("prior_information"), spec);
  design.Accept("prior_information");
  design.Finish();
}

Eigen::MatrixXd PriorInformationOf(const JobSpec& spec) {
  if (!spec.design.prior_information) return {};
  const PriorInformationSpec& prior = *spec.design.prior_information;
  return static_cast<double>(prior.samples) * prior.fim;
}

void ReadExperimentSection(JsonObjectReader experiment, JobSpec& spec) {
  ExperimentSpec& out = spec.experiment;
  ReadMinPowerFields(experiment, spec);
  if (auto runs = experiment.OptionalInteger("runs")) {
    Require(*runs >= 1 && *runs <= 1'000'000, "experiment.runs",
            "must be from 1 to 10^6 (got " + std::to_string(*runs) + ")");
    out.runs = static_cast<int>(*runs);
  }
  out.seed = ReadSeed(experiment, "seed", 1);
  if (experiment.Has("power_bounds")) {
    out.power_bounds = experiment.NumberArray("power_bounds");
    Require(!out.power_bounds.empty() && out.power_bounds.size() <= 100,
            "experiment.power_bounds", "must list 1 to 100 power bounds");
    for (std::size_t i = 0; i < out.power_bounds.size(); ++i) {
      Require(out.power_bounds[i] > 0.0, "experiment.power_bounds[" + std::to_string(i) + "]",
              "must be > 0 (got " + FormatValue(out.power_bounds[i]) + ")");
    }
  }
  experiment.Accept("power_bounds");
  experiment.Finish();
}

}  // namespace foid
