#include "client/export/export_data.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/invalid_argument.h"
#include "core/model/discrete_oe_model.h"
#include "core/simulation/input_realization.h"

namespace foid::client {
namespace {

using nlohmann::json;

void StateSpaceOf(const result::StateSpace& system, ExportModel& model) {
  model.a = system.a;
  model.b = system.b;
  model.c = system.c;
  model.d = system.d;
}

// q^-nk B(q)/F(q) as a ratio of polynomials in z, highest power first: multiplying both by
// z^(L-1), L = max(nk + nb, nf + 1), gives coefficient lists of equal length L, which is what
// tf(num, den, Ts) in MATLAB and control.tf(num, den, dt) in python-control read.
void OeTransferFunction(const std::vector<double>& b, const std::vector<double>& f, int delay,
                        ExportModel& model) {
  const std::size_t length = std::max(delay + b.size(), f.size());
  model.num.assign(length, 0.0);
  std::copy(b.begin(), b.end(), model.num.begin() + delay);
  model.den.assign(length, 0.0);
  std::copy(f.begin(), f.end(), model.den.begin());
}

std::vector<double> ModelResponse(const ExportData& data, const std::vector<double>& u) {
  DiscreteOeModel model;
  model.b = data.oe_b;
  model.f = data.oe_f;
  model.delay = data.delay;
  model.sampling_period_s = data.sampling_period_s;
  return model.Filter(u);
}

// A design (or one experiment row): its spectrum, and the realized input if it solved.
ExportBound DesignBound(ExportData& data, const std::optional<double>& power_bound, const DesignResult& design,
                        const std::optional<result::Signal>& signal) {
  ExportBound bound;
  bound.power_bound = power_bound;
  bound.spectrum_c = design.spectrum.c;
  if (signal && signal->u) {
    bound.u = *signal->u;
    bound.y = ModelResponse(data, bound.u);
    data.y_source = "model";
  }
  return bound;
}

}  // namespace

ExportData ExportDataFromResult(const json& document) {
  Require(document.is_object(), "result", "must be a JSON object (the output of `foid run --json`)");
  const JobResult job = JobResultFromJson(document);
  ExportData data;
  data.kind = job.kind;
  Require(job.result.has_value(), "result.result",
          std::string("the job has no result (status ") + ToString(job.status) + ")");
  const KindResult& kind_result = *job.result;
  const result::Model& model = ModelOf(kind_result);
  data.sampling_period_s = model.oe.ts;
  data.oe_b = model.oe.b;
  data.oe_f = model.oe.f;
  data.delay = model.oe.nk;
  data.theta0 = model.theta0;
  data.free = model.free;
  Require(data.delay >= 0 && !data.oe_f.empty(), "result.model", "nk must be >= 0 and f non-empty");
  Require(!model.structure, "result.model.structure",
          "a structure-only identification has no plant model to export (its OE estimate is "
          "result.estimate)");
  Require(model.realization.has_value(), "result.model.continuous", "is missing (run the job again)");
  data.continuous.num = model.realization->continuous.num;
  data.continuous.den = model.realization->continuous.den;
  StateSpaceOf(model.realization->continuous.state_space, data.continuous);
  data.discrete.dt = data.sampling_period_s;
  StateSpaceOf(model.realization->state_space, data.discrete);
  OeTransferFunction(data.oe_b, data.oe_f, data.delay, data.discrete);

  if (const auto* simulate = std::get_if<SimulateResult>(&kind_result)) {
    ExportBound bound;
    bound.u = simulate->simulation.u;
    bound.y = simulate->simulation.y;
    data.y_source = "simulation";
    data.bounds.push_back(std::move(bound));
  } else if (std::holds_alternative<IdentifyResult>(kind_result)) {
    data.identified = ReadIdentifiedModel(job);
    const DiscreteOeModel& estimated = data.identified->model;
    data.identified_discrete.dt = data.sampling_period_s;
    OeTransferFunction(estimated.b, estimated.f, estimated.delay, data.identified_discrete);
    data.estimates.push_back({std::nullopt, 0, data.identified->theta});
  } else if (const auto* design = std::get_if<DesignJobResult>(&kind_result)) {
    data.bounds.push_back(DesignBound(data, std::nullopt, design->design, design->design.signal));
  } else if (const auto* experiment = std::get_if<ExperimentResult>(&kind_result)) {
    for (const result::ExperimentRow& row : experiment->monte_carlo.table) {
      if (row.error || !row.design || !row.statistics) continue;  // an infeasible bound has no design to export
      data.bounds.push_back(DesignBound(data, row.power_bound, *row.design, row.signal));
      int run = 0;
      for (const std::vector<double>& theta : row.statistics->estimates)
        data.estimates.push_back({row.power_bound, run++, theta});
    }
  } else {
    throw InvalidArgument("result.kind", std::string("must be simulate, identify, design or experiment, not ") +
                                             ToString(data.kind));
  }
  return data;
}

std::vector<double> SpectrumGridRadS(double sampling_period_s, int points) {
  const double nyquist = std::numbers::pi / sampling_period_s;
  std::vector<double> grid(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i)
    grid[static_cast<std::size_t>(i)] = nyquist * std::pow(10.0, -3.0 + 3.0 * i / (points - 1));
  return grid;
}

double SpectrumAtRadS(const std::vector<double>& c, double omega_rad_s, double sampling_period_s) {
  return SpectrumAt(c, omega_rad_s * sampling_period_s);
}

}  // namespace foid::client
