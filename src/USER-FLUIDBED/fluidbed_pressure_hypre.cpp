/* ----------------------------------------------------------------------
   USER-FLUIDBED: hypre Struct PCG + PFMG/SMG backend of the pressure solve (fluidbed_pressure_hypre.h).
------------------------------------------------------------------------- */

#include "fluidbed_pressure_hypre.h"

#include <stdexcept>

#if FLUIDBED_HAVE_HYPRE
#include <HYPRE_config.h>
#include <HYPRE_struct_ls.h>
#include <HYPRE_utilities.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>
#endif

using namespace LAMMPS_NS;
namespace fl = fluidbed::fluid;

#if !FLUIDBED_HAVE_HYPRE

bool LAMMPS_NS::fluidbed_hypre_available() { return false; }
std::string LAMMPS_NS::fluidbed_hypre_version() { return ""; }
std::shared_ptr<fl::PressureSystemSolver> LAMMPS_NS::fluidbed_hypre_make(const fl::Block &, MPI_Comm,
                                                                         const FluidbedHypreOptions &)
{
  throw std::runtime_error("this build has no hypre (install libhypre-dev and rebuild)");
}

#else

bool LAMMPS_NS::fluidbed_hypre_available() { return true; }
std::string LAMMPS_NS::fluidbed_hypre_version() { return HYPRE_RELEASE_VERSION; }

namespace {

// stencil entry 0 is the cell itself, 1 + 2 d + (s > 0) the neighbour at offset s along d
constexpr int kEntries = 7;
const int kOffsets[kEntries][3] = {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};

void check(HYPRE_Int err, const char *what)
{
  if (err) {
    char msg[256] = {0};
    HYPRE_DescribeError(err, msg);
    HYPRE_ClearAllErrors();
    throw std::runtime_error(std::string("hypre ") + what + " failed: " + msg);
  }
}

class HyprePressure final : public fl::PressureSystemSolver {
 public:
  HyprePressure(const fl::Block &b, MPI_Comm comm, const FluidbedHypreOptions &opt) :
      blk_(b), comm_(comm), opt_(opt), owned_(b.owned_cells()), rows_(fl::owned_rows_of_ext_cells(b))
  {
    static bool initialised = false;
    if (!initialised) {
      HYPRE_Init();  // (hypre >= 2.20; once per process, never finalised: LAMMPS may run several fixes)
      initialised = true;
    }
    const fl::CellBox &own = b.owned();
    const fl::Grid &g = b.grid();
    for (int d = 0; d < 3; d++) {
      lower_[d] = own.lo[d];
      upper_[d] = own.hi[d] - 1;
      extent_[d] = own.hi[d] - own.lo[d];
    }
    // box-linear (x fastest) position of every owned row, as hypre's box values are ordered
    box_index_.resize(owned_.size());
    for (std::size_t m = 0; m < owned_.size(); m++) {
      int ijk[3];
      b.coords(owned_[m], ijk);
      box_index_[m] = std::size_t(ijk[0] - own.lo[0]) +
                      std::size_t(extent_[0]) * (std::size_t(ijk[1] - own.lo[1]) +
                                                 std::size_t(extent_[1]) * std::size_t(ijk[2] - own.lo[2]));
    }
    check(HYPRE_StructGridCreate(comm_, 3, &grid_), "StructGridCreate");
    if (!owned_.empty()) check(HYPRE_StructGridSetExtents(grid_, lower_, upper_), "StructGridSetExtents");
    HYPRE_Int periodic[3] = {0, 0, 0};
    for (int d = 0; d < 3; d++)
      if (g.periodic[d] && g.n[d] > 1) periodic[d] = g.n[d];  // (n = 1: the solver couples nothing along d)
    check(HYPRE_StructGridSetPeriodic(grid_, periodic), "StructGridSetPeriodic");
    // PFMG relaxation, auto: red/black Gauss-Seidel converges ~1.4x faster per solve on walled grids, but
    // its two-colouring breaks on the coarse levels of a periodic direction (a periodic level of 1 or an
    // odd number of cells: the CG then stalls), so periodic grids take weighted Jacobi
    if (opt_.relax == 0) opt_.relax = (periodic[0] || periodic[1] || periodic[2]) ? 1 : 2;
    check(HYPRE_StructGridAssemble(grid_), "StructGridAssemble");
    check(HYPRE_StructStencilCreate(3, kEntries, &stencil_), "StructStencilCreate");
    for (int e = 0; e < kEntries; e++) {
      HYPRE_Int off[3] = {kOffsets[e][0], kOffsets[e][1], kOffsets[e][2]};
      check(HYPRE_StructStencilSetElement(stencil_, e, off), "StructStencilSetElement");
    }
    check(HYPRE_StructMatrixCreate(comm_, grid_, stencil_, &A_), "StructMatrixCreate");
    check(HYPRE_StructMatrixInitialize(A_), "StructMatrixInitialize");
    check(HYPRE_StructVectorCreate(comm_, grid_, &bv_), "StructVectorCreate");
    check(HYPRE_StructVectorInitialize(bv_), "StructVectorInitialize");
    check(HYPRE_StructVectorCreate(comm_, grid_, &xv_), "StructVectorCreate");
    check(HYPRE_StructVectorInitialize(xv_), "StructVectorInitialize");
    values_.assign(owned_.size() * kEntries, 0.0);
    work_.assign(owned_.size(), 0.0);
  }

