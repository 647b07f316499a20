// CVODE's linear solver for the flight model's Newton systems: a fixed-size LU.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace atc::simulator::detail {

/// The number of states the solver is built for (the flight model's state vector).
inline constexpr int kNewtonSize = 6;

/// A direct SUNLinearSolver for CVODE's Newton matrix M = I - gamma J, a SUNDenseMatrix of
/// kNewtonSize x kNewtonSize: an LU with partial pivoting of fixed size (Eigen), factored in
/// setup and reused by each solve. Replaces SUNDIALS' general dense solver, whose loops of run-
/// time size cost almost six times as many instructions per solve at this size (callgrind). Setup
/// returns SUNLS_LUFACT_FAIL (recoverable: CVODE retries with a smaller step) when a pivot is zero
/// or the factors are not finite, SUNLS_ILL_INPUT for a matrix of another size. Free with
/// SUNLinSolFree. Returns nullptr when SUNDIALS cannot allocate.
SUNLinearSolver make_newton_lu_solver(SUNContext context);

}  // namespace atc::simulator::detail
