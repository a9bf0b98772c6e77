// Distributed deflated preconditioned conjugate gradients for the pressure system of the fluid solver
// (plain C++, no LAMMPS headers; the Eigen state is kept in pressure_pcg.cpp).
//
// The matrix is symmetric positive definite with one row per owned cell of a rank's Block; a row couples
// to cells of its own block (or their periodic images) and to ghost cells owned by other ranks. Per CG
// iteration: one narrow ghost exchange for the matrix-vector product and one reduction of two dot
// products; the preconditioner is block Jacobi across the ranks, each block the (incomplete) Cholesky
// factor or the diagonal of the rank's owned rows. The deflation (Nicolaides 1987; Frank & Vuik 2001
// "subdomain deflation"; A-DEF2 of Tang et al. 2009) uses piecewise-constant coarse vectors, one per slab
// of z-layers of each rank's block; fluid_solver.h describes why and how many.
#pragma once

#include "block.h"
#include "pressure_system.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace fluidbed::fluid {

// Preconditioner of the pressure CG, per rank's block of owned rows (block Jacobi across ranks):
//   Cholesky            exact sparse Cholesky factor (LDL^T, AMD ordering) of the block: on one rank the
//                       CG then converges in one iteration; memory grows faster than the cells (fill-in)
//   IncompleteCholesky  incomplete Cholesky factor (Eigen, natural ordering): O(cells) memory
//   Jacobi              the diagonal
//   Auto                Cholesky for thin blocks, whose two smaller cell counts multiply to at most
//                       kAutoCholeskyBand (2-D and column grids: the factor of such a banded matrix costs
//                       ~ cells x band^2), else IncompleteCholesky (3-D blocks: the fill-in of the exact
//                       factor makes it slower than IC from ~10^4 cells on)
enum class Preconditioner { Auto, Cholesky, IncompleteCholesky, Jacobi };
constexpr std::size_t kAutoCholeskyBand = 64;
constexpr int kMaxCoarse = 128;

// A thin box: its two smaller cell counts multiply to at most kAutoCholeskyBand (2-D grids and columns).
bool thin_cell_box(const CellBox &box);
// The preconditioner Auto stands for on a block owning the cells of box `owned` (others: themselves).
// (In LAMMPS, a build with hypre solves grids that are not thin with hypre's PFMG instead: the fix
// fluidbed/cfd adapter decides that on the whole grid, fluidbed_pressure_hypre.h.)
Preconditioner resolve_preconditioner(Preconditioner p, const CellBox &owned);

class PressurePcg : public PressureSystemSolver {
 public:
  // For the owned rows of block b with the (resolved) preconditioner kind and up to `deflation` coarse
  // vectors per rank (0: none; none either on one rank with the exact Cholesky preconditioner).
  // Collective: the ranks number their coarse vectors together.
  PressurePcg(const Block &b, std::shared_ptr<HaloExchange> halo, Preconditioner kind, int deflation);
  ~PressurePcg() override;
  PressurePcg(const PressurePcg &) = delete;
  PressurePcg &operator=(const PressurePcg &) = delete;

  // the PressureSystemSolver interface (pressure_system.h)
  int row_of(std::size_t c) const override;
  void begin_assembly() override;
  void add_coupling(int row, std::size_t c, double coef) override;
  void set_diagonal(int row, double diag) override;
  void factorize() override;
  Result solve(const std::vector<double> &b, std::vector<double> &x, double tol, int maxiter) override;
  std::string describe() const override;

 private:
  struct State;
  std::unique_ptr<State> st_;
};

}  // namespace fluidbed::fluid
