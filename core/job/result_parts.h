#pragma once

// The result's parts (core/job/job_result.h) built from the structs the stages below return:
// one place that decides how a model, an estimate, a design or a signal is reported.

#include <optional>
#include <vector>

#include "core/design/input_design.h"
#include "core/identification/oe_identification.h"
#include "core/job/design_result.h"
#include "core/job/identify_result.h"
#include "core/job/job_runner.h"
#include "core/job/result_model.h"
#include "core/job/signal_jobs.h"

namespace foid {

/// null for a value JSON cannot carry (an integrator's DC gain, log det of a singular M).
std::optional<double> FiniteOrNull(double value);

result::Ora OraResult(const OraOptions& ora);
result::OePolynomials OePolynomialsOf(const DiscreteOeModel& model);
result::StateSpace StateSpaceResult(const StateSpace& system);

/// result.model: the OE model at model_ora, θ0, the free set, and the continuous ORA model
/// and ZOH state space behind it (so that `foid export` hands them on without the spec).
result::Model ModelResult(const PlantModel& model, const std::vector<int>& free);

/// The inverse of ModelResult for a reader: the model a result reports, as core's types, so
/// that a figure draws the model the job used instead of building it again from the setup.
/// Poles and zeros are not part of the result and stay empty. Throws InvalidArgument naming
/// the field if `model` has no realization (a structure-only identification) or a state
/// space of the wrong shape.
PlantModel PlantModelOf(const result::Model& model);

/// result.setup: the spec's model section and the numbers a plot of the result needs (the
/// plant, N, γ, the signal seed). Bounded: no data, no signal.
result::Setup SetupResult(const JobSpec& spec);

result::Estimate EstimateResult(const OeEstimate& estimate);

std::optional<result::Application> ApplicationResult(const std::optional<ApplicationCheck>& check);

/// The signal a design ends in: the samples played (offset included), the family's
/// parameters and, with `cost`, the realized information and the application check with it.
result::Signal SignalResult(const RealizedSignal& signal, const std::optional<SignalCost>& cost);

/// A solved (or failed: c empty) design's spectrum, information, objective, application
/// check and the solver's account of every attempt.
DesignResult DesignResultOf(const InputDesign& design, DesignObjective objective);

}  // namespace foid
