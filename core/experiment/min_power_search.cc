#include "core/experiment/min_power_search.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <boost/math/distributions/normal.hpp>

#include "core/invalid_argument.h"

namespace foid {
namespace {

// The searched grid: its levels, evaluated once each (a bisection may come back to one).
class PowerLevels {
 public:
  PowerLevels(const MonteCarloSetup& setup, int runs, const MinPowerSearchOptions& options,
              const std::function<void(const MinPowerStep&)>& on_step, MinPowerSearchResult& result)
      : setup_(setup), runs_(runs), options_(options), on_step_(on_step), result_(result) {}

  bool Exhausted() const { return static_cast<int>(result_.steps.size()) >= options_.max_steps; }

  // Whether the share at grid index k reaches p (evaluating it if new).
  bool Reaches(int k) { return result_.steps[Evaluate(k)].inside_fraction >= options_.probability; }

  int Evaluate(int k) {
    if (const auto it = index_.find(k); it != index_.end()) return it->second;
    MinPowerStep step;
    step.grid_index = k;
    step.scale = std::pow(1.0 + options_.relative_tolerance, k);
    step.power = step.scale * result_.asymptotic_power;
    MonteCarloSetup scaled = setup_;
    for (double& c : scaled.spectrum) c *= step.scale;
    for (const MonteCarloRun& run : RunMonteCarloTrials(scaled, 0, runs_)) {
      if (!run.simulation_succeeded) ++step.failed_runs;
      else if (run.inside_application) ++step.inside;
    }
    step.inside_fraction = static_cast<double>(step.inside) / runs_;
    result_.steps.push_back(step);
    if (on_step_) on_step_(step);
    return index_[k] = static_cast<int>(result_.steps.size()) - 1;
  }

 private:
  const MonteCarloSetup& setup_;
  int runs_;
  const MinPowerSearchOptions& options_;
  const std::function<void(const MinPowerStep&)>& on_step_;
  MinPowerSearchResult& result_;
  std::map<int, int> index_;  // grid index → position in result_.steps
};

void RequireSearchable(const MonteCarloSetup& setup, int runs, const MinPowerSearchOptions& options) {
  Require(options.probability > 0.0 && options.probability < 1.0, "experiment.probability",
          "must be in (0, 1) (got " + FormatValue(options.probability) + ")");
  Require(options.relative_tolerance > 0.0 && options.relative_tolerance <= 1.0,
          "experiment.relative_tolerance",
          "must be in (0, 1] (got " + FormatValue(options.relative_tolerance) + ")");
  Require(options.max_steps >= 2, "experiment.max_steps",
          "must be ≥ 2 (got " + std::to_string(options.max_steps) + ")");
  Require(runs >= 1, "experiment.runs", "must be ≥ 1 (got " + std::to_string(runs) + ")");
  Require(setup.application_hessian.has_value() && setup.gamma > 0.0, "design.application",
          "the minimum-power search needs an application set (V''app and γ > 0)");
  Require(!setup.spectrum.empty() && setup.spectrum.front() > 0.0, "design",
          "the spectrum to scale must have power c_0 > 0");
}

}  // namespace

ShareInterval WilsonInterval(int successes, int trials, double level) {
  Require(trials >= 1 && successes >= 0 && successes <= trials, "trials",
          "need 0 ≤ successes ≤ trials and trials ≥ 1");
  Require(level > 0.0 && level < 1.0, "level", "must be in (0, 1)");
  const double z = boost::math::quantile(boost::math::normal(), (1.0 + level) / 2.0);
  const double n = trials;
  const double x = successes;
  const double centre = (x + z * z / 2.0) / (n + z * z);
  const double half = z * std::sqrt(x * (n - x) / n + z * z / 4.0) / (n + z * z);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

MinPowerSearchResult SearchMinimumPower(const MonteCarloSetup& setup, int runs,
                                        const MinPowerSearchOptions& options,
                                        const std::function<void(const MinPowerStep&)>& on_step) {
  RequireSearchable(setup, runs, options);
  MinPowerSearchResult result;
  result.asymptotic_power = setup.spectrum.front();
  PowerLevels levels(setup, runs, options, on_step, result);
  // About a factor 2 per bracketing step, on the grid so the bisection lands on its points.
  const int stride = std::max(
      1, static_cast<int>(std::lround(std::log(2.0) / std::log1p(options.relative_tolerance))));

  // Bracket: low < high with the share below p at low and at least p at high.
  int low = 0;
  int high = 0;
  const bool reaches_at_one = levels.Reaches(0);
  int probe = 0;
  while (true) {
    if (levels.Exhausted()) {
      result.message = std::string("the share of estimates inside the application set ") +
                       (reaches_at_one ? "still reached" : "had not reached") + " " +
                       FormatValue(options.probability) + " at " +
                       FormatValue(result.steps.back().power) + " after " +
                       std::to_string(result.steps.size()) + " power levels (experiment.max_steps)";
      return result;
    }
    probe += reaches_at_one ? -stride : stride;
    const bool reaches = levels.Reaches(probe);
    if (reaches_at_one && !reaches) {
      low = probe;
      high = probe + stride;
      break;
    }
    if (!reaches_at_one && reaches) {
      low = probe - stride;
      high = probe;
      break;
    }
  }
  // Bisect on grid indices; a share that is not monotone only moves the bracket.
  while (high - low > 1) {
    if (levels.Exhausted()) {
      result.message = "the bisection needed more than experiment.max_steps = " +
                       std::to_string(options.max_steps) + " power levels";
      return result;
    }
    const int middle = low + (high - low) / 2;
    (levels.Reaches(middle) ? high : low) = middle;
  }
  result.found = true;
  result.answer_step = levels.Evaluate(high);
  result.below_step = levels.Evaluate(low);
  const MinPowerStep& answer = result.steps[result.answer_step];
  result.scale = answer.scale;
  result.monte_carlo_power = answer.power;
  result.ratio = answer.scale;
  result.interval = WilsonInterval(answer.inside, runs, 0.95);
  return result;
}

}  // namespace foid
