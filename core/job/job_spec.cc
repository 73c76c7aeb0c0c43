#include "core/job/job_spec.h"

#include <algorithm>

#include "core/invalid_argument.h"
#include "core/job/campaign_section.h"
#include "core/job/advise_section.h"
#include "core/job/data_section.h"
#include "core/job/design_section.h"
#include "core/job/enum_names.h"
#include "core/job/identify_section.h"
#include "core/job/job_work_bounds.h"
#include "core/job/json_reader.h"
#include "core/job/result_enums.h"
#include "core/job/signal_section.h"
#include "core/job/spec_enums.h"
#include "core/simulation/input_realization.h"

namespace foid {
namespace {

constexpr std::int64_t kMaximumSamples = 10'000'000;
constexpr double kMaximumTimeLimitS = 604800.0;

// The fields each object of the spec may hold, for JsonObjectReader::RejectUnknownFields: a
// misspelled field is named before any rule about the fields that are there. Sections read
// elsewhere (design, experiment, advise, placement) reject theirs when they finish.
const std::vector<std::string> kTopLevelFields = {
    "kind", "plant", "model_ora", "plant_ora", "sampling_time", "noise_variance", "noise_seed",
    "model", "identification", "design", "experiment", "input", "simulation", "samples", "data",
    "advise", "campaign", "limits", "placement"};
const std::vector<std::string> kPlantFields = {"gain", "time_constant", "alpha", "num", "den"};
const std::vector<std::string> kOraFields = {"band", "pairs", "method", "refined_b", "refined_d"};
const std::vector<std::string> kModelFields = {"free", "structure"};
// The periodic inputs' own fields (core/job/signal_section.h), beside the test signals'.
const std::vector<std::string> kPeriodicInputFields = {
    "c", "amplitude_bound", "offset", "range", "period", "lead_in", "crest_factor_iterations"};
const std::vector<std::string> kInputFields = {"samples", "type", "power", "seed", "c",
                                               "amplitude_bound", "offset", "range", "period",
                                               "lead_in", "crest_factor_iterations"};
const std::vector<std::string> kSimulationFields = {"method", "relative_tolerance", "absolute_tolerance"};
const std::vector<std::string> kIdentificationFields = {"max_iterations", "tolerance", "estimate",
                                                        "preprocess", "warm_up_samples"};
const std::vector<std::string> kLimitsFields = {"time_s"};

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
  plant.RejectUnknownFields(kPlantFields);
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
  ora.RejectUnknownFields(kOraFields);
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
  // The weights shape only the refined filter; with Oustaloup's they would be ignored.
  for (const char* weight : {"refined_b", "refined_d"}) {
    Require(options.method == OraMethod::kRefinedOustaloup || !ora.Has(weight),
            field + "." + weight, "is for method \"refined\" only");
  }
  options.refined_b = ora.OptionalNumber("refined_b").value_or(options.refined_b);
  options.refined_d = ora.OptionalNumber("refined_d").value_or(options.refined_d);
  ora.Finish();
  ValidateOraOptions(options, field);
  return options;
}

void ReadSamplingTime(JsonObjectReader& root, JobSpec& spec) {
  if (auto ts = root.OptionalNumber("sampling_time")) {
    Require(*ts > 0.0, "sampling_time", "must be > 0 seconds (got " + FormatValue(*ts) + ")");
    spec.sampling_period_s = *ts;
  }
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
  ReadSamplingTime(root, spec);
}

// A campaign without a plant runs on a rig, which is the plant: the model's ORA and Ts only
// (the model is built at each estimate); nothing is simulated.
void ReadRigModel(JsonObjectReader& root, JobSpec& spec) {
  Require(!root.Has("plant_ora"), "plant_ora",
          "is the simulated plant's fidelity; a campaign on a rig (no plant) simulates nothing");
  spec.model_ora = root.Has("model_ora") ? ReadOra(root.Object("model_ora"), "model_ora", {})
                                         : OraOptions{};
  root.Accept("model_ora");
  spec.plant_ora = spec.model_ora;
  ReadSamplingTime(root, spec);
  spec.campaign.on_rig = true;
}

// An identify job with "model": {"structure": …} has no plant, hence no ORA: only Ts.
void ReadStructureOnlyModel(JsonObjectReader& root, JobSpec& spec) {
  Require(spec.kind == JobKind::kIdentify, "model.structure",
          "is for identify jobs (other kinds need a plant)");
  Require(!root.Has("plant"), "plant", "give either a plant or model.structure, not both");
  Require(!root.Has("model_ora"), "model_ora",
          "is for a plant's model; model.structure fits the OE orders from the data");
  ReadSamplingTime(root, spec);
}

void ReadFree(JsonObjectReader model, JobSpec& spec) {
  model.RejectUnknownFields(kModelFields);
  spec.free_set = FreeSet::kAll;
  if (model.Has("structure")) {
    spec.structure = ReadModelStructure(model.Object("structure"));
    Require(!model.Has("free") || model.Value("free") == "all", "model.free",
            "model.structure fits all of θ from the data; give no free list or \"all\"");
  }
  model.Accept("structure");
  if (model.Has("free")) {
    const nlohmann::json& free = model.Value("free");
    if (free.is_string()) {
      spec.free_set =
          RequireEnumName<FreeSet>(free.get<std::string>(), "model.free", "a list of θ indices");
    } else {
      Require(free.is_array() && !free.empty(), "model.free",
              "must be \"all\", \"numerator\", \"denominator\" or a non-empty list of θ indices");
      spec.free_set = FreeSet::kIndices;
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

// A periodic input of a simulate job: the multisine or binary signal of a spectrum c (a flat
// one of the given power when there is no c), as a design would end in.
void ReadPeriodicInput(JsonObjectReader& input, JobSpec& spec) {
  std::optional<std::size_t> lead_in;
  spec.input.periodic = ReadSignalFields(input, 1, false, lead_in);
  spec.input.periodic->lead_in = lead_in.value_or(0);
  if (input.Has("c")) {
    Require(!input.Has("power"), "input.power", "give either the spectrum c or a flat power, not both");
    spec.input.spectrum = input.NumberArray("c");
    Require(!spec.input.spectrum.empty() && spec.input.spectrum.size() <= 1000, "input.c",
            "must hold 1 to 1000 coefficients c_0 … c_{m−1}");
    Require(spec.input.spectrum[0] > 0.0, "input.c",
            "c_0 (the input power) must be > 0 (got " + FormatValue(spec.input.spectrum[0]) + ")");
    const double minimum = SpectrumMinimum(spec.input.spectrum);
    Require(minimum >= -1e-9 * spec.input.spectrum[0], "input.c",
            "must be a spectrum: Φu(ω) = c_0 + 2 Σ c_k cos kω dips to " + FormatValue(minimum) +
                " < 0");
  } else {
    spec.input.power = input.OptionalNumber("power").value_or(1.0);
    Require(spec.input.power > 0.0, "input.power",
            "must be > 0 (got " + FormatValue(spec.input.power) + ")");
    spec.input.spectrum = {spec.input.power};
  }
  input.Accept("c");
  input.Accept("power");
}

void ReadInput(JsonObjectReader input, JobSpec& spec) {
  input.RejectUnknownFields(kInputFields);
  if (input.Has("samples")) {
    spec.input.samples = input.NumberArray("samples");
    Require(!input.Has("type") && !input.Has("power"), "input",
            "give either samples or a generated signal (type, power, seed), not both");
  } else {
    const std::string type = input.OptionalString("type").value_or("white");
    if (type == "multisine" || type == "binary") {
      ReadPeriodicInput(input, spec);
      input.Finish();
      return;
    }
    Require(type == "white" || type == "prbs" || type == "step", "input.type",
            "must be \"white\", \"prbs\", \"step\", \"multisine\" or \"binary\" (got \"" + type +
                "\")");
    for (const std::string& field : kPeriodicInputFields) {
      Require(!input.Has(field), input.PathOf(field),
              "is for the periodic inputs (type \"multisine\" or \"binary\"), not \"" + type + "\"");
    }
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
  simulation.RejectUnknownFields(kSimulationFields);
  if (auto method = simulation.OptionalString("method")) {
    Require(*method == "cvode" || *method == "arkode" || *method == "exact", "simulation.method",
            "must be \"cvode\", \"arkode\" or \"exact\" (got \"" + *method + "\")");
    spec.simulation.method = *method == "cvode"    ? SimulationMethod::kCvode
                             : *method == "arkode" ? SimulationMethod::kArkode
                                                   : SimulationMethod::kExactRecursion;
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
  identification.RejectUnknownFields(kIdentificationFields);
  if (auto iterations = identification.OptionalInteger("max_iterations")) {
    Require(*iterations >= 1 && *iterations <= 100000, "identification.max_iterations",
            "must be from 1 to 100000");
    spec.identification.max_iterations = static_cast<int>(*iterations);
  }
  if (auto tolerance = identification.OptionalNumber("tolerance")) {
    Require(*tolerance > 0.0 && *tolerance < 1.0, "identification.tolerance", "must be in (0, 1)");
    spec.identification.tolerance = *tolerance;
  }
  if (identification.Has("estimate"))
    spec.fractional_estimate = ReadFractionalEstimate(identification.Value("estimate"));
  if (auto preprocess = identification.OptionalString("preprocess")) {
    Require(spec.kind == JobKind::kIdentify, "identification.preprocess",
            "is for identify jobs (measured data); an experiment simulates its own");
    spec.data_preprocessing = ReadDataPreprocessing(*preprocess);
  }
  if (auto warm_up = identification.OptionalInteger("warm_up_samples")) {
    // Rig data recorded with a periodic signal's lead-in (foid realize writes it first): the
    // lead-in initializes the predictor and stays out of the loss.
    Require(spec.kind == JobKind::kIdentify, "identification.warm_up_samples",
            "is for identify jobs; an experiment leaves out its own signal's lead-in");
    Require(*warm_up >= 0 && *warm_up <= kMaximumSamples, "identification.warm_up_samples",
            "must be a whole number of samples from 0 to 10^7 (got " + std::to_string(*warm_up) + ")");
    Require(!identification.Has("estimate"), "identification.warm_up_samples",
            "applies to the OE fit; the direct fit of identification.estimate uses every sample");
    spec.identification.warm_up_samples = static_cast<long>(*warm_up);
  }
  identification.Finish();
}

// How long the daemon lets the job run (foid run ignores it: the user is at the terminal).
void ReadLimits(JsonObjectReader limits, JobSpec& spec) {
  limits.RejectUnknownFields(kLimitsFields);
  if (auto time_s = limits.OptionalNumber("time_s")) {
    Require(*time_s > 0.0 && *time_s <= kMaximumTimeLimitS, "limits.time_s",
            "must be > 0 and at most 604800 s, one week (got " + FormatValue(*time_s) + ")");
    spec.time_limit_s = *time_s;
  }
  limits.Finish();
}

// A part names blocks of this experiment's plan (PlanJobUnits): a row that exists and runs
// within experiment.runs, so its work is bounded by the experiment's own (RequireBoundedWork).
void RequirePartFitsExperiment(const JobSpec& spec) {
  Require(spec.kind == JobKind::kExperiment, "placement.part", "is for experiment jobs");
  const std::size_t rows = std::max<std::size_t>(1, spec.experiment.power_bounds.size());
  for (std::size_t i = 0; i < spec.placement.part->units.size(); ++i) {
    const PartUnit& unit = spec.placement.part->units[i];
    const std::string path = "placement.part.units[" + std::to_string(i) + "]";
    Require(static_cast<std::size_t>(unit.bound_index) < rows, path + ".bound_index",
            "must name a row of the experiment (it has " + std::to_string(rows) + ")");
    Require(static_cast<std::int64_t>(unit.first_run) + unit.run_count <= spec.experiment.runs,
            path + ".run_count", "first_run + run_count must not exceed experiment.runs (" +
                                     std::to_string(spec.experiment.runs) + ")");
  }
}

JobKind ReadKind(JsonObjectReader& root) {
  return RequireEnumName<JobKind>(root.String("kind"), "kind");
}

// Top-level fields that only some kinds read. Any other kind rejects them by name, as it
// rejects an unknown field: a value the runner would ignore must not look accepted.
void RejectFieldsTheKindIgnores(const JsonObjectReader& root, JobKind kind) {
  const bool simulates = kind == JobKind::kSimulate || kind == JobKind::kExperiment ||
                         kind == JobKind::kCampaign;
  const bool identifies = kind == JobKind::kIdentify || kind == JobKind::kExperiment ||
                          kind == JobKind::kCampaign;
  Require(kind == JobKind::kSimulate || !root.Has("noise_seed"), "noise_seed",
          "is for simulate jobs (an experiment draws its noise seeds from experiment.seed)");
  Require(simulates || kind == JobKind::kAdvise || !root.Has("plant_ora"), "plant_ora",
          "is for simulate and experiment jobs (the plant they simulate) and advise jobs "
          "(the advisor's reference)");
  Require(kind == JobKind::kAdvise || !root.Has("advise"), "advise", "is for advise jobs");
  Require(kind == JobKind::kCampaign || !root.Has("campaign"), "campaign", "is for campaign jobs");
  Require(identifies || !root.Has("identification"), "identification",
          "is for identify and experiment jobs (the settings of the estimation)");
  Require(kind != JobKind::kIdentify || !root.Has("noise_variance"), "noise_variance",
          "is not for identify jobs (the estimate reports the noise variance of the data)");
}

void ReadNoise(JsonObjectReader& root, JobSpec& spec) {
  if (auto variance = root.OptionalNumber("noise_variance")) {
    Require(*variance >= 0.0, "noise_variance", "must be >= 0 (got " + FormatValue(*variance) + ")");
    spec.noise_variance = *variance;
  }
  spec.noise_seed = ReadSeed(root, "noise_seed", 1);
  if (spec.kind == JobKind::kDesign || spec.kind == JobKind::kExperiment ||
      spec.kind == JobKind::kCampaign) {
    Require(spec.noise_variance > 0.0, "noise_variance",
            std::string("must be > 0 for ") +
                (spec.kind == JobKind::kDesign       ? "a design"
                 : spec.kind == JobKind::kCampaign ? "a campaign"
                                                   : "an experiment") +
                " (it sets the Fisher information)");
  }
  Require(spec.kind != JobKind::kAdvise || spec.noise_variance > 0.0, "noise_variance",
          "must be > 0 for an advise job (it sets the identification error λ n / N)");
}

// The "design" section of design and experiment jobs, and the "experiment" section of the
// latter; other kinds reject both.
void ReadDesignAndExperiment(JsonObjectReader& root, JobSpec& spec) {
  const std::string kind = ToString(spec.kind);
  if (spec.kind == JobKind::kDesign || spec.kind == JobKind::kExperiment ||
      spec.kind == JobKind::kCampaign) {
    Require(root.Has("design"), "design", "is required for " + kind + " jobs");
    ReadDesignSection(root.Object("design"), spec);
  } else if (spec.kind == JobKind::kAdvise && root.Has("design")) {
    ReadDesignSection(root.Object("design"), spec);  // optional: its design is the input
    spec.advise.has_design = true;
  } else {
    Require(!root.Has("design"), "design", "is for design, experiment, advise and campaign jobs");
  }
  root.Accept("design");
  if (spec.kind == JobKind::kExperiment) {
    if (root.Has("experiment")) ReadExperimentSection(root.Object("experiment"), spec);
    // One bound per row: the sweep's bounds replace the design's, which would be ignored.
    Require(spec.experiment.power_bounds.empty() || !spec.design.power_bound, "design.power_bound",
            "must not be given beside experiment.power_bounds (the experiment designs one input "
            "per bound of experiment.power_bounds and would ignore it): give one of the two");
    if (spec.experiment.power_bounds.empty()) {
      Require(spec.design.power_bound || spec.design.spectrum_bound ||
                  spec.design.signal.amplitude_bound ||
                  spec.design.objective == DesignObjective::kMinPower,
              "experiment.power_bounds",
              "give power bounds to sweep, design.power_bound, or design.signal.amplitude_bound");
    }
  } else {
    Require(!root.Has("experiment"), "experiment", "is for experiment jobs");
  }
  root.Accept("experiment");
}

void RequireSampleCount(std::int64_t samples) {
  Require(samples >= 1 && samples <= kMaximumSamples, "samples",
          "must be from 1 to 10^7 (got " + std::to_string(samples) + ")");
}

// Simulate and experiment jobs: the input (simulate only), the integrator and the length.
void ReadSimulatedSignal(JsonObjectReader& root, JobSpec& spec) {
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
  RequireSampleCount(spec.samples);
  if (spec.input.periodic) {
    RequireSignalFitsExperiment(*spec.input.periodic, "input", spec.samples,
                                static_cast<int>(spec.input.spectrum.size()));
  }
}

// A design or advise job: only the length N of the experiment it designs or advises for.
void ReadDesignLength(JsonObjectReader& root, JobSpec& spec) {
  Require(!root.Has("input") && !root.Has("data") && !root.Has("simulation"), "input",
          "a design or advise job takes no input, data or simulation settings");
  if (auto samples = root.OptionalInteger("samples")) spec.samples = *samples;
  RequireSampleCount(spec.samples);
}

// A campaign: its rounds (which set N) and the integrator; the inputs are its designs'.
// On a rig (no plant): "data", the rig's measurements of the rounds so far, instead of the
// integrator, and the guess as the plant the result's model is built at.
void ReadCampaignJob(JsonObjectReader& root, JobSpec& spec) {
  const bool on_rig = spec.campaign.on_rig;
  Require(!root.Has("input"), "input", "a campaign plays its own designed signals: it takes no input");
  Require(on_rig || !root.Has("data"), "data",
          "is for a campaign on a rig (a spec without plant): this one simulates its plant");
  Require(!root.Has("samples"), "samples",
          "a campaign's experiments have campaign.samples_per_round samples each");
  Require(!on_rig || !root.Has("simulation"), "simulation",
          "is the simulated plant's integrator; a campaign on a rig (no plant) simulates nothing");
  if (root.Has("simulation")) ReadSimulationOptions(root.Object("simulation"), spec);
  root.Accept("simulation");
  Require(root.Has("campaign"), "campaign", "is required for campaign jobs");
  ReadCampaignSection(root.Object("campaign"), spec);
  if (on_rig) {
    if (root.Has("data")) ReadDataSection(root.Object("data"), spec);
    const FractionalInertialParameters& guess = spec.campaign.guess;
    spec.plant = FractionalInertialPlant(guess.gain, guess.time_constant_s, guess.alpha);
    spec.alpha = guess.alpha;
  }
  root.Accept("data");
  RequireCampaignDesign(spec);
  Require(spec.design.objective == DesignObjective::kMinPower || spec.design.power_bound ||
              spec.design.spectrum_bound || spec.design.signal.amplitude_bound,
          "design.power_bound",
          "an A-, D- or E-optimal campaign needs design.power_bound, design.spectrum_bound or "
          "design.signal.amplitude_bound (the power of each round)");
}

// An identify job: the measured data; `samples`, if given, must match their length.
void ReadIdentificationData(JsonObjectReader& root, JobSpec& spec) {
  Require(!root.Has("input"), "input", "is for simulate jobs; an identify job takes \"data\"");
  ReadDataSection(root.Object("data"), spec);
  spec.samples = static_cast<std::int64_t>(spec.data_u.size());
  Require(!root.Has("samples") || root.Integer("samples") == spec.samples, "samples",
          "must equal the length of the data (" + std::to_string(spec.samples) + ")");
  root.Accept("samples");
}

}  // namespace

std::optional<DesignObjective> DesignObjectiveFromName(std::string_view name) {
  return EnumFromName<DesignObjective>(name);
}

std::string DesignObjectiveNames() { return QuotedEnumNames<DesignObjective>(); }

JobSpec ParseJobSpec(const nlohmann::json& document) {
  JsonObjectReader root(document, "");
  root.RejectUnknownFields(kTopLevelFields);
  JobSpec spec;
  spec.kind = ReadKind(root);
  RejectFieldsTheKindIgnores(root, spec.kind);
  if (HasModelStructure(document)) ReadStructureOnlyModel(root, spec);
  else if (spec.kind == JobKind::kCampaign && !root.Has("plant")) ReadRigModel(root, spec);
  else ReadCommonModel(root, spec);
  ReadNoise(root, spec);
  if (root.Has("model")) ReadFree(root.Object("model"), spec);
  else spec.free_set = FreeSet::kAll;
  root.Accept("model");
  if (root.Has("identification")) ReadIdentificationOptions(root.Object("identification"), spec);
  root.Accept("identification");
  ReadDesignAndExperiment(root, spec);
  switch (spec.kind) {
    case JobKind::kSimulate:
    case JobKind::kExperiment: ReadSimulatedSignal(root, spec); break;
    case JobKind::kDesign:
    case JobKind::kAdvise: ReadDesignLength(root, spec); break;
    case JobKind::kIdentify: ReadIdentificationData(root, spec); break;
    case JobKind::kCampaign: ReadCampaignJob(root, spec); break;
  }
  root.Accept("campaign");
  if (spec.kind == JobKind::kAdvise) {
    if (root.Has("advise")) ReadAdviseSection(root.Object("advise"), spec);
    if (root.Has("plant_ora")) RequireFinerReference(spec);
  }
  root.Accept("advise");
  if (root.Has("limits")) ReadLimits(root.Object("limits"), spec);
  root.Accept("limits");
  if (root.Has("placement")) spec.placement = ReadPlacementSection(root.Object("placement"));
  root.Accept("placement");
  root.Finish();
  if (spec.placement.part) RequirePartFitsExperiment(spec);
  RequireIdentifySectionsFit(spec);
  Require(spec.identification.warm_up_samples == 0 || !spec.structure, "identification.warm_up_samples",
          "applies to the OE fit of a plant's model; a model.structure fit starts from ARX on every sample");
  // The free set is resolved against the model later; IdentifyOutputError checks the count.
  Require(spec.identification.warm_up_samples < spec.samples, "identification.warm_up_samples",
          "must leave samples to fit after the warm-up (got " +
              std::to_string(spec.identification.warm_up_samples) + " of " + std::to_string(spec.samples) + ")");
  if (spec.kind == JobKind::kDesign || spec.kind == JobKind::kExperiment ||
      spec.kind == JobKind::kCampaign) {
    RequireSignalFitsExperiment(spec.design.signal, "design.signal", spec.samples,
                                spec.design.fir_length);
    Require(spec.experiment.mode != ExperimentMode::kMinPower ||
                (spec.design.signal.family == SignalFamily::kGaussian &&
                 !spec.design.signal.amplitude_bound),
            "design.signal",
            "a min-power experiment (experiment.mode \"min-power\") scales Gaussian realizations "
            "of one spectrum; for a multisine, binary or amplitude-limited signal, run a design "
            "job with design.objective \"min-power\"");
  }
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
