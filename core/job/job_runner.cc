#include "core/job/job_runner.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

#include "core/invalid_argument.h"
#include "core/job/json_matrix.h"
#include "core/job/advise_jobs.h"
#include "core/job/design_jobs.h"
#include "core/job/identify_data.h"
#include "core/job/identify_jobs.h"
#include "core/job/signal_jobs.h"
#include "core/simulation/sampled_simulation.h"
#include "core/model/zero_order_hold.h"
#include "core/invariant.h"

namespace foid {
namespace {

using nlohmann::json;

json ComplexList(const std::vector<std::complex<double>>& values) {
  json list = json::array();
  for (const std::complex<double>& value : values) list.push_back({value.real(), value.imag()});
  return list;
}


// The "model" object of every job result: the OE structure, θ0 and the free set, and the
// continuous ORA model and the discrete state space behind it. The last two are a few dozen
// numbers; they are here so that `foid export` can hand a result's models to MATLAB or
// python-control without the spec (a result file does not carry its spec).
json JobModelJson(const PlantModel& model, const std::vector<int>& free) {
  json out = OeModelJson(model.oe);
  out["theta0"] = model.oe.Theta();
  out["free"] = free;
  out["dc_gain"] = model.discrete.DcGain();
  out["states"] = model.continuous.state_space.states();
  out["continuous"] = {{"num", model.continuous.numerator},
                       {"den", model.continuous.denominator},
                       {"state_space", StateSpaceJson(model.continuous.state_space)}};
  out["state_space"] = StateSpaceJson(model.discrete);
  return out;
}

json TermsJson(const std::vector<FractionalTerm>& terms) {
  json list = json::array();
  for (const FractionalTerm& term : terms) list.push_back({term.coefficient, term.order});
  return list;
}

// The spec's model section and the numbers a plot or report of the result needs (the plant,
// N, γ, the signal seed), so that a stored result stands alone: `foid plot` rebuilds the
// models from it with ParseModelSpec. Bounded: no data, no signal.
json JobSetupJson(const JobSpec& spec) {
  return {{"plant", {{"num", TermsJson(spec.plant.numerator)}, {"den", TermsJson(spec.plant.denominator)}}},
          {"model_ora", OraJson(spec.model_ora)},
          {"plant_ora", OraJson(spec.plant_ora)},
          {"sampling_time", spec.sampling_period_s},
          {"samples", spec.samples},
          {"noise_variance", spec.noise_variance},
          {"design",
           {{"gamma", spec.design.gamma},
            {"confidence", spec.design.confidence},
            {"power_bound", spec.design.power_bound ? json(*spec.design.power_bound) : json(nullptr)},
            {"signal_seed", spec.design.signal_seed}}}};
}

const char* MethodName(SimulationMethod method) {
  switch (method) {
    case SimulationMethod::kCvode: return "cvode";
    case SimulationMethod::kArkode: return "arkode";
    case SimulationMethod::kExactRecursion: return "exact";
  }
  FOID_UNREACHABLE("a SimulationMethod outside the enum");
}

// A simulate job's periodic input (multisine or binary of input.c), or none.
std::optional<RealizedSignal> PeriodicInput(const JobSpec& spec) {
  if (!spec.input.periodic) return std::nullopt;
  return RealizeSignal(spec.input.spectrum, static_cast<std::size_t>(spec.samples),
                       *spec.input.periodic);
}

// The samples a simulate job plays: given, a test signal, or the periodic signal as played
// (its offset included: the simulated plant sees what the rig would).
std::vector<double> SimulationInput(const JobSpec& spec, const std::optional<RealizedSignal>& periodic) {
  if (spec.input.samples) return *spec.input.samples;
  if (periodic) return PlayedSignal(*periodic);
  return GenerateTestInput(spec.input.type, static_cast<std::size_t>(spec.samples),
                           spec.input.power, spec.input.seed);
}

json RunSimulate(const JobSpec& spec, const PlantModel& model, const std::vector<int>& free) {
  const PlantModel plant = BuildPlantModel(spec.plant, spec.plant_ora, spec.sampling_period_s);
  const std::optional<RealizedSignal> periodic = PeriodicInput(spec);
  const SampledSimulation simulation =
      SimulateSampled(plant.continuous.state_space, SimulationInput(spec, periodic), spec.sampling_period_s,
                      spec.noise_variance, spec.noise_seed, spec.simulation);
  const SimulationDiagnostics& d = simulation.diagnostics;
  json result = {
      {"model", JobModelJson(model, free)},
      {"simulation",
       {{"t", simulation.time_s},
        {"u", simulation.input},
        {"y", simulation.output},
        {"y_noiseless", simulation.noiseless_output},
        {"plant_states", plant.continuous.state_space.states()},
        {"noise_variance", spec.noise_variance},
        {"solver",
         {{"name", d.solver},
          {"method", MethodName(spec.simulation.method)},
          {"steps", d.internal_steps},
          {"rhs_evaluations", d.rhs_evaluations},
          {"jacobian_evaluations", d.jacobian_evaluations},
          {"succeeded", d.succeeded},
          {"message", d.message}}}}}};
  if (periodic) {
    json signal = SignalJson(*periodic, std::nullopt);
    signal.erase("u");  // simulation.u holds the samples
    result["input_signal"] = std::move(signal);
  }
  json out = {{"kind", "simulate"}, {"status", d.succeeded ? "done" : "failed"},
              {"error", nullptr}, {"result", result}};
  if (!d.succeeded) out["error"] = {{"field", "simulation"}, {"rule", d.message}};
  return out;
}

json RunIdentify(const JobSpec& spec, const PlantModel& model, const std::vector<int>& free) {
  const OeEstimate estimate =
      IdentifyOutputError(spec.data_u, spec.data_y, model.oe, free, spec.identification);
  json estimate_json = OeEstimateJson(estimate);
  if (!spec.fractional_estimate.empty()) estimate_json["fractional"] = FractionalEstimateJson(spec);
  return {{"kind", "identify"},
          {"status", "done"},
          {"error", nullptr},
          {"result", {{"model", JobModelJson(model, free)}, {"estimate", estimate_json}}}};
}

}  // namespace

PlantModel BuildPlantModel(const FractionalTransferFunction& plant, const OraOptions& ora,
                           double sampling_period_s) {
  PlantModel model;
  model.continuous = ApproximateFractionalPlant(plant, ora);
  model.discrete = DiscretizeZeroOrderHold(model.continuous.state_space, sampling_period_s);
  model.oe = OeModelFromStateSpace(model.discrete);
  return model;
}

std::vector<int> ResolveFreeParameters(const JobSpec& spec, const DiscreteOeModel& model) {
  const int nb = model.numerator_terms();
  const int n = model.parameters();
  std::vector<int> free;
  if (spec.free_set == FreeSet::kAll) {
    free.resize(n);
    std::iota(free.begin(), free.end(), 0);
  } else if (spec.free_set == FreeSet::kNumerator) {
    free.resize(nb);
    std::iota(free.begin(), free.end(), 0);
  } else if (spec.free_set == FreeSet::kDenominator) {
    Require(n > nb, "model.free", "the model has no denominator parameters to free");
    for (int i = nb; i < n; ++i) free.push_back(i);
  } else {
    for (std::size_t i = 0; i < spec.free.size(); ++i) {
      Require(spec.free[i] < n, "model.free[" + std::to_string(i) + "]",
              "index " + std::to_string(spec.free[i]) + " is outside θ (the model has " +
                  std::to_string(n) + " parameters: " + std::to_string(nb) + " b, " +
                  std::to_string(n - nb) + " f)");
      Require(std::count(spec.free.begin(), spec.free.end(), spec.free[i]) == 1,
              "model.free[" + std::to_string(i) + "]", "duplicate index");
      free.push_back(spec.free[i]);
    }
    std::sort(free.begin(), free.end());
  }
  return free;
}

json ModelReport(const JobSpec& spec) {
  const PlantModel model = BuildPlantModel(spec.plant, spec.model_ora, spec.sampling_period_s);
  return {{"model",
           {{"continuous",
             {{"num", model.continuous.numerator},
              {"den", model.continuous.denominator},
              {"poles", ComplexList(model.continuous.poles)},
              {"zeros", ComplexList(model.continuous.zeros)},
              {"states", model.continuous.state_space.states()},
              {"dc_gain", model.continuous.state_space.DcGain()}}},
            {"discrete",
             {{"state_space", StateSpaceJson(model.discrete)},
              {"b", model.oe.b},
              {"f", model.oe.f},
              {"nk", model.oe.delay},
              {"ts", model.oe.sampling_period_s},
              {"dc_gain", model.discrete.DcGain()}}}}}};
}

namespace {

// RunJob once an identify job's data are preprocessed.
json RunPreparedJob(const JobSpec& spec) {
  if (spec.structure) return RunStructureIdentify(spec);  // no plant, so no PlantModel
  const PlantModel model = BuildPlantModel(spec.plant, spec.model_ora, spec.sampling_period_s);
  const std::vector<int> free = ResolveFreeParameters(spec, model.oe);
  json out;
  switch (spec.kind) {
    case JobKind::kSimulate: out = RunSimulate(spec, model, free); break;
    case JobKind::kIdentify: out = RunIdentify(spec, model, free); break;
    case JobKind::kDesign: out = RunDesignJob(spec, model, free); break;
    case JobKind::kExperiment: out = RunExperimentJob(spec, model, free); break;
    case JobKind::kAdvise: out = RunAdviseJob(spec, model, free); break;
  }
  AddJobModel(out, spec, model, free);
  return out;
}

}  // namespace

json RunJob(const JobSpec& spec) {
  if (spec.kind != JobKind::kIdentify) return RunPreparedJob(spec);
  json preprocess = {{"method", ToString(DataPreprocessing::kNone)}};
  json out;
  if (spec.data_preprocessing == DataPreprocessing::kNone) {
    out = RunPreparedJob(spec);
  } else {
    JobSpec prepared = spec;  // a copy only when the data change
    preprocess = PreprocessIdentifyData(prepared);
    out = RunPreparedJob(prepared);
  }
  if (out["result"].is_object()) {
    out["result"]["preprocess"] = preprocess;
    out["result"]["warnings"] = IdentifyDataWarnings(spec);  // on the data as measured
  }
  return out;
}

void AddJobModel(json& job_output, const JobSpec& spec, const PlantModel& model,
                 const std::vector<int>& free) {
  if (!job_output["result"].is_object()) return;
  if (!job_output["result"].contains("model")) job_output["result"]["model"] = JobModelJson(model, free);
  job_output["result"]["setup"] = JobSetupJson(spec);
}

}  // namespace foid
