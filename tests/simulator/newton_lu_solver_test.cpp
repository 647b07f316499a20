// The flight model's Newton solver through SUNDIALS' own linear-solver interface, as CVODE calls
// it.
#include "newton_lu_solver.hpp"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace atc::simulator::detail {
namespace {

constexpr auto kN = static_cast<std::size_t>(kNewtonSize);
using Rows = std::array<std::array<double, kN>, kN>;

class NewtonLuSolver : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &context_), 0);
    matrix_ = SUNDenseMatrix(kNewtonSize, kNewtonSize, context_);
    x_ = N_VNew_Serial(kNewtonSize, context_);
    b_ = N_VNew_Serial(kNewtonSize, context_);
    solver_ = make_newton_lu_solver(context_);
    ASSERT_NE(solver_, nullptr);
    ASSERT_EQ(SUNLinSolInitialize(solver_), SUNLS_SUCCESS);
  }
  void TearDown() override {
    SUNLinSolFree(solver_);
    N_VDestroy(b_);
    N_VDestroy(x_);
    SUNMatDestroy(matrix_);
    SUNContext_Free(&context_);
  }

  void set_matrix(const Rows& rows) {
    for (std::size_t i = 0; i < kN; ++i) {
      for (std::size_t j = 0; j < kN; ++j) {
        SM_ELEMENT_D(matrix_, static_cast<sunindextype>(i), static_cast<sunindextype>(j)) =
            rows[i][j];
      }
    }
  }

  // Factors rows, solves rows * x = b with b = rows * wanted and returns x.
  std::array<double, kN> solved(const Rows& rows, const std::array<double, kN>& wanted) {
    set_matrix(rows);
    double* b = N_VGetArrayPointer(b_);
    for (std::size_t i = 0; i < kN; ++i) {
      b[i] = 0.0;
      for (std::size_t j = 0; j < kN; ++j) b[i] += rows[i][j] * wanted[j];
    }
    EXPECT_EQ(SUNLinSolSetup(solver_, matrix_), SUNLS_SUCCESS);
    EXPECT_EQ(SUNLinSolSolve(solver_, matrix_, x_, b_, 0.0), SUNLS_SUCCESS);
    const double* x = N_VGetArrayPointer(x_);
    std::array<double, kN> out{};
    for (std::size_t i = 0; i < kN; ++i) out[i] = x[i];
    return out;
  }

  // Largest |rows * x - b| against |rows| |x| (infinity norms): what a backward-stable solve
  // keeps near the round-off whatever the matrix's condition.
  double relative_residual(const Rows& rows, const std::array<double, kN>& x) const {
    const double* b = N_VGetArrayPointer(b_);
    double residual = 0.0, rows_norm = 0.0, x_norm = 0.0;
    for (std::size_t i = 0; i < kN; ++i) {
      double r = -b[i], row_sum = 0.0;
      for (std::size_t j = 0; j < kN; ++j) {
        r += rows[i][j] * x[j];
        row_sum += std::abs(rows[i][j]);
      }
      residual = std::max(residual, std::abs(r));
      rows_norm = std::max(rows_norm, row_sum);
      x_norm = std::max(x_norm, std::abs(x[i]));
    }
    return residual / (rows_norm * x_norm);
  }

  SUNContext context_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  N_Vector x_ = nullptr;
  N_Vector b_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
};

TEST_F(NewtonLuSolver, IsADirectSolverOfItsOwn) {
  EXPECT_EQ(SUNLinSolGetType(solver_), SUNLINEARSOLVER_DIRECT);
  EXPECT_EQ(SUNLinSolGetID(solver_), SUNLINEARSOLVER_CUSTOM);
}

TEST_F(NewtonLuSolver, SolvesANewtonMatrixOfTheFlightModelsShape) {
  // I - gamma J with gamma = 2 s and a coupled Jacobian like the model's: position driven by
  // heading, heading by cross-track position, speed and altitude loops of 20 s and 10 s.
  const Rows rows{{{1.0, 0.0, 0.0, -2e-8, 4e-5, 0.0},
                   {0.0, 1.0, 0.0, -3e-8, -6e-5, 0.0},
                   {0.0, 0.0, 1.2, 0.0, 0.0, 0.0},
                   {0.0, 0.0, 3e-4, 1.1, 0.0, -1e-6},
                   {-9e3, 4e3, 0.0, 1e-3, 1.4, 0.0},
                   {0.0, 0.0, 2e-5, -4e-4, 0.0, 1.0}}};
  // Scaled as the model's are (radians of latitude beside metres and m/s): condition 5e7, so the
  // residual is the measure, not the distance to the wanted solution.
  const std::array<double, kN> x = solved(rows, {1e-6, -2e-6, 3.5, -0.25, 0.01, -2.0});
  EXPECT_LT(relative_residual(rows, x), 1e-15);
}

TEST_F(NewtonLuSolver, PivotsWhereTheLeadingElementIsZero) {
  const Rows rows{{{0.0, 2.0, 0.0, 0.0, 0.0, 1.0},
                   {3.0, 0.0, 1.0, 0.0, 0.0, 0.0},
                   {0.0, 1.0, 0.0, 4.0, 0.0, 0.0},
                   {1.0, 0.0, 0.0, 0.0, 5.0, 0.0},
                   {0.0, 0.0, 2.0, 1.0, 0.0, 0.0},
                   {0.0, 0.0, 0.0, 0.0, 1.0, 6.0}}};
  const std::array<double, kN> wanted{1.0, -2.0, 3.0, -4.0, 5.0, -6.0};
  const std::array<double, kN> x = solved(rows, wanted);
  EXPECT_LT(relative_residual(rows, x), 1e-15);
  // Condition 3.8: the solution itself to the round-off.
  for (std::size_t i = 0; i < kN; ++i) EXPECT_NEAR(x[i], wanted[i], 1e-14) << "x[" << i << "]";
}

TEST_F(NewtonLuSolver, AZeroPivotIsAFailureCvodeRecoversFrom) {
  Rows rows{};
  for (std::size_t i = 0; i < kN; ++i) rows[i][i] = 1.0;
  rows[3][3] = 0.0;  // a column of zeros: singular, the pivot is exactly zero
  set_matrix(rows);
  EXPECT_EQ(SUNLinSolSetup(solver_, matrix_), SUNLS_LUFACT_FAIL);
  EXPECT_GT(SUNLS_LUFACT_FAIL, 0) << "a positive flag is a recoverable failure to CVODE";
}

TEST_F(NewtonLuSolver, ANonFiniteJacobianIsAFailureCvodeRecoversFrom) {
  Rows rows{};
  for (std::size_t i = 0; i < kN; ++i) rows[i][i] = 1.0;
  rows[4][1] = std::numeric_limits<double>::quiet_NaN();
  set_matrix(rows);
  EXPECT_EQ(SUNLinSolSetup(solver_, matrix_), SUNLS_LUFACT_FAIL);
}

TEST_F(NewtonLuSolver, RefusesAMatrixOfAnotherSize) {
  SUNMatrix small = SUNDenseMatrix(kNewtonSize - 1, kNewtonSize - 1, context_);
  EXPECT_EQ(SUNLinSolSetup(solver_, small), SUNLS_ILL_INPUT);
  SUNMatDestroy(small);
}

}  // namespace
}  // namespace atc::simulator::detail
