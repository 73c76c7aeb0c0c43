#pragma once

#include <memory>

#include "core/sdp/semidefinite_program.h"

namespace foid {

/// The CSDP 6.2 backend (primal-dual predictor-corrector interior point; Borchers, "CSDP,
/// a C library for semidefinite programming", Optimization Methods and Software 11, 1999).
///
/// CSDP's own form is: maximize tr(C'X) s.t. tr(A_i X) = a_i, X ⪰ 0, with dual
/// minimize aᵀy' s.t. Σ_i y'_i A_i − C' = Z ⪰ 0. With C' = −C and a = b its primal is ours
/// (objective negated); substituting y = −y' turns its dual into ours with Z = S. So X is
/// CSDP's X and y = −y'.
///
/// The backend calls CSDP's sdp() directly with its documented default parameters
/// (objtol = options.gap_tolerance, maxiter = options.max_iterations) and printlevel 0:
/// unlike easy_sdp() it never reads param.csdp from the working directory and prints
/// nothing. sdp() does not return its iteration count; foid counts its calls of CSDP's
/// per-iteration hook user_exit() (defined in this backend), so SdpSolution::iterations is
/// CSDP's own count. options.initial_point_scale multiplies initsoln's X0 and Z0.
/// On kPrimalInfeasible, y is CSDP's Farkas certificate (bᵀy = 1, −Σ y_i A_i ⪰ 0).
/// Unless options.reduce_block_coupling is off, CSDP is given the equivalent program of
/// ReduceBlockCoupling (coupling_reduction.h) when CSDP's own Schur cost model puts it at most
/// 3/4 of the given one's; y is mapped back, so the point reported is the given program's.
///
/// Throws InvalidArgument unless options.gap_tolerance is finite and > 0 and
/// options.max_iterations > 0.
std::unique_ptr<SdpSolver> MakeCsdpSolver(const SdpSolverOptions& options = {});

}  // namespace foid
