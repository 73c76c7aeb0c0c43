#include "core/model/fractional_plant.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "core/invalid_argument.h"

namespace foid {
namespace {

constexpr double kMaximumOrder = 50.0;

std::vector<FractionalTerm> ValidatedSide(const std::vector<FractionalTerm>& terms,
                                          const std::string& field) {
  Require(!terms.empty(), field, "must list at least one [coefficient, order] term");
  std::map<double, double> by_order;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    RequireFinite(terms[i].coefficient, at + ".coefficient");
    RequireFinite(terms[i].order, at + ".order");
    Require(terms[i].order >= 0.0, at + ".order",
            "must be >= 0 (got " + FormatValue(terms[i].order) + ")");
    Require(terms[i].order <= kMaximumOrder, at + ".order",
            "must be <= 50 (got " + FormatValue(terms[i].order) + ")");
    by_order[terms[i].order] += terms[i].coefficient;
  }
  std::vector<FractionalTerm> merged;
  for (const auto& [order, coefficient] : by_order) {
    if (coefficient != 0.0) merged.push_back({coefficient, order});
  }
  Require(!merged.empty(), field, "all coefficients are zero");
  return merged;
}

double HighestOrder(const std::vector<FractionalTerm>& terms) {
  double highest = 0.0;
  for (const FractionalTerm& term : terms) highest = std::max(highest, term.order);
  return highest;
}

}  // namespace

FractionalTransferFunction FractionalInertialPlant(double gain, double time_constant_s,
                                                    double fractional_order) {
  RequireFinite(gain, "plant.gain");
  Require(gain != 0.0, "plant.gain", "must be non-zero");
  RequireFinite(time_constant_s, "plant.time_constant");
  Require(time_constant_s > 0.0, "plant.time_constant",
          "must be > 0 seconds (got " + FormatValue(time_constant_s) + ")");
  RequireFinite(fractional_order, "plant.alpha");
  Require(fractional_order > 0.0, "plant.alpha",
          "must be > 0 (got " + FormatValue(fractional_order) + ")");
  Require(fractional_order <= kMaximumOrder, "plant.alpha",
          "must be <= 50 (got " + FormatValue(fractional_order) + ")");
  return {{{gain, 0.0}}, {{time_constant_s, fractional_order}, {1.0, 0.0}}};
}

FractionalTransferFunction ValidatedPlant(const FractionalTransferFunction& plant,
                                          const char* field) {
  const std::string prefix = field;
  FractionalTransferFunction out{ValidatedSide(plant.numerator, prefix + ".num"),
                                 ValidatedSide(plant.denominator, prefix + ".den")};
  const double highest_numerator = HighestOrder(out.numerator);
  const double highest_denominator = HighestOrder(out.denominator);
  Require(highest_numerator <= highest_denominator, prefix + ".num",
          "improper transfer function: highest numerator order " +
              FormatValue(highest_numerator) + " exceeds highest denominator order " +
              FormatValue(highest_denominator));
  return out;
}

std::complex<double> FractionalFrequencyResponse(const FractionalTransferFunction& plant,
                                                 double frequency_rad_s) {
  const std::complex<double> s(0.0, frequency_rad_s);
  auto side = [&](const std::vector<FractionalTerm>& terms) {
    std::complex<double> sum = 0.0;
    for (const FractionalTerm& term : terms) {
      sum += term.coefficient * (term.order == 0.0 ? 1.0 : std::pow(s, term.order));
    }
    return sum;
  };
  return side(plant.numerator) / side(plant.denominator);
}

}  // namespace foid
