#pragma once

#include <memory>

#include "core/sdp/semidefinite_program.h"

namespace foid {

/// The DSDP 5.8 backend (dual-scaling interior point; Benson & Ye, "DSDP5: Software for
/// semidefinite programming", ACM TOMS 34(3), 2008).
///
/// DSDP solves SemidefiniteProgram's dual form exactly as stated: maximize bᵀy subject to
/// C − Σ_i y_i A_i ⪰ 0. Dense blocks go to one SDP cone, diagonal blocks to one LP cone
/// (s = c − Aᵀy ≥ 0). X is DSDP's primal reconstruction (DSDPComputeX). Iterations and the
/// wall time of setup + solve + X recovery are reported. Prints nothing. With
/// options.initial_point_scale ≠ 1 DSDP starts at y = 0, r0 = scale · (1 + ‖C‖_F).
///
/// Throws InvalidArgument unless options.gap_tolerance is finite and > 0 and
/// options.max_iterations > 0.
std::unique_ptr<SdpSolver> MakeDsdpSolver(const SdpSolverOptions& options = {});

}  // namespace foid
