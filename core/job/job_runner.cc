#include "core/job/job_runner.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

#include "core/invalid_argument.h"
#include "core/job/json_matrix.h"
#include "core/job/result_parts.h"
#include "core/job/advise_jobs.h"
#include "core/job/campaign_jobs.h"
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

JobResult RunSimulate(const JobSpec& spec) {
  const PlantModel plant = BuildPlantModel(spec.plant, spec.plant_ora, spec.sampling_period_s);
  const std::optional<RealizedSignal> periodic = PeriodicInput(spec);
  SampledSimulation simulation =
      SimulateSampled(plant.continuous.state_space, SimulationInput(spec, periodic), spec.sampling_period_s,
                      spec.noise_variance, spec.noise_seed, spec.simulation);
  const SimulationDiagnostics& d = simulation.diagnostics;
  SimulateResult result;
  result.simulation = {std::move(simulation.time_s),
                       std::move(simulation.input),
                       std::move(simulation.output),
                       std::move(simulation.noiseless_output),
                       plant.continuous.state_space.states(),
                       spec.noise_variance,
                       {d.solver, MethodName(spec.simulation.method), d.internal_steps, d.rhs_evaluations,
                        d.jacobian_evaluations, d.succeeded, d.message}};
  if (periodic) {
    result.input_signal = SignalResult(*periodic, std::nullopt);
    result.input_signal->u.reset();  // simulation.u holds the samples
  }
  std::optional<JobError> error;
  if (!d.succeeded) error = JobError{"simulation", d.message};
  return FinishedJob(JobKind::kSimulate, std::move(error), std::move(result));
}

JobResult RunIdentify(const JobSpec& spec, const PlantModel& model, const std::vector<int>& free) {
  const OeEstimate estimate =
      IdentifyOutputError(spec.data_u, spec.data_y, model.oe, free, spec.identification);
  IdentifyResult result;
  result.estimate = EstimateResult(estimate);
  if (!spec.fractional_estimate.empty()) result.estimate.fractional = FractionalEstimateResult(spec);
  return FinishedJob(JobKind::kIdentify, std::nullopt, std::move(result));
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
JobResult RunPreparedJob(const JobSpec& spec) {
  if (spec.structure) return RunStructureIdentify(spec);  // no plant, so no PlantModel
  const PlantModel model = BuildPlantModel(spec.plant, spec.model_ora, spec.sampling_period_s);
  const std::vector<int> free = ResolveFreeParameters(spec, model.oe);
  JobResult out;
  switch (spec.kind) {
    case JobKind::kSimulate: out = RunSimulate(spec); break;
    case JobKind::kIdentify: out = RunIdentify(spec, model, free); break;
    case JobKind::kDesign: out = RunDesignJob(spec, model, free); break;
    case JobKind::kExperiment: out = RunExperimentJob(spec, model, free); break;
    case JobKind::kAdvise: out = RunAdviseJob(spec, model, free); break;
    case JobKind::kCampaign: out = RunCampaignJob(spec); break;
  }
  AddJobModel(out, spec, model, free);
  return out;
}

}  // namespace

JobResult RunJob(const JobSpec& spec) {
  if (spec.kind != JobKind::kIdentify) return RunPreparedJob(spec);
  result::Preprocess preprocess{ToString(DataPreprocessing::kNone), std::nullopt, std::nullopt};
  JobResult out;
  if (spec.data_preprocessing == DataPreprocessing::kNone) {
    out = RunPreparedJob(spec);
  } else {
    JobSpec prepared = spec;  // a copy only when the data change
    preprocess = PreprocessIdentifyData(prepared);
    out = RunPreparedJob(prepared);
  }
  if (out.result) {
    IdentifyResult& identified = std::get<IdentifyResult>(*out.result);
    identified.preprocess = std::move(preprocess);
    identified.warnings = IdentifyDataWarnings(spec);  // on the data as measured
  }
  return out;
}

nlohmann::json RunJobJson(const JobSpec& spec) { return ToJson(RunJob(spec)); }

void AddJobModel(JobResult& job, const JobSpec& spec, const PlantModel& model,
                 const std::vector<int>& free) {
  if (!job.result) return;
  std::visit(
      [&](auto& result) {
        result.model = ModelResult(model, free);
        result.setup = SetupResult(spec);
      },
      *job.result);
}

}  // namespace foid