  ~HyprePressure() override
  {
    destroy_solver();
    HYPRE_StructVectorDestroy(xv_);
    HYPRE_StructVectorDestroy(bv_);
    HYPRE_StructMatrixDestroy(A_);
    HYPRE_StructStencilDestroy(stencil_);
    HYPRE_StructGridDestroy(grid_);
  }

  int row_of(std::size_t c) const override { return rows_[c]; }

  void begin_assembly() override { std::fill(values_.begin(), values_.end(), 0.0); }

  void add_coupling(int row, std::size_t c, double coef) override
  {
    int a[3], nb[3];
    blk_.coords(owned_[row], a);
    blk_.coords(c, nb);
    int entry = -1;
    for (int d = 0; d < 3; d++) {
      const int off = nb[d] - a[d];
      if (off == 0) continue;
      if ((off != 1 && off != -1) || entry >= 0)
        throw std::runtime_error("hypre pressure backend: a coupling that is not a face neighbour");
      entry = 1 + 2 * d + (off > 0);
    }
    if (entry < 0) throw std::runtime_error("hypre pressure backend: a coupling of a cell to itself");
    values_[box_index_[row] * kEntries + entry] -= coef;
  }

  void set_diagonal(int row, double diag) override { values_[box_index_[row] * kEntries] = diag; }

  void factorize() override
  {
    if (!owned_.empty()) {
      HYPRE_Int entries[kEntries];
      for (int e = 0; e < kEntries; e++) entries[e] = e;
      check(HYPRE_StructMatrixSetBoxValues(A_, lower_, upper_, kEntries, entries, values_.data()),
            "StructMatrixSetBoxValues");
    }
    check(HYPRE_StructMatrixAssemble(A_), "StructMatrixAssemble");
    // the multigrid hierarchy of the new matrix is built in solve(): hypre's setup takes b and x
  }

  Result solve(const std::vector<double> &bfield, std::vector<double> &p, double tol, int maxiter) override
  {
    Result result;
    const std::size_t n = owned_.size();
    double bb = 0.0;
    for (std::size_t m = 0; m < n; m++) bb += bfield[owned_[m]] * bfield[owned_[m]];
    MPI_Allreduce(MPI_IN_PLACE, &bb, 1, MPI_DOUBLE, MPI_SUM, comm_);
    if (bb == 0.0) {
      for (std::size_t m = 0; m < n; m++) p[owned_[m]] = 0.0;
      return result;
    }
    set_vector(bv_, bfield);
    set_vector(xv_, p);
    // one solve per assembled matrix (FluidSolver::solve_pressure): a fresh solver and hierarchy each time
    destroy_solver();
    make_solver(tol, maxiter);
    check(HYPRE_StructPCGSetup(solver_, A_, bv_, xv_), "StructPCGSetup");
    const HYPRE_Int err = HYPRE_StructPCGSolve(solver_, A_, bv_, xv_);
    // a solve that stops at maxiter raises HYPRE_ERROR_CONV: reported through `converged`, not thrown
    if (err && !(err & HYPRE_ERROR_CONV)) check(err, "StructPCGSolve");
    if (err) HYPRE_ClearAllErrors();
    HYPRE_Int its = 0;
    HYPRE_Real rel = 0.0;
    HYPRE_StructPCGGetNumIterations(solver_, &its);
    HYPRE_StructPCGGetFinalRelativeResidualNorm(solver_, &rel);
    if (n) {
      check(HYPRE_StructVectorGetBoxValues(xv_, lower_, upper_, work_.data()), "StructVectorGetBoxValues");
    }
    double bad = 0.0;
    for (std::size_t m = 0; m < n; m++) {
      const double v = work_[box_index_[m]];
      if (!std::isfinite(v)) bad = 1.0;
      p[owned_[m]] = v;
    }
    MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_DOUBLE, MPI_MAX, comm_);
    if (bad > 0.0 || !std::isfinite(rel))
      throw std::runtime_error("pressure solve diverged (NaN/Inf in the solution)");
    result.iterations = int(its);
    result.residual = double(rel);
    result.converged = rel <= tol;
    return result;
  }

