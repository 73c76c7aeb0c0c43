#pragma once

#include <Eigen/Dense>

#include "core/design/fisher_information.h"

namespace foid {

/// One scenario of a robust design (docs/reproduction.md, "robust design over α"): another model
/// the designed spectrum must serve, given by its own FIM basis (the same FIR length m as the
/// nominal's; its free parameters may differ in number) and its own application Hessian. The design
/// imposes N M_i(c) ⪰ κ_i V''_i for every scenario besides the nominal requirement, with the
/// nominal's γ and confidence (κ_i = γ χ²_conf(n_i)/2): each M_i is affine in the shared c, so the
/// problem stays one SDP. Each scenario's block is whitened by its own M_0^i (design_program.cc),
/// as the nominal block is by M_0.
struct ScenarioRequirement {
  FisherInformationBasis basis;
  Eigen::MatrixXd hessian;  ///< V''_i over basis.free (symmetric PSD).
};

}  // namespace foid
