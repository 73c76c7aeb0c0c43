#pragma once

// What a realized signal costs and carries, as a result reports it: the information of the N
// samples played (not of the spectrum's expectation), how much of the designed information it
// keeps, and the application check redone with it.

#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "core/design/input_design.h"
#include "core/design/realized_information.h"
#include "core/model/discrete_oe_model.h"
#include "core/simulation/signal_family.h"

namespace foid {

struct SignalCost {
  Eigen::MatrixXd fim;  ///< RealizedFisherInformation of the signal's deviation, per sample.
  InformationKept kept;  ///< Against the design's M(c).
  std::optional<ApplicationCheck> application;  ///< With the realized M, when a requirement is set.
};

/// The cost of `signal` for the OE model (θ0, `free`, λ0) over its N samples, compared with
/// the designed per-sample information `designed_fim`; the application is checked on the
/// signal's information plus `prior_information` (total, empty: none).
SignalCost CostOfSignal(const RealizedSignal& signal, const DiscreteOeModel& model,
                        const std::vector<int>& free, double noise_variance,
                        const Eigen::MatrixXd& designed_fim,
                        const std::optional<ApplicationRequirement>& requirement,
                        const Eigen::MatrixXd& prior_information = {});

}  // namespace foid