  std::string describe() const override
  {
    std::string s = "conjugate gradients (hypre " + fluidbed_hypre_version() + " Struct), ";
    if (opt_.cycle == FluidbedHypreCycle::SMG) return s + "one SMG V-cycle per iteration";
    return s + "one PFMG V-cycle per iteration (" +
           (opt_.relax == 1 ? std::string("weighted Jacobi") : std::string("red/black Gauss-Seidel")) +
           " relaxation)";
  }

 private:
  const fl::Block blk_;  // (a copy: the block of the FluidSolver that owns this backend)
  MPI_Comm comm_;
  FluidbedHypreOptions opt_;
  std::vector<std::size_t> owned_;
  std::vector<int> rows_;
  std::vector<std::size_t> box_index_;
  HYPRE_Int lower_[3] = {0, 0, 0}, upper_[3] = {0, 0, 0};
  int extent_[3] = {0, 0, 0};
  HYPRE_StructGrid grid_ = nullptr;
  HYPRE_StructStencil stencil_ = nullptr;
  HYPRE_StructMatrix A_ = nullptr;
  HYPRE_StructVector bv_ = nullptr, xv_ = nullptr;
  HYPRE_StructSolver solver_ = nullptr, precond_ = nullptr;
  std::vector<double> values_, work_;

  void set_vector(HYPRE_StructVector v, const std::vector<double> &field)
  {
    if (!owned_.empty()) {
      for (std::size_t m = 0; m < owned_.size(); m++) work_[box_index_[m]] = field[owned_[m]];
      check(HYPRE_StructVectorSetBoxValues(v, lower_, upper_, work_.data()), "StructVectorSetBoxValues");
    }
    check(HYPRE_StructVectorAssemble(v), "StructVectorAssemble");
  }

  void make_solver(double tol, int maxiter)
  {
    check(HYPRE_StructPCGCreate(comm_, &solver_), "StructPCGCreate");
    HYPRE_StructPCGSetTol(solver_, tol);
    HYPRE_StructPCGSetAbsoluteTol(solver_, 0.0);
    HYPRE_StructPCGSetMaxIter(solver_, maxiter);
    HYPRE_StructPCGSetTwoNorm(solver_, 1);  // ||b - A x||_2 / ||b||_2 < tol, as the built-in CG
    HYPRE_StructPCGSetRelChange(solver_, 0);
    HYPRE_StructPCGSetLogging(solver_, 1);  // (keeps the final residual norm)
    HYPRE_StructPCGSetPrintLevel(solver_, 0);
    if (opt_.cycle == FluidbedHypreCycle::SMG) {
      check(HYPRE_StructSMGCreate(comm_, &precond_), "StructSMGCreate");
      HYPRE_StructSMGSetMemoryUse(precond_, 0);
      HYPRE_StructSMGSetMaxIter(precond_, 1);
      HYPRE_StructSMGSetTol(precond_, 0.0);
      HYPRE_StructSMGSetZeroGuess(precond_);
      HYPRE_StructSMGSetNumPreRelax(precond_, opt_.pre);
      HYPRE_StructSMGSetNumPostRelax(precond_, opt_.post);
      HYPRE_StructPCGSetPrecond(solver_, HYPRE_StructSMGSolve, HYPRE_StructSMGSetup, precond_);
    } else {
      check(HYPRE_StructPFMGCreate(comm_, &precond_), "StructPFMGCreate");
      HYPRE_StructPFMGSetMaxIter(precond_, 1);
      HYPRE_StructPFMGSetTol(precond_, 0.0);
      HYPRE_StructPFMGSetZeroGuess(precond_);
      HYPRE_StructPFMGSetRAPType(precond_, 0);  // Galerkin coarse operators: porosity and drag jumps  // Galerkin coarse operators: porosity and drag jumps
      HYPRE_StructPFMGSetRelaxType(precond_, opt_.relax);
      HYPRE_StructPFMGSetNumPreRelax(precond_, opt_.pre);
      HYPRE_StructPFMGSetNumPostRelax(precond_, opt_.post);
      HYPRE_StructPFMGSetSkipRelax(precond_, 0);
      HYPRE_StructPCGSetPrecond(solver_, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, precond_);
    }
  }

  void destroy_solver()
  {
    if (solver_) HYPRE_StructPCGDestroy(solver_);
    if (precond_) {
      if (opt_.cycle == FluidbedHypreCycle::SMG) HYPRE_StructSMGDestroy(precond_);
      else HYPRE_StructPFMGDestroy(precond_);
    }
    solver_ = precond_ = nullptr;
  }
};

}    // namespace

std::shared_ptr<fl::PressureSystemSolver> LAMMPS_NS::fluidbed_hypre_make(const fl::Block &b, MPI_Comm comm,
                                                                         const FluidbedHypreOptions &opt)
{
  return std::make_shared<HyprePressure>(b, comm, opt);
}

#endif
