#include "core/job/job_spec.h"

#include <algorithm>

#include "core/invalid_argument.h"
#include "core/job/job_work_bounds.h"
#include "core/job/json_reader.h"

namespace foid {
namespace {

constexpr std::int64_t kMaximumSamples = 10'000'000;
constexpr double kMaximumTimeLimitS = 604800.0;

std::vector<FractionalTerm> ReadTerms(const nlohmann::json& value, const std::string& path) {
  Require(value.is_array(), path, "must be a list of [coefficient, order] pairs");
  std::vector<FractionalTerm> terms;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string at = path + "[" + std::to_string(i) + "]";
    Require(value[i].is_array() && value[i].size() == 2, at,
            "must be a [coefficient, order] pair");
    terms.push_back({ReadFiniteNumber(value[i][0], at + ".coefficient"),
                     ReadFiniteNumber(value[i][1], at + ".order")});
  }
  return terms;
}

void ReadPlant(JsonObjectReader plant, JobSpec& spec) {
  const bool inertial = plant.Has("alpha") || plant.Has("gain") || plant.Has("time_constant");
  const bool general = plant.Has("num") || plant.Has("den");
  Require(inertial != general, "plant",
          "give either gain, time_constant and alpha, or num and den");
  if (inertial) {
    const double alpha = plant.Number("alpha");
    spec.plant = FractionalInertialPlant(plant.OptionalNumber("gain").value_or(1.0),
                                         plant.OptionalNumber("time_constant").value_or(1.0),
                                         alpha);
    spec.alpha = alpha;
  } else {
    spec.plant = ValidatedPlant({ReadTerms(plant.Value("num"), "plant.num"),
                                 ReadTerms(plant.Value("den"), "plant.den")});
  }
  plant.Finish();
}

OraOptions ReadOra(JsonObjectReader ora, const std::string& field, OraOptions options) {
  if (ora.Has("band")) {
    const std::vector<double> band = ora.NumberArray("band");
    Require(band.size() == 2, field + ".band", "must be [low, high] in rad/s");
    options.band_low_rad_s = band[0];
    options.band_high_rad_s = band[1];
  }
  ora.Accept("band");
  if (auto pairs = ora.OptionalInteger("pairs")) {
    Require(*pairs >= 1 && *pairs <= 50, field + ".pairs",
            "must be an integer from 1 to 50 (got " + std::to_string(*pairs) + ")");
    options.pairs = static_cast<int>(*pairs);
  }
  if (auto method = ora.OptionalString("method")) {
    Require(*method == "oustaloup" || *method == "refined", field + ".method",
            "must be \"oustaloup\" or \"refined\" (got \"" + *method + "\")");
    options.method = *method == "refined" ? OraMethod::kRefinedOustaloup : OraMethod::kOustaloup;
  }
  options.refined_b = ora.OptionalNumber("refined_b").value_or(options.refined_b);
  options.refined_d = ora.OptionalNumber("refined_d").value_or(options.refined_d);
  ora.Finish();
  ValidateOraOptions(options, field);
  return options;
}

void ReadCommonModel(JsonObjectReader& root, JobSpec& spec) {
  ReadPlant(root.Object("plant"), spec);
  spec.model_ora = root.Has("model_ora") ? ReadOra(root.Object("model_ora"), "model_ora", {})
                                         : OraOptions{};
  root.Accept("model_ora");
  spec.plant_ora = root.Has("plant_ora")
                       ? ReadOra(root.Object("plant_ora"), "plant_ora", spec.model_ora)
                       : spec.model_ora;
  root.Accept("plant_ora");
  if (auto ts = root.OptionalNumber("sampling_time")) {
    Require(*ts > 0.0, "sampling_time", "must be > 0 seconds (got " + FormatValue(*ts) + ")");
    spec.sampling_period_s = *ts;
  }
}

std::uint64_t ReadSeed(JsonObjectReader& reader, const std::string& key, std::uint64_t fallback) {
  const auto seed = reader.OptionalInteger(key);
  if (!seed) return fallback;
  Require(*seed >= 0, reader.PathOf(key), "must be a whole number >= 0");
  return static_cast<std::uint64_t>(*seed);
}

void ReadFree(JsonObjectReader model, JobSpec& spec) {
  spec.free_name = "all";
  if (model.Has("free")) {
    const nlohmann::json& free = model.Value("free");
    if (free.is_string()) {
      const std::string name = free.get<std::string>();
      Require(name == "all" || name == "numerator" || name == "denominator", "model.free",
              "must be \"all\", \"numerator\", \"denominator\" or a list of θ indices (got \"" +
                  name + "\")");
      spec.free_name = name;
    } else {
      Require(free.is_array() && !free.empty(), "model.free",
              "must be \"all\", \"numerator\", \"denominator\" or a non-empty list of θ indices");
      spec.free_name = "indices";
      for (std::size_t i = 0; i < free.size(); ++i) {
        const std::string at = "model.free[" + std::to_string(i) + "]";
        Require(free[i].is_number_integer() && free[i].get<std::int64_t>() >= 0 &&
                    free[i].get<std::int64_t>() < 1000,
                at, "must be a θ index from 0 to 999");
        spec.free.push_back(free[i].get<int>());
      }
    }
  }
  model.Accept("free");
  model.Finish();
}

void ReadInput(JsonObjectReader input, JobSpec& spec) {
  if (input.Has("samples")) {
    spec.input.samples = input.NumberArray("samples");
    Require(!input.Has("type") && !input.Has("power"), "input",
            "give either samples or a generated signal (type, power, seed), not both");
  } else {
    const std::string type = input.OptionalString("type").value_or("white");
    Require(type == "white" || type == "prbs" || type == "step", "input.type",
            "must be \"white\", \"prbs\" or \"step\" (got \"" + type + "\")");
    spec.input.type = type == "white"  ? TestInputType::kWhite
                      : type == "prbs" ? TestInputType::kPrbs
                                       : TestInputType::kStep;
    spec.input.power = input.OptionalNumber("power").value_or(1.0);
    Require(spec.input.power > 0.0, "input.power",
            "must be > 0 (got " + FormatValue(spec.input.power) + ")");
    spec.input.seed = ReadSeed(input, "seed", 1);
  }
  input.Accept("type");
  input.Accept("power");
  input.Accept("seed");
  input.Finish();
}

void ReadSimulationOptions(JsonObjectReader simulation, JobSpec& spec) {
  if (auto method = simulation.OptionalString("method")) {
    Require(*method == "cvode" || *method == "exact", "simulation.method",
            "must be \"cvode\" or \"exact\" (got \"" + *method + "\")");
    spec.simulation.method =
        *method == "cvode" ? SimulationMethod::kCvode : SimulationMethod::kExactRecursion;
  }
  if (auto rtol = simulation.OptionalNumber("relative_tolerance")) {
    Require(*rtol > 0.0 && *rtol < 1.0, "simulation.relative_tolerance", "must be in (0, 1)");
    spec.simulation.relative_tolerance = *rtol;
  }
  if (auto atol = simulation.OptionalNumber("absolute_tolerance")) {
    Require(*atol > 0.0, "simulation.absolute_tolerance", "must be > 0");
    spec.simulation.absolute_tolerance = *atol;
  }
  simulation.Finish();
}

void ReadIdentificationOptions(JsonObjectReader identification, JobSpec& spec) {
  if (auto iterations = identification.OptionalInteger("max_iterations")) {
    Require(*iterations >= 1 && *iterations <= 100000, "identification.max_iterations",
            "must be from 1 to 100000");
    spec.identification.max_iterations = static_cast<int>(*iterations);
  }
  if (auto tolerance = identification.OptionalNumber("tolerance")) {
    Require(*tolerance > 0.0 && *tolerance < 1.0, "identification.tolerance", "must be in (0, 1)");
    spec.identification.tolerance = *tolerance;
  }
  identification.Finish();
}

void ReadData(JsonObjectReader data, JobSpec& spec) {
  Require(!data.Has("csv"), "data.csv",
          "CSV files are read by the client; this job needs inline \"u\" and \"y\" arrays");
  data.Accept("csv");
  spec.data_u = data.NumberArray("u");
  spec.data_y = data.NumberArray("y");
  Require(!spec.data_u.empty(), "data.u", "must hold at least one sample");
  Require(spec.data_u.size() == spec.data_y.size(), "data",
          "u and y must have equal lengths (got " + std::to_string(spec.data_u.size()) + " and " +
              std::to_string(spec.data_y.size()) + ")");
  Require(static_cast<std::int64_t>(spec.data_u.size()) <= kMaximumSamples, "data.u",
          "must hold at most 10^7 samples");
  data.Finish();
}

void ReadDesign(JsonObjectReader design, JobSpec& spec) {
  DesignSpec& out = spec.design;
  const std::string objective = design.OptionalString("objective").value_or("A");
  Require(objective == "min-power" || objective == "A" || objective == "D" || objective == "E",
          "design.objective",
          "must be \"min-power\", \"A\", \"D\" or \"E\" (got \"" + objective + "\")");
  out.objective = objective == "min-power" ? DesignObjective::kMinPower
                  : objective == "A"       ? DesignObjective::kAOptimal
                  : objective == "D"       ? DesignObjective::kDOptimal
                                           : DesignObjective::kEOptimal;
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
  if (auto solver = design.OptionalString("solver")) {
    Require(*solver == "dsdp" || *solver == "csdp", "design.solver",
            "must be \"dsdp\" or \"csdp\" (got \"" + *solver + "\")");
    out.solver = *solver;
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
    out.criterion = application.OptionalString("criterion").value_or("relative-frequency-error");
    Require(out.criterion == "relative-frequency-error" || out.criterion == "frequency-error" ||
                out.criterion == "hessian",
            "design.application.criterion",
            "must be \"relative-frequency-error\", \"frequency-error\" or \"hessian\" (got \"" +
                out.criterion + "\")");
    if (out.criterion == "hessian") {
      const nlohmann::json& rows = application.Value("hessian");
      Require(rows.is_array() && !rows.empty(), "design.application.hessian",
              "must be a square matrix (a list of rows)");
      const auto n = static_cast<Eigen::Index>(rows.size());
      out.hessian.resize(n, n);
      for (Eigen::Index i = 0; i < n; ++i) {
        const std::string row_path = "design.application.hessian[" + std::to_string(i) + "]";
        Require(rows[i].is_array() && static_cast<Eigen::Index>(rows[i].size()) == n, row_path,
                "must have " + std::to_string(n) + " entries (the matrix must be square)");
        for (Eigen::Index j = 0; j < n; ++j)
          out.hessian(i, j) = ReadFiniteNumber(rows[i][j], row_path + "[" + std::to_string(j) + "]");
      }
    } else {
      Require(!application.Has("hessian"), "design.application.hessian",
              "is only used with criterion \"hessian\"");
      application.Accept("hessian");
    }
    application.Finish();
  }
  design.Accept("application");
  design.Finish();
}

// How long the daemon lets the job run (foid run ignores it: the user is at the terminal).
void ReadLimits(JsonObjectReader limits, JobSpec& spec) {
  if (auto time_s = limits.OptionalNumber("time_s")) {
    Require(*time_s > 0.0 && *time_s <= kMaximumTimeLimitS, "limits.time_s",
            "must be > 0 and at most 604800 s, one week (got " + FormatValue(*time_s) + ")");
    spec.time_limit_s = *time_s;
  }
  limits.Finish();
}

void ReadExperiment(JsonObjectReader experiment, JobSpec& spec) {
  ExperimentSpec& out = spec.experiment;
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

}  // namespace

const char* ToString(JobKind kind) {
  switch (kind) {
    case JobKind::kSimulate: return "simulate";
    case JobKind::kIdentify: return "identify";
    case JobKind::kDesign: return "design";
    case JobKind::kExperiment: return "experiment";
  }
  return "unknown";
}

JobSpec ParseJobSpec(const nlohmann::json& document) {
  JsonObjectReader root(document, "");
  JobSpec spec;
  const std::string kind = root.String("kind");
  Require(kind == "simulate" || kind == "identify" || kind == "design" || kind == "experiment",
          "kind",
          "must be \"design\", \"experiment\", \"simulate\" or \"identify\" (got \"" + kind +
              "\")");
  spec.kind = kind == "simulate"   ? JobKind::kSimulate
              : kind == "identify" ? JobKind::kIdentify
              : kind == "design"   ? JobKind::kDesign
                                   : JobKind::kExperiment;
  ReadCommonModel(root, spec);
  if (auto variance = root.OptionalNumber("noise_variance")) {
    Require(*variance >= 0.0, "noise_variance", "must be >= 0 (got " + FormatValue(*variance) + ")");
    spec.noise_variance = *variance;
  }
  spec.noise_seed = ReadSeed(root, "noise_seed", 1);
  if (root.Has("model")) ReadFree(root.Object("model"), spec);
  else spec.free_name = "all";
  root.Accept("model");
  if (root.Has("identification")) ReadIdentificationOptions(root.Object("identification"), spec);
  root.Accept("identification");

  const bool designs = spec.kind == JobKind::kDesign || spec.kind == JobKind::kExperiment;
  if (designs) {
    Require(root.Has("design"), "design", "is required for " + kind + " jobs");
    ReadDesign(root.Object("design"), spec);
  } else {
    Require(!root.Has("design"), "design", "is for design and experiment jobs");
  }
  root.Accept("design");
  if (spec.kind == JobKind::kExperiment) {
    if (root.Has("experiment")) ReadExperiment(root.Object("experiment"), spec);
    if (spec.experiment.power_bounds.empty()) {
      Require(spec.design.power_bound || spec.design.spectrum_bound ||
                  spec.design.objective == DesignObjective::kMinPower,
              "experiment.power_bounds", "give power bounds to sweep, or design.power_bound");
    }
    Require(spec.noise_variance > 0.0, "noise_variance",
            "must be > 0 for an experiment (it sets the Fisher information)");
  } else {
    Require(!root.Has("experiment"), "experiment", "is for experiment jobs");
  }
  root.Accept("experiment");
  if (spec.kind == JobKind::kDesign) {
    Require(spec.noise_variance > 0.0, "noise_variance",
            "must be > 0 for a design (it sets the Fisher information)");
  }

  if (spec.kind == JobKind::kSimulate || spec.kind == JobKind::kExperiment) {
    Require(!root.Has("data"), "data", "is for identify jobs");
    if (root.Has("input")) {
      Require(spec.kind == JobKind::kSimulate, "input",
              "is for simulate jobs; an experiment's input is the designed spectrum");
      ReadInput(root.Object("input"), spec);
    }
    root.Accept("input");
    if (root.Has("simulation")) ReadSimulationOptions(root.Object("simulation"), spec);
    root.Accept("simulation");
    const auto samples = root.OptionalInteger("samples");
    if (spec.input.samples) {
      spec.samples = static_cast<std::int64_t>(spec.input.samples->size());
      Require(!samples || *samples == spec.samples, "samples",
              "must equal the length of input.samples (" + std::to_string(spec.samples) + ")");
    } else if (samples) {
      spec.samples = *samples;
    }
    Require(spec.samples >= 1 && spec.samples <= kMaximumSamples, "samples",
            "must be from 1 to 10^7 (got " + std::to_string(spec.samples) + ")");
  } else if (spec.kind == JobKind::kDesign) {
    Require(!root.Has("input") && !root.Has("data") && !root.Has("simulation"), "input",
            "a design job takes no input, data or simulation settings");
    if (auto samples = root.OptionalInteger("samples")) spec.samples = *samples;
    Require(spec.samples >= 1 && spec.samples <= kMaximumSamples, "samples",
            "must be from 1 to 10^7 (got " + std::to_string(spec.samples) + ")");
  } else {
    Require(!root.Has("input"), "input", "is for simulate jobs; an identify job takes \"data\"");
    ReadData(root.Object("data"), spec);
    spec.samples = static_cast<std::int64_t>(spec.data_u.size());
    Require(!root.Has("samples") || root.Integer("samples") == spec.samples, "samples",
            "must equal the length of the data (" + std::to_string(spec.samples) + ")");
    root.Accept("samples");
  }
  if (root.Has("limits")) ReadLimits(root.Object("limits"), spec);
  root.Accept("limits");
  root.Finish();
  RequireBoundedWork(spec);
  return spec;
}

JobSpec ParseModelSpec(const nlohmann::json& document) {
  JsonObjectReader root(document, "");
  JobSpec spec;
  ReadCommonModel(root, spec);
  return spec;  // other fields belong to the job and are checked when it runs
}

}  // namespace foid
