// CVODE's linear solver for the flight model's Newton systems: a fixed-size LU.
#include "newton_lu_solver.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
#include <new>

namespace atc::simulator::detail {
namespace {

using Matrix = Eigen::Matrix<double, kNewtonSize, kNewtonSize>;
using Vector = Eigen::Matrix<double, kNewtonSize, 1>;

struct Factors {
  Eigen::PartialPivLU<Matrix> lu;
};

Factors& factors_of(SUNLinearSolver solver) { return *static_cast<Factors*>(solver->content); }

SUNLinearSolver_Type type(SUNLinearSolver /*solver*/) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID id(SUNLinearSolver /*solver*/) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver /*solver*/) { return SUNLS_SUCCESS; }

int setup(SUNLinearSolver solver, SUNMatrix newton) {
  if (SUNMatGetID(newton) != SUNMATRIX_DENSE || SUNDenseMatrix_Rows(newton) != kNewtonSize ||
      SUNDenseMatrix_Columns(newton) != kNewtonSize) {
    return SUNLS_ILL_INPUT;
  }
  // SUNDenseMatrix stores by columns, as Eigen does by default.
  Eigen::PartialPivLU<Matrix>& lu = factors_of(solver).lu;
  lu.compute(Eigen::Map<const Matrix>(SUNDenseMatrix_Data(newton)));
  const bool usable = lu.matrixLU().allFinite() && (lu.matrixLU().diagonal().array() != 0.0).all();
  return usable ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
}

int solve(SUNLinearSolver solver, SUNMatrix /*newton*/, N_Vector x, N_Vector b,
          sunrealtype /*tolerance*/) {
  Eigen::Map<Vector>(N_VGetArrayPointer(x)) =
      factors_of(solver).lu.solve(Eigen::Map<const Vector>(N_VGetArrayPointer(b)));
  return SUNLS_SUCCESS;
}

int free_solver(SUNLinearSolver solver) {
  if (solver == nullptr) return SUNLS_SUCCESS;
  delete static_cast<Factors*>(solver->content);
  solver->content = nullptr;
  SUNLinSolFreeEmpty(solver);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver make_newton_lu_solver(SUNContext context) {
  SUNLinearSolver solver = SUNLinSolNewEmpty(context);
  if (solver == nullptr) return nullptr;
  solver->content = new (std::nothrow) Factors;
  if (solver->content == nullptr) {
    SUNLinSolFreeEmpty(solver);
    return nullptr;
  }
  solver->ops->gettype = type;
  solver->ops->getid = id;
  solver->ops->initialize = initialize;
  solver->ops->setup = setup;
  solver->ops->solve = solve;
  solver->ops->free = free_solver;
  return solver;
}

}  // namespace atc::simulator::detail
