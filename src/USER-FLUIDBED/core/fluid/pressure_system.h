// The pressure system of the fluid solver as seen by a linear solver: the interface every pressure-solve
// backend implements (plain C++, no LAMMPS headers).
//
// The matrix is symmetric positive definite with one row per owned cell of a rank's Block: a 7-point
// stencil on the uniform grid (the fluid solver assembles it, fluid_solver.cpp solve_pressure). A backend
// receives it row by row, factorises (or sets up) its preconditioner once per fluid step and solves it to a
// relative residual, warm-started from the previous pressure. The built-in backend is the deflated PCG of
// pressure_pcg.h (Eigen, no dependency); the LAMMPS adapter adds hypre's structured multigrid
// (src/USER-FLUIDBED/fluidbed_pressure_hypre.h) through FluidSolver::set_pressure_backend, so that the core
// stays free of MPI and of optional libraries.
#pragma once

#include "block.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace fluidbed::fluid {

struct PressureSolveResult {
  int iterations = 0;
  double residual = 0.0;  // final relative residual ||b - A x|| / ||b||
  bool converged = true;
};

class PressureSystemSolver {
 public:
  using Result = PressureSolveResult;
  virtual ~PressureSystemSolver() = default;

  // Owned row (index into the block's owned cells) of ext cell c: its own, or that of the owned cell it is
  // a periodic image of; -1 for a cell owned by another rank.
  virtual int row_of(std::size_t c) const = 0;
  // Assembly of the matrix, row by row in increasing order: the off-diagonal couplings of a row, then its
  // diagonal. A coupling of `row` to ext cell c (a face neighbour of the row's cell, not the cell itself)
  // adds -coef at (row, row_of(c)), or to the product with the value of c when another rank owns it.
  virtual void begin_assembly() = 0;
  virtual void add_coupling(int row, std::size_t c, double coef) = 0;
  virtual void set_diagonal(int row, double diag) = 0;
  // Factorise / set up the preconditioner of the assembled matrix (collective).
  virtual void factorize() = 0;
  // Solve A x = b to the relative residual tol in at most maxiter iterations, warm-started from x
  // (collective). b and x are fields on the block's ext box; their owned cells are read, those of x
  // written (x = 0 for b = 0). Throws std::runtime_error if the solution is not finite.
  virtual Result solve(const std::vector<double> &b, std::vector<double> &x, double tol, int maxiter) = 0;
  // what solves the system, for the log (e.g. "conjugate gradients (Eigen), incomplete Cholesky blocks")
  virtual std::string describe() const = 0;
};

// A backend for the block of a rank, made on the fluid solver's first step (and again after a new
// decomposition, since the fix makes a new FluidSolver then). Collective.
using PressureBackendFactory =
    std::function<std::shared_ptr<PressureSystemSolver>(const Block &, std::shared_ptr<HaloExchange>)>;

// Per ext cell of block b: the index of the owned cell it is or is a periodic image of (rows in the order
// of b.owned_cells()), -1 for a cell owned by another rank. The row_of() of every backend.
std::vector<int> owned_rows_of_ext_cells(const Block &b);

}  // namespace fluidbed::fluid
