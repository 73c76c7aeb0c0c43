#include "core/job/signal_jobs.h"

#include <cmath>

namespace foid {

SignalCost CostOfSignal(const RealizedSignal& signal, const DiscreteOeModel& model,
                        const std::vector<int>& free, double noise_variance,
                        const Eigen::MatrixXd& designed_fim,
                        const std::optional<ApplicationRequirement>& requirement,
                        const Eigen::MatrixXd& prior_information) {
  SignalCost cost;
  cost.fim = RealizedFisherInformation(model, free, noise_variance, signal.deviation, signal.lead_in);
  const long samples = static_cast<long>(signal.deviation.size() - signal.lead_in);
  cost.kept = CompareInformation(designed_fim, cost.fim, samples);
  if (requirement) {
    cost.application =
        CheckApplicationInformation(cost.fim, signal.sample_power, samples, *requirement,
                                                   prior_information);
  }
  return cost;
}

}  // namespace foid
