#include "core/continuous_model.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/zero_order_hold.h"

namespace foid {
namespace {

TEST(Smoke, PaperModels) {
  for (double alpha : {1.0, 0.9, 1.1}) {
    const ContinuousModel model =
        ApproximateFractionalPlant(FractionalInertialPlant(1.0, 1.0, alpha), OraOptions{});
    const DiscreteOeModel oe = OeModelFromStateSpace(DiscretizeZeroOrderHold(model.state_space, 0.05));
    std::printf("alpha %g states %d nk %d b:", alpha, model.state_space.states(), oe.delay);
    for (double v : oe.b) std::printf(" %.6f", v);
    std::printf(" f:");
    for (double v : oe.f) std::printf(" %.6f", v);
    std::printf(" dc %.6f\n", oe.DcGain());
  }
}

}  // namespace
}  // namespace foid
