#include "client/plot/plot_input.h"

#include <cstdio>

#include "client/parameter_names.h"
#include "core/invalid_argument.h"
#include "core/job/job_spec.h"
#include "core/job/json_archive.h"
#include "core/job/result_parts.h"

namespace foid::client {
namespace {

using nlohmann::json;

DesignRow RowOf(const DesignResult& design) {
  DesignRow out;
  out.c = design.spectrum.c;
  out.covariance_bound = design.covariance_bound;
  out.signal = design.signal;
  if (design.signal) out.max_instantaneous_power = design.signal->max_instantaneous_power;
  return out;
}

DesignRow RowOf(const result::ExperimentRow& row) {
  DesignRow out = row.design ? RowOf(*row.design) : DesignRow{};
  out.power_bound = row.power_bound;
  if (row.error) out.error = row.error->field + ": " + row.error->rule;
  if (row.statistics) {
    out.estimates = row.statistics->estimates;
    out.mape_percent = row.statistics->mape;
    out.max_instantaneous_power = row.statistics->max_instantaneous_power;
    out.inside_share = row.statistics->inside_share;
  }
  out.signal = row.signal;
  return out;
}

}  // namespace

std::string PlotInput::ParameterName(int index) const {
  return TypesetParameterName(index, numerator_terms);
}

std::vector<const DesignRow*> PlotInput::SolvedRows() const {
  std::vector<const DesignRow*> solved;
  for (const DesignRow& row : rows)
    if (!row.c.empty()) solved.push_back(&row);
  return solved;
}

PlotInput ReadPlotInput(const json& document) { return ReadPlotInput(JobResultFromJson(document)); }

PlotInput ReadPlotInput(const JobResult& job) {
  if (!job.result) {
    throw InvalidArgument("result", std::string("the job has no result to draw (status ") + ToString(job.status) +
                                        (job.error ? ": " + job.error->field + ": " + job.error->rule : "") + ")");
  }
  const result::Model& model = ModelOf(*job.result);
  const result::Setup& setup = SetupOf(*job.result);
  Require(!model.structure, "result.model.structure",
          "a structure-only identification has no plant model to plot (its OE estimate is "
          "result.estimate)");
  Require(setup.plant && setup.design, "result.setup",
          "lacks the plant and design setup plots need (run the job again with this foid version)");
  PlotInput input;
  input.kind = job.kind;
  input.theta0 = model.theta0;
  input.free = model.free;
  input.numerator_terms = static_cast<int>(model.oe.b.size());
  // The spec-form setup is parsed as a spec's model section, so that the plot's models are
  // the ones the spec rules define (the same ORA, ZOH and OE conversion the job used).
  input.setup = ParseModelSpec(ToJson(setup));
  input.model = PlantModelOf(model);  // the model the job used, as it reported it
  input.samples = static_cast<long>(setup.samples);
  input.gamma = setup.design->gamma;
  input.confidence = setup.design->confidence;
  input.signal_seed = setup.design->signal_seed;
  input.identified = ReadIdentifiedModel(job);
  if (const auto* experiment = std::get_if<ExperimentResult>(&*job.result)) {
    input.application_hessian = experiment->application_hessian;
    for (const result::ExperimentRow& row : experiment->monte_carlo.table) input.rows.push_back(RowOf(row));
  } else if (const auto* design = std::get_if<DesignJobResult>(&*job.result)) {
    if (design->design.application_hessian) input.application_hessian = *design->design.application_hessian;
    input.rows.push_back(RowOf(design->design));
    input.rows.back().power_bound = setup.design->power_bound;
  }
  return input;
}

std::string BoundLabel(const DesignRow& row) {
  if (!row.power_bound) return "no power bound";
  char text[48];
  std::snprintf(text, sizeof text, "δ = %g", *row.power_bound);
  return text;
}

}  // namespace foid::client
