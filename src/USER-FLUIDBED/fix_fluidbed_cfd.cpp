/* ----------------------------------------------------------------------
   USER-FLUIDBED: fix fluidbed/cfd (see doc/fix_fluidbed_cfd.rst)

   The coupled, locally averaged fluid grid: a thin LAMMPS adapter over core/fluid. Per coupling step
   (every N DEM steps, driven by fix fluidbed/drag's post_force):
     1. particles deposit volume and per-species volume / diameter sums onto the grid (void-fraction mapping);
     2. the drag fix evaluates each particle's momentum-exchange coefficient K_i in its local fluid;
     3. K_i and K_i v_i are deposited with the same weights, and the fluid advances one step with the drag
        implicit (core/fluid/fluid_solver.h);
     4. the drag fix interpolates the new fields back to the particles with the same weights.
   Parallel design (core/fluid/block.h): the grid is decomposed like the particles. Each rank owns the
   cells whose centres lie in its subdomain and stores its fields on them plus a halo of ghost cells wide
   enough for the particle mapping (the largest particle, the kernel, the neighbor skin). Owned atoms
   deposit into owned and ghost cells; a reverse halo exchange adds the ghost contributions to their
   owners, a forward exchange returns the totals, so every atom interpolates from its own rank's cells.
   The fluid step runs on the owned cells with ghost exchanges before each stencil and a distributed
   conjugate-gradient pressure solve (fluid_solver.h). Memory and the fluid work per rank are
   O(cells / ranks + halo); outputs are reduced, VTK and restart files are gathered on rank 0 in the
   global cell order (a restart may use another number of ranks). With LAMMPS 2023+ the fields are also
   per-grid data (dump grid, fix ave/grid), held on LAMMPS' Grid3d partition (fluidbed_grid_output.h).
------------------------------------------------------------------------- */

#include "fix_fluidbed_cfd.h"

#include "fluidbed_grid_output.h"
#include "fluidbed_mpi_halo.h"
#include "fluidbed_rank_error.h"

#include "fluid/grid_decomposition.h"
#include "fluid/restart_layout.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <exception>
#include <new>
#include <unistd.h>

using namespace LAMMPS_NS;
using namespace FixConst;
namespace fl = fluidbed::fluid;

enum {
  V_DP_TOTAL, V_DP_DYN, V_BED_EPS, V_U0, V_CONTINUITY, V_ITER, V_RESIDUAL, V_ENTRAINED, V_OUT_IN,
  V_REACT_X, V_REACT_Y, V_REACT_Z, V_FLOORED, V_CFL, V_BED_EPS_MOMENT, V_NVALUES
};
enum { A_Z, A_EPS, A_PTOT, A_PDYN, A_UZ, A_NCOLS };

/* ---------------------------------------------------------------------- */

FixFluidbedCFD::FixFluidbedCFD(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), halo_user(0), turbulence(0), coupled(nullptr), shapes(lmp, "Fix fluidbed/cfd"), every(1), u0_const(0.0), u0_var(nullptr), u0_ivar(-1), u0_now(0.0),
    bed_threshold(0.99), last_solve_step(-1), floored(0), entrained(0.0),
    fluid_reaction{0.0, 0.0, 0.0}, warned_cfl(0), warned_visc(0), out_dp_dyn(0.0), out_bed_eps(1.0),
    vtk_every(0)
{
  if (narg < 6) error->all(FLERR, "Illegal fix fluidbed/cfd command: need nx ny nz and density/viscosity");
  std::array<int, 3> n;
  for (int d = 0; d < 3; d++) {
    const bigint nd = utils::bnumeric(FLERR, arg[3 + d], false, lmp);  // 64-bit: 3000000000 is not -1294967296
    if (nd < 1) error->all(FLERR, "Fix fluidbed/cfd: cell count {} = {} must be >= 1", "xyz"[d], arg[3 + d]);
    if (nd > INT_MAX) error->all(FLERR, "Fix fluidbed/cfd: cell count {} = {} is too large (at most {})", "xyz"[d], arg[3 + d], INT_MAX);
    n[d] = int(nd);
  }
  if (double(n[0]) * n[1] * n[2] > double(INT_MAX))
    error->all(FLERR, "Fix fluidbed/cfd: the grid {} x {} x {} has {:.4g} cells, more than the {} this fix can index",
               n[0], n[1], n[2], double(n[0]) * n[1] * n[2], INT_MAX);
  std::array<double, 3> lo{{domain->boxlo[0], domain->boxlo[1], domain->boxlo[2]}};
  std::array<double, 3> hi{{domain->boxhi[0], domain->boxhi[1], domain->boxhi[2]}};
  bool have_rho = false, have_mu = false;
  // default mapping: a Gaussian kernel as wide as the cells (see check_cell_size and the doc page for why not
  // centre); sigma is set from the grid below
  mapping.kind = fl::Mapping::Kernel;
  sigma_auto = true;

  int iarg = 6;
  auto need = [&](int k) {
    if (iarg + k >= narg) error->all(FLERR, "Fix fluidbed/cfd: keyword {} needs {} value(s)", arg[iarg], k);
  };
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "density") {
      need(1);
      params.rho = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(params.rho > 0.0)) error->all(FLERR, "Fix fluidbed/cfd: density {} must be > 0", arg[iarg + 1]);
      have_rho = true;
      iarg += 2;
    } else if (kw == "viscosity") {
      need(1);
      params.mu = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(params.mu > 0.0)) error->all(FLERR, "Fix fluidbed/cfd: viscosity {} must be > 0", arg[iarg + 1]);
      have_mu = true;
      iarg += 2;
    } else if (kw == "inlet") {
      need(1);
      if (utils::strmatch(arg[iarg + 1], "^v_")) {
        u0_var = utils::strdup(arg[iarg + 1] + 2);
      } else {
        u0_const = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (u0_const < 0.0) error->all(FLERR, "Fix fluidbed/cfd: inlet velocity {} must be >= 0", arg[iarg + 1]);
      }
      iarg += 2;
    } else if (kw == "every") {
      need(1);
      every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (every < 1) error->all(FLERR, "Fix fluidbed/cfd: every {} must be >= 1", arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "mapping") {
      need(1);
      const std::string m = arg[iarg + 1];
      if (m == "centre" || m == "center") {
        mapping.kind = fl::Mapping::Centre;
        iarg += 2;
      } else if (m == "divided") {
        mapping.kind = fl::Mapping::Divided;
        iarg += 2;
      } else if (m == "kernel") {
        need(2);
        mapping.kind = fl::Mapping::Kernel;
        sigma_auto = strcmp(arg[iarg + 2], "auto") == 0;
        if (!sigma_auto) {
          mapping.sigma = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
          if (!(mapping.sigma > 0.0))
            error->all(FLERR, "Fix fluidbed/cfd: mapping kernel width {} must be > 0 (or auto)", arg[iarg + 2]);
        }
        iarg += 3;
      } else {
        error->all(FLERR, "Fix fluidbed/cfd: unknown mapping {} (centre, divided, kernel auto or kernel SIGMA)", m);
      }
      if (mapping.kind != fl::Mapping::Kernel) sigma_auto = false;
    } else if (kw == "porosity_floor") {
      need(1);
      params.eps_min = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(params.eps_min > 0.0 && params.eps_min < 1.0))
        error->all(FLERR, "Fix fluidbed/cfd: porosity_floor {} must be in (0,1)", arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "gravity") {
      need(1);
      params.gravity = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (params.gravity < 0.0) error->all(FLERR, "Fix fluidbed/cfd: gravity {} must be >= 0", arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "solver") {
      need(4);
      if (strcmp(arg[iarg + 1], "tol") != 0 || strcmp(arg[iarg + 3], "maxiter") != 0)
        error->all(FLERR, "Fix fluidbed/cfd: solver syntax is 'solver tol T maxiter M'");
      params.tol = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      params.maxiter = utils::inumeric(FLERR, arg[iarg + 4], false, lmp);
      if (!(params.tol > 0.0 && params.tol < 1.0))
        error->all(FLERR, "Fix fluidbed/cfd: solver tol {} must be in (0,1)", arg[iarg + 2]);
      if (params.maxiter < 1) error->all(FLERR, "Fix fluidbed/cfd: solver maxiter {} must be >= 1", arg[iarg + 4]);
      iarg += 5;
      while (iarg < narg && (strcmp(arg[iarg], "precond") == 0 || strcmp(arg[iarg], "deflation") == 0)) {
        need(1);
        if (strcmp(arg[iarg], "precond") == 0) {
          const std::string pc = arg[iarg + 1];
          if (pc == "auto") params.precond = fl::Preconditioner::Auto;
          else if (pc == "cholesky") params.precond = fl::Preconditioner::Cholesky;
          else if (pc == "ic") params.precond = fl::Preconditioner::IncompleteCholesky;
          else if (pc == "jacobi") params.precond = fl::Preconditioner::Jacobi;
          else error->all(FLERR, "Fix fluidbed/cfd: solver precond {} is unknown (auto, cholesky, ic or jacobi)", pc);
        } else {
          params.deflation = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
          if (params.deflation < 0)
            error->all(FLERR, "Fix fluidbed/cfd: solver deflation {} must be >= 0", arg[iarg + 1]);
          if (params.deflation > fl::kMaxCoarse)
            error->all(FLERR, "Fix fluidbed/cfd: solver deflation {} must be <= {} (coarse vectors per rank, at most {} "
                       "in all)", arg[iarg + 1], fl::kMaxCoarse, fl::kMaxCoarse);
        }
        iarg += 2;
      }
    } else if (kw == "vtk") {
      need(2);
      vtk_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (vtk_every < 1) error->all(FLERR, "Fix fluidbed/cfd: vtk interval {} must be >= 1", arg[iarg + 1]);
      vtk_prefix = arg[iarg + 2];
      iarg += 3;
    } else if (kw == "bed_threshold") {
      need(1);
      bed_threshold = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(bed_threshold > 0.0 && bed_threshold <= 1.0))
        error->all(FLERR, "Fix fluidbed/cfd: bed_threshold {} must be in (0,1]", arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "bounds") {
      need(6);
      for (int d = 0; d < 3; d++) {
        lo[d] = utils::numeric(FLERR, arg[iarg + 1 + 2 * d], false, lmp);
        hi[d] = utils::numeric(FLERR, arg[iarg + 2 + 2 * d], false, lmp);
        const double tol = 1e-12 * (domain->boxhi[d] - domain->boxlo[d]);
        if (lo[d] < domain->boxlo[d] - tol || hi[d] > domain->boxhi[d] + tol || !(hi[d] > lo[d]))
          error->all(FLERR, "Fix fluidbed/cfd: bounds {} {} {} do not fit the simulation box", "xyz"[d],
                     arg[iarg + 1 + 2 * d], arg[iarg + 2 + 2 * d]);
        if (domain->periodicity[d] && (std::fabs(lo[d] - domain->boxlo[d]) > tol ||
                                       std::fabs(hi[d] - domain->boxhi[d]) > tol))
          error->all(FLERR, "Fix fluidbed/cfd: bounds in the periodic direction {} must equal the box", "xyz"[d]);
      }
      iarg += 7;
    } else if (kw == "halo") {
      need(1);
      if (strcmp(arg[iarg + 1], "auto") == 0) {
        halo_user = 0;
      } else {
        halo_user = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
        if (halo_user < 1) error->all(FLERR, "Fix fluidbed/cfd: halo {} must be auto or >= 1 cells", arg[iarg + 1]);
      }
      iarg += 2;
    } else if (kw == "turbulence") {
      need(1);
      const std::string model = arg[iarg + 1];
      if (model == "laminar") {
        turbulence = 0;
        iarg += 2;
      } else if (model == "k-epsilon") {
        // turbulence k-epsilon intensity I length L
        need(5);
        if (strcmp(arg[iarg + 2], "intensity") != 0 || strcmp(arg[iarg + 4], "length") != 0)
          error->all(FLERR, "Fix fluidbed/cfd: syntax is 'turbulence k-epsilon intensity I length L'");
        turbulence = 1;
        kparams.inlet_intensity = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
        kparams.inlet_length = utils::numeric(FLERR, arg[iarg + 5], false, lmp);
        if (!(kparams.inlet_intensity > 0.0))
          error->all(FLERR, "Fix fluidbed/cfd: turbulence intensity {} must be > 0", arg[iarg + 3]);
        if (!(kparams.inlet_length > 0.0))
          error->all(FLERR, "Fix fluidbed/cfd: turbulence length {} must be > 0", arg[iarg + 5]);
        iarg += 6;
      } else {
        error->all(FLERR, "Fix fluidbed/cfd: turbulence model {} is not available (laminar or k-epsilon)", model);
      }
    } else {
      error->all(FLERR, "Illegal fix fluidbed/cfd command: unknown keyword {}", kw);
    }
  }
  if (!have_rho) error->all(FLERR, "Fix fluidbed/cfd: keyword density is required");
  if (!have_mu) error->all(FLERR, "Fix fluidbed/cfd: keyword viscosity is required");
  if (domain->periodicity[2]) error->all(FLERR, "Fix fluidbed/cfd: z is the flow direction and must not be periodic");
  if (domain->dimension != 3) error->all(FLERR, "Fix fluidbed/cfd requires a 3d simulation");

  if (domain->triclinic) error->all(FLERR, "Fix fluidbed/cfd requires an orthogonal simulation box");
  try {
    grid = fl::Grid(n, lo, hi, {domain->periodicity[0] != 0, domain->periodicity[1] != 0, false});
    // validate the parameters once on the whole grid (cheap: no fields beyond the grid's size are kept)
    fl::FluidSolver check(fl::Grid({1, 1, 1}, lo, hi, grid.periodic), params);
    if (turbulence) fl::KEpsilon(fl::Grid({1, 1, 1}, lo, hi, grid.periodic), kparams);
  } catch (std::exception &e) {
    error->all(FLERR, "Fix fluidbed/cfd: {}", e.what());
  }
  if (sigma_auto) mapping.sigma = fl::auto_kernel_sigma(grid);
  if (mapping.kind == fl::Mapping::Kernel) {
    const double extent = std::max(hi[0] - lo[0], std::max(hi[1] - lo[1], hi[2] - lo[2]));
    if (mapping.sigma > extent)
      error->all(FLERR, "Fix fluidbed/cfd: mapping kernel width {} is larger than the fluid grid (largest extent {}): "
                 "the kernel would spread every particle over the whole grid", mapping.sigma, extent);
  }
  check_memory(n);
  for (int d = 0; d < 3; d++) {
    box_lo0[d] = domain->boxlo[d];
    box_hi0[d] = domain->boxhi[d];
  }
  decompose(false);
  if (kepsilon) kepsilon->initialise(u0_var ? 0.0 : u0_const);

  restart_global = 1;
  vector_flag = 1;
  size_vector = V_NVALUES;
  extvector = 0;
  global_freq = 1;
  array_flag = 1;
  size_array_rows = grid.n[2];
  size_array_cols = A_NCOLS;
  extarray = 0;
#if FLUIDBED_HAVE_GRID3D
  // the fields change at the fluid steps only: dump grid and fix ave/grid must sample at multiples of every
  pergrid_flag = 1;
  pergrid_freq = every;
#endif
}

FixFluidbedCFD::~FixFluidbedCFD()
{
  delete[] u0_var;
}

int FixFluidbedCFD::setmask()
{
  return 0;  // driven by fix fluidbed/drag
}

void FixFluidbedCFD::attach(FluidbedCoupledParticles *p)
{
  if (p && coupled && p != coupled)
    error->all(FLERR, "Fix fluidbed/cfd {}: only one fix fluidbed/drag may use a fluid grid", id);
  coupled = p;
}

void FixFluidbedCFD::detach(FluidbedCoupledParticles *p)
{
  if (p == coupled) coupled = nullptr;
}

void FixFluidbedCFD::init()
{
  if (!coupled) {
    for (int i = 0; i < modify->nfix; i++) {
      auto *d = dynamic_cast<FluidbedCoupledParticles *>(modify->fix[i]);
      if (d && d->grid_id() == id)
        error->all(FLERR, "Fix fluidbed/cfd {} was defined again after fix fluidbed/drag {} that uses it: the drag "
                   "fix is bound to the grid it was created with; unfix {} and define it again after the new grid",
                   id, d->coupling_id(), d->coupling_id());
    }
    error->all(FLERR, "Fix fluidbed/cfd {} has no fix fluidbed/drag using it (the drag fix is required)", id);
  }
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix fluidbed/cfd does not support run_style respa");
  check_box_fixed();
  // the subdomains (balance, processors) or the particle sizes may have changed since the last run
  decompose(true);
  if (u0_var) {
    u0_ivar = input->variable->find(u0_var);
    if (u0_ivar < 0) error->all(FLERR, "Fix fluidbed/cfd: inlet variable {} does not exist", u0_var);
    if (!input->variable->equalstyle(u0_ivar))
      error->all(FLERR, "Fix fluidbed/cfd: inlet variable {} is not equal-style", u0_var);
  }
  check_cell_size();
  // explicit viscous stability of the fluid step (diffusion number nu dt / h^2 summed over directions)
  const double dtf = every * update->dt;
  double dn = 0.0;
  for (int d = 0; d < 3; d++) dn += params.mu / params.rho * dtf / (grid.h[d] * grid.h[d]);
  if (dn > 0.25 && !warned_visc && comm->me == 0) {
    error->warning(FLERR,
                   "Fix fluidbed/cfd: viscous number {:.3g} > 0.25 for the fluid step every*dt = {:.3g}: the explicit "
                   "viscous term may be unstable; reduce 'every'",
                   dn, dtf);
    warned_visc = 1;
  }
}

// ---- checks (reliability: no silently wrong run)

void FixFluidbedCFD::raise_errors()
{
  rank_error.raise(lmp, FLERR);
}

// refuse a grid whose fields cannot fit in this machine's memory (instead of std::bad_alloc or the OOM killer)
void FixFluidbedCFD::check_memory(const std::array<int, 3> &n)
{
  const double cells = double(n[0]) * n[1] * n[2] / comm->nprocs;  // owned cells per rank (even split)
  const double bytes = cells * sizeof(double) * 100.0;             // ~90 doubles per cell (memory_usage)
  const long pages = sysconf(_SC_PHYS_PAGES), psize = sysconf(_SC_PAGESIZE);
  const double avail = (pages > 0 && psize > 0) ? double(pages) * double(psize) : 0.0;
  if (avail > 0.0 && bytes > avail)
    error->all(FLERR, "Fix fluidbed/cfd: the grid {} x {} x {} needs about {:.3g} GB per rank on {} ranks, more than "
               "the {:.3g} GB of this machine: use fewer cells", n[0], n[1], n[2], bytes / 1e9, comm->nprocs,
               avail / 1e9);
}

// the grid is fixed in space: refuse fixes that change the box, and a box changed since the fix was created
void FixFluidbedCFD::check_box_fixed()
{
  for (int i = 0; i < modify->nfix; i++)
    if (modify->fix[i]->box_change)
      error->all(FLERR, "Fix fluidbed/cfd: fix {} (style {}) changes the simulation box, but the fluid grid is fixed",
                 modify->fix[i]->id, modify->fix[i]->style);
  for (int d = 0; d < 3; d++) {
    if (domain->boundary[d][0] >= 2 || domain->boundary[d][1] >= 2) continue;  // shrink-wrapped: moves by itself
    const double tol = 1e-12 * (box_hi0[d] - box_lo0[d]);
    if (std::fabs(domain->boxlo[d] - box_lo0[d]) > tol || std::fabs(domain->boxhi[d] - box_hi0[d]) > tol)
      error->all(FLERR, "Fix fluidbed/cfd: the box in {} changed from [{}, {}] to [{}, {}] (change_box?) after the fix "
                 "was defined; the fluid grid is fixed: define the fix after changing the box", "xyz"[d], box_lo0[d],
                 box_hi0[d], domain->boxlo[d], domain->boxhi[d]);
  }
}

// The kernel width in use is printed once per fix (with "auto": where it came from). The centre and divided
// mappings move whole particle volumes (or 1/136 of one) between cells in one coupling step when a particle
// crosses a cell face: the porosity time derivative, the source of the pressure equation, then spikes to
// ~ (V_p / V_c) / (every dt), and the pressure and the pressure-gradient force with it. Measured in a fluidized
// bed of 2 mm spheres (doc page, "Void-fraction mapping"): sd(dp/W) 46-290 for cells of 15-250 particle volumes,
// against 0.06 with the kernel. Cells smaller than a particle are refused (the porosity floor); larger cells
// get a warning with the numbers, because the noise does not go away with cell size.
void FixFluidbedCFD::check_cell_size()
{
  if (mapping.kind == fl::Mapping::Kernel) {
    if (!warned_cells && comm->me == 0)
      utils::logmesg(lmp, "Fix fluidbed/cfd: mapping kernel, sigma = {:.6g} m{}\n", mapping.sigma,
                     sigma_auto ? " (auto: the smallest cell edge of the directions with more than one cell)" : "");
    warned_cells = 1;
    return;
  }
  if (!coupled) return;
  double vmax = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (coupled->species_of(i) >= 0) vmax = std::max(vmax, shapes.volume(i));
  double all = 0.0;
  MPI_Allreduce(&vmax, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  if (!(all > 0.0)) return;
  const double ratio = grid.cell_volume() / all;
  const char *name = mapping.kind == fl::Mapping::Centre ? "centre" : "divided";
  if (ratio < 1.0)
    error->all(FLERR, "Fix fluidbed/cfd: fluid cells of {:.3g} m^3 are smaller than the largest particle ({:.3g} m^3, "
               "ratio {:.3g}): mapping {} cannot represent the porosity (cells at the porosity floor); use "
               "the default 'mapping kernel auto' or larger cells", grid.cell_volume(), all, ratio, name);
  if (!warned_cells && comm->me == 0) {
    error->warning(FLERR, "Fix fluidbed/cfd: mapping {}: a cell's porosity jumps by up to {:.3g} (largest particle "
                   "{:.3g} m^3 / cell {:.3g} m^3, i.e. cells of {:.3g} particle volumes) in one coupling step when a "
                   "particle crosses a cell face, which gives large pressure noise in a moving bed (measured 50-300x "
                   "the bed weight for cells of 15-250 particle volumes); use the default 'mapping kernel auto' "
                   "unless the particles stay in their cells (packed bed, single particle)", name, 1.0 / ratio, all,
                   grid.cell_volume(), ratio);
    warned_cells = 1;
  }
}

/* ---------------------------------------------------------------------- */

// ---- decomposition

fl::CellBox FixFluidbedCFD::owned_box() const
{
  bool first[3], last[3];
  for (int d = 0; d < 3; d++) {
    first[d] = comm->myloc[d] == 0 && comm->style == 0;
    last[d] = comm->myloc[d] == comm->procgrid[d] - 1 && comm->style == 0;
  }
  return fl::owned_box(grid, domain->sublo, domain->subhi, first, last);
}

std::array<int, 3> FixFluidbedCFD::halo_width()
{
  if (halo_user > 0) return {{halo_user, halo_user, halo_user}};
  double rmax = 0.0, all = 0.0;  // reach of one particle's mapping beyond its centre
  for (int i = 0; i < atom->nlocal; i++) rmax = std::max(rmax, shapes.bounding_radius(i));
  MPI_Allreduce(&rmax, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return fl::mapping_halo(grid, mapping, all, neighbor->skin);
}

void FixFluidbedCFD::decompose(bool keep_state)
{
  const fl::CellBox mine = owned_box();
  const std::array<int, 3> hwant = halo_width();
  std::vector<int> mybox = {mine.lo[0], mine.lo[1], mine.lo[2], mine.hi[0], mine.hi[1], mine.hi[2]};
  std::vector<int> all(6 * std::size_t(comm->nprocs));
  MPI_Allgather(mybox.data(), 6, MPI_INT, all.data(), 6, MPI_INT, world);
  std::vector<fl::CellBox> nb(comm->nprocs);
  for (int r = 0; r < comm->nprocs; r++)
    for (int d = 0; d < 3; d++) {
      nb[r].lo[d] = all[6 * r + d];
      nb[r].hi[d] = all[6 * r + 3 + d];
    }
  const std::array<int, 3> hw = fl::trim_uncut_halo(grid, nb, hwant);
  if (solver && nb == boxes && hw == block.halo()) return;  // unchanged

  // keep the fluid state across a new decomposition: through the whole-grid (restart) layout
  std::vector<double> state;
  bool had_old = false;
  if (keep_state && solver) {
    state = state_global(true);
    had_old = solver->have_old_flux();
  }
  try {
    block = fl::Block(grid, mine, hw);
    halo = std::make_shared<FluidbedMpiHalo>(block, nb, world);
    solver = std::make_unique<fl::FluidSolver>(block, params, halo);
    if (turbulence) kepsilon = std::make_unique<fl::KEpsilon>(block, kparams);
  } catch (std::exception &e) {
    error->all(FLERR, "Fix fluidbed/cfd: cannot decompose the fluid grid over the subdomains: {}", e.what());
  }
  boxes = nb;
  if (!state.empty()) load_state_global(state.data(), had_old);
  particles.begin(block.size(), particles.nspecies(), 0);  // no deposit on the new block yet
  particles.finish();
  vtk_mean.clear();
#if FLUIDBED_HAVE_GRID3D
  if (grid_output) setup_grid_output();  // (refreshed by update_outputs)
#endif
  update_outputs();
}

// Whole-grid fields from the owned cells of all ranks: packed holds nfields x nowned values (field-major,
// owned-box order); the result (field-major, global order) is on rank 0 only, or on all ranks.
std::vector<double> FixFluidbedCFD::gather_global(const std::vector<double> &packed, int nfields, bool all)
{
  const int np = comm->nprocs;
  std::vector<int> counts(np), displs(np);
  for (int r = 0; r < np; r++) counts[r] = int(boxes[r].count()) * nfields;
  for (int r = 1; r < np; r++) displs[r] = displs[r - 1] + counts[r - 1];
  const std::size_t total = std::size_t(displs[np - 1]) + counts[np - 1];
  std::vector<double> recv((all || comm->me == 0) ? total : 0);
  if (all)
    MPI_Allgatherv(packed.data(), counts[comm->me], MPI_DOUBLE, recv.data(), counts.data(), displs.data(),
                   MPI_DOUBLE, world);
  else
    MPI_Gatherv(packed.data(), counts[comm->me], MPI_DOUBLE, recv.data(), counts.data(), displs.data(),
                MPI_DOUBLE, 0, world);
  if (!all && comm->me != 0) return {};
  return fl::owned_to_global(grid, boxes, recv.data(), nfields);
}

// the restartable fluid state in the whole-grid layout: the solver's fields, then (k-epsilon) k, e, mu_t, mu_wall
std::vector<double> FixFluidbedCFD::state_global(bool all)
{
  std::vector<double> packed;
  solver->pack_owned(packed);
  int nfields = fl::FluidSolver::kStateFields;
  if (kepsilon) {
    const std::size_t no = block.nowned();
    const std::size_t base = packed.size();
    packed.resize(base + 4 * no);
    block.pack_owned(kepsilon->k, packed.data() + base);
    block.pack_owned(kepsilon->e, packed.data() + base + no);
    block.pack_owned(kepsilon->mut, packed.data() + base + 2 * no);
    block.pack_owned(solver->mu_wall, packed.data() + base + 3 * no);
    nfields += 4;
  }
  return gather_global(packed, nfields, all);
}

void FixFluidbedCFD::load_state_global(const double *state, bool have_old_flux)
{
  solver->unpack_global(state, have_old_flux);
  if (kepsilon) {
    const std::size_t nc = grid.ncells();
    const double *t = state + fl::FluidSolver::kStateFields * nc;
    block.extract(t, kepsilon->k);
    block.extract(t + nc, kepsilon->e);
    block.extract(t + 2 * nc, kepsilon->mut);
    block.extract(t + 3 * nc, solver->mu_wall);
    solver->mu_t = kepsilon->mut;
  }
}

/* ---------------------------------------------------------------------- */

void FixFluidbedCFD::map_atom(int i, const double *x, const FluidbedParticleGeom &g, std::vector<fl::CellWeight> &out)
{
  std::size_t bad = 0;
  if (!fl::map_to_block(grid, block, mapping, x, g.semi, g.rot, out, bad))
    rank_error.set(fmt::format(
        "Fix fluidbed/cfd: particle {} at ({}, {}, {}) maps to fluid cell {} beyond this rank's halo of "
        "{} {} {} cells (a particle larger than at the start of the run, or moving farther than the "
        "neighbor skin between re-neighborings): set the halo keyword",
        atom->tag[i], x[0], x[1], x[2], bad, block.halo()[0], block.halo()[1], block.halo()[2]));
  // (collective error at the end of the caller's loop: raise_errors)
}

void FixFluidbedCFD::deposit_particles()
{
  const int nlocal = atom->nlocal;
  double **x = atom->x;
  particles.begin(block.size(), coupled->nspecies(), nlocal);
  double nentr = 0.0;
  double moment[3] = {0.0, 0.0, 0.0};  // coupled particles below the outlet: count, sum V, sum V (z - z_lo)
  for (int i = 0; i < nlocal; i++) {
    const int s = coupled->species_of(i);
    if (s < 0) {
      particles.skip();
      continue;
    }
    if (x[i][2] >= grid.hi(2)) {
      nentr += 1.0;
      particles.skip();
      continue;
    }
    bool outside = false;
    for (int k = 0; k < 3; k++)
      if (!outside && !grid.periodic[k] && (x[i][k] < grid.lo[k] || x[i][k] > grid.hi(k))) {
        rank_error.set(fmt::format("Fix fluidbed/cfd: particle {} at {} = {} is outside the fluid grid [{}, {}]",
                                   atom->tag[i], "xyz"[k], x[i][k], grid.lo[k], grid.hi(k)));
        outside = true;
      }
    if (outside) {
      particles.skip();
      continue;
    }
    FluidbedParticleGeom g;
    coupled->geometry(i, g);
    map_atom(i, x[i], g, scratch);
    moment[0] += 1.0;
    moment[1] += g.volume;
    moment[2] += g.volume * (x[i][2] - grid.lo[2]);
    particles.add({s, g.volume, g.d_v, g.d_p_vertical}, scratch);
  }
  particles.finish();
  raise_errors();
  MPI_Allreduce(&nentr, &entrained, 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(moment, solids_moment, 3, MPI_DOUBLE, MPI_SUM, world);

  // ghost deposits to their owners, then the totals back to every ghost
  std::vector<std::vector<double> *> fields = particles.fields();
  halo->reverse(fields);
  fields.erase(fields.begin());  // eps: set_solids_volume fills its ghosts
  particles.to_fractions(block.owned_cells(), grid.cell_volume());
  halo->forward(fields, true);
  double fl_local = solver->set_solids_volume(particles.solids()), fl_all = 0.0;
  MPI_Allreduce(&fl_local, &fl_all, 1, MPI_DOUBLE, MPI_SUM, world);
  floored = int(fl_all);
  update_outputs();
}

bool FixFluidbedCFD::local_fluid(int i, const double *x, FluidbedLocalFluid &out, bool use_cache)
{
  const fl::CellWeight *w;
  std::size_t nw;
  if (use_cache && particles.weights(i, w, nw)) {
    if (nw == 0) return false;
  } else {
    if (x[2] >= grid.hi(2)) return false;
    FluidbedParticleGeom g;
    coupled->geometry(i, g);
    map_atom(i, x, g, scratch);
    if (scratch.empty()) return false;  // beyond the halo: raise_errors() stops the run
    w = scratch.data();
    nw = scratch.size();
  }
  particles.interpolate(w, nw, solver->eps, solver->u, solver->gradp, params.rho * params.gravity, out);
  return true;
}

void FixFluidbedCFD::solve_fluid(const double *kcoef)
{
  fl::FluidSolver &S = *solver;
  const double V = grid.cell_volume();
  particles.deposit_coefficients(atom->nlocal, kcoef, atom->v, V, S.beta, S.source);
  halo->reverse({&S.beta, &S.source[0], &S.source[1], &S.source[2]});
  u0_now = u0_var ? input->variable->compute_equal(u0_ivar) : u0_const;
  if (!(u0_now >= 0.0) || !std::isfinite(u0_now))
    error->all(FLERR, "Fix fluidbed/cfd: inlet velocity {} from variable {} must be finite and >= 0", u0_now,
               u0_var ? u0_var : "");
  const double dtf = every * update->dt;
  try {
    report = S.step(dtf, u0_now);
    if (kepsilon) {
      kepsilon->step(S, dtf, u0_now);
      // explicit diffusion stability with the eddy viscosity
      double dn = 0.0, s = 0.0;
      for (int dd = 0; dd < 3; dd++) s += dtf / (grid.h[dd] * grid.h[dd]);
      for (std::size_t c : block.owned_cells()) dn = std::max(dn, (params.mu + kepsilon->mut[c]) / params.rho * s);
      dn = halo->max(dn);
      if (dn > 0.25 && !warned_visc && comm->me == 0) {
        error->warning(FLERR, "Fix fluidbed/cfd: viscous number with the eddy viscosity {:.3g} > 0.25: reduce 'every'",
                       dn);
        warned_visc = 1;
      }
    }
  } catch (std::exception &e) {
    error->all(FLERR, "Fix fluidbed/cfd {}: {} at step {}", id, e.what(), update->ntimestep);
  }
  if (!report.converged && comm->me == 0)
    error->warning(FLERR, "Fix fluidbed/cfd: pressure solve stopped at maxiter {} with residual {:.3g} > tol {:.3g}",
                   params.maxiter, report.residual, params.tol);
  if (report.cfl > 0.5 && !warned_cfl && comm->me == 0) {
    error->warning(FLERR,
                   "Fix fluidbed/cfd: fluid CFL number {:.3g} > 0.5 with every*dt = {:.3g}: the explicit convection "
                   "may be unstable; reduce 'every'",
                   report.cfl, dtf);
    warned_cfl = 1;
  }
  // force of the particles on the fluid (drag reaction): -sum_c V (beta u - S)
  for (int m = 0; m < 3; m++) {
    double f = 0.0;
    for (std::size_t c : block.owned_cells()) f -= V * (S.beta[c] * S.u[m][c] - S.source[m][c]);
    fluid_reaction[m] = f;
  }
  halo->sum(fluid_reaction, 3);
  last_solve_step = update->ntimestep;
  update_outputs();
  if (vtk_every > 0) write_vtk(update->ntimestep);
}

/* ---------------------------------------------------------------------- */

void FixFluidbedCFD::update_outputs()
{
  // collective: every output a thermo or fix ave/* call may read, replicated on all ranks
  profiles = solver->layer_profiles();
  out_dp_dyn = solver->inlet_dynamic_pressure();
  double bed[2] = {0.0, 0.0};
  for (std::size_t c : block.owned_cells())
    if (solver->eps[c] < bed_threshold) {
      bed[0] += solver->eps[c];
      bed[1] += 1.0;
    }
  halo->sum(bed, 2);
  out_bed_eps = bed[1] > 0.0 ? bed[0] / bed[1] : 1.0;
#if FLUIDBED_HAVE_GRID3D
  refresh_grid_output();
#endif
}

double FixFluidbedCFD::compute_vector(int n)
{
  const double H = grid.hi(2) - grid.lo[2];
  switch (n) {
    case V_DP_TOTAL: return out_dp_dyn + params.rho * params.gravity * H;
    case V_DP_DYN: return out_dp_dyn;
    case V_BED_EPS: return out_bed_eps;
    case V_U0: return u0_now;
    case V_CONTINUITY: return report.continuity;
    case V_ITER: return report.iterations;
    case V_RESIDUAL: return report.residual;
    case V_ENTRAINED: return entrained;
    case V_OUT_IN: return report.inflow > 0.0 ? report.outflow / report.inflow : 0.0;
    case V_REACT_X: return fluid_reaction[0];
    case V_REACT_Y: return fluid_reaction[1];
    case V_REACT_Z: return fluid_reaction[2];
    case V_FLOORED: return floored;
    case V_CFL: return report.cfl;
    case V_BED_EPS_MOMENT: {
      // bed height H = 2 <z - z_lo> (the solids' first moment: exact for a uniform bed on the inlet),
      // voidage = 1 - solids volume / (A H)
      const double A = (grid.hi(0) - grid.lo[0]) * (grid.hi(1) - grid.lo[1]);
      if (!(solids_moment[1] > 0.0)) return 1.0;
      const double Hbed = 2.0 * solids_moment[2] / solids_moment[1];
      return Hbed > 0.0 ? 1.0 - solids_moment[1] / (A * Hbed) : 0.0;
    }
  }
  return 0.0;
}

double FixFluidbedCFD::compute_array(int row, int col)
{
  const int k = row;
  const double z = grid.centre(2, k);
  const double *pr = &profiles[3 * std::size_t(k)];
  switch (col) {
    case A_Z: return z;
    case A_EPS: return pr[0];
    case A_PTOT: return pr[1] + params.rho * params.gravity * (grid.hi(2) - z);
    case A_PDYN: return pr[1];
    case A_UZ: return pr[2];
  }
  return 0.0;
}

/* ---------------------------------------------------------------------- */

// Restart: the header, the definition of the grid and model, and the state in the whole-grid cell order
// (core/fluid/restart_layout.h), independent of the decomposition; a restart may use other ranks.

std::vector<std::pair<std::string, double>> FixFluidbedCFD::restart_definition() const
{
  return fl::fluid_definition(grid, mapping, params, turbulence != 0, kparams);
}

void FixFluidbedCFD::write_restart(FILE *fp)
{
  const std::vector<double> global = state_global(false);
  if (comm->me != 0) return;
  fl::RestartHeader h;
  h.n = grid.n;
  h.turbulence = turbulence != 0;
  h.have_old_flux = solver->have_old_flux();
  h.last_solve_step = double(last_solve_step);
  h.u0 = u0_now;
  h.nfields = fl::FluidSolver::kStateFields + (kepsilon ? 4 : 0);
  for (const auto &kv : restart_definition()) h.definition.push_back(kv.second);
  const std::vector<double> head = fl::encode_restart_header(h);
  const std::size_t total = head.size() + global.size();
  if (total * sizeof(double) > std::size_t(MAXSMALLINT))
    error->one(FLERR, "Fix fluidbed/cfd: the fluid state of {} cells is too large for a restart file", grid.ncells());
  int size = int(total * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(head.data(), sizeof(double), head.size(), fp);
  fwrite(global.data(), sizeof(double), global.size(), fp);
}

void FixFluidbedCFD::restart(char *buf)
{
  const double *data = reinterpret_cast<double *>(buf);
  fl::RestartHeader h;
  std::size_t pos = 0;
  try {
    pos = fl::decode_restart_header(data, h);
  } catch (std::exception &) {
    error->all(FLERR, "Fix fluidbed/cfd: restart data is corrupt (definition)");
  }
  if (h.version != fl::kRestartVersion && h.version != 2)
    error->all(FLERR, "Fix fluidbed/cfd: the restart file holds fluid state version {} (this build reads 2 and {})",
               h.version, fl::kRestartVersion);
  if (h.n != grid.n)
    error->all(FLERR, "Fix fluidbed/cfd: the restart file has a {}x{}x{} grid but the fix has {}x{}x{}", h.n[0], h.n[1],
               h.n[2], grid.n[0], grid.n[1], grid.n[2]);
  if (h.turbulence != (turbulence != 0))
    error->all(FLERR, "Fix fluidbed/cfd: the restart file has turbulence {} but the fix has {}",
               h.turbulence ? "k-epsilon" : "laminar", turbulence ? "k-epsilon" : "laminar");
  const int nfields = fl::FluidSolver::kStateFields + (turbulence ? 4 : 0);
  if (h.nfields != nfields) error->all(FLERR, "Fix fluidbed/cfd: restart data is corrupt");
  if (h.version >= 3) {
    const auto def = restart_definition();
    if (h.definition.size() != def.size()) error->all(FLERR, "Fix fluidbed/cfd: restart data is corrupt (definition)");
    const std::string diff = fl::definition_differences(h.definition, def);
    if (!diff.empty())
      error->all(FLERR, "Fix fluidbed/cfd {}: the restart file's fluid state belongs to another grid or model: {}", id,
                 diff);
  }
  load_state_global(data + pos, h.have_old_flux);
  last_solve_step = bigint(h.last_solve_step);
  u0_now = h.u0;
  update_outputs();
}

double FixFluidbedCFD::memory_usage()
{
  const double nc = double(block.size());
  // solver fields and step work arrays (~40 doubles per ext cell), deposit fields, and the pressure
  // system of the owned cells: its matrix, incomplete-Cholesky factor and CG work vectors (~50 doubles)
  double bytes = nc * sizeof(double) * (40 + 1 + 3 * particles.nspecies()) +
      double(block.nowned()) * sizeof(double) * 50 + double(particles.capacity()) * sizeof(fl::CellWeight);
#if FLUIDBED_HAVE_GRID3D
  if (grid_output) bytes += double(block.nowned()) * sizeof(double) * grid_output->nfields();  // (about)
#endif
  return bytes;
}

/* ---------------------------------------------------------------------- */

std::vector<double> FixFluidbedCFD::owned_fields(int ns) const
{
  const int nturb = kepsilon ? 3 : 0;
  const int nf = 6 + ns;
  const std::size_t no = block.nowned();
  const std::vector<std::size_t> &owned = block.owned_cells();
  const double Htop = grid.hi(2);
  std::vector<double> now(std::size_t(nf + nturb) * no);
  for (std::size_t m = 0; m < no; m++) {
    const std::size_t c = owned[m];
    int ijk[3];
    block.coords(c, ijk);
    double *col = now.data() + m;
    col[0] = solver->eps[c];
    for (int q = 0; q < 3; q++) col[(1 + q) * no] = solver->u[q][c];
    col[4 * no] = solver->p[c];
    col[5 * no] = solver->p[c] + params.rho * params.gravity * (Htop - grid.centre(2, ijk[2]));
    // (no deposit on a new block yet: zero solids)
    for (int s = 0; s < ns; s++) col[(6 + s) * no] = s < particles.nspecies() ? particles.phi(s)[c] : 0.0;
    if (kepsilon) {
      col[nf * no] = kepsilon->k[c];
      col[(nf + 1) * no] = kepsilon->e[c];
      col[(nf + 2) * no] = kepsilon->mut[c];
    }
  }
  return now;
}

void FixFluidbedCFD::write_vtk(bigint step)
{
  const int ns = particles.nspecies();
  const int nturb = kepsilon ? 3 : 0;
  const int nf = 6 + ns;  // eps, ux, uy, uz, p_dyn, p_total, solids per species (time-averaged)
  const std::size_t no = block.nowned();
  // instantaneous fields of the owned cells (field-major), then the turbulence fields
  const std::vector<double> now = owned_fields(ns);
  vtk_mean.add(now.data(), std::size_t(nf) * no);
  if (step % vtk_every != 0) return;
  const std::vector<double> gnow = gather_global(now, nf + nturb, false);
  const std::vector<double> gavg = gather_global(vtk_mean.mean(), nf, false);
  FluidbedRankError fail;  // rank 0 writes; every rank stops if it cannot
  if (comm->me == 0) {
    const std::size_t nc = grid.ncells();
    auto write = [&](const std::string &name, const std::vector<double> &F, bool average) {
      const double *f = F.data();
      std::vector<fl::VtkScalar> scalars = {{"porosity", f}, {"p_dynamic", f + 4 * nc}, {"p_total", f + 5 * nc}};
      for (int s = 0; s < ns; s++) scalars.push_back({fmt::format("solids_fraction_{}", s + 1), f + (6 + s) * nc});
      const char *tn[3] = {"k", "epsilon_turbulence", "mu_t"};
      if (nturb && !average)
        for (int q = 0; q < 3; q++) scalars.push_back({tn[q], f + (nf + q) * nc});
      const std::string title = fmt::format("fluidbed/cfd {} step {}{}", id, step, average ? " time-averaged" : "");
      if (!fl::write_vtk(name, grid, title, scalars, "velocity", f + nc, f + 2 * nc, f + 3 * nc))
        fail.set(fmt::format("Fix fluidbed/cfd: cannot open VTK file {}: {}", name, utils::getsyserror()));
    };
    write(fmt::format("{}.{}.vtk", vtk_prefix, step), gnow, false);
    write(fmt::format("{}.avg.{}.vtk", vtk_prefix, step), gavg, true);
  }
  fail.raise(lmp, FLERR);
  vtk_mean.reset();
}

/* ----------------------------------------------------------------------
   per-grid data (LAMMPS 2023+): one grid "grid" of nx x ny x nz cells spanning the box, the data sets of
   fluidbed_grid_output.h filled from the owned cells (see there for the ownership)
------------------------------------------------------------------------- */

#if FLUIDBED_HAVE_GRID3D

void FixFluidbedCFD::ensure_grid_output()
{
  if (grid_output) return;
  // Grid3d spans the box, and dump grid/vtk places cell (i,j,k) at boxlo + (i,j,k) prd / n
  for (int d = 0; d < 3; d++) {
    const double tol = 1e-12 * (domain->boxhi[d] - domain->boxlo[d]);
    if (std::fabs(grid.lo[d] - domain->boxlo[d]) > tol || std::fabs(grid.hi(d) - domain->boxhi[d]) > tol)
      error->all(FLERR, "Fix fluidbed/cfd {}: per-grid output needs a fluid grid that spans the simulation box "
                 "(LAMMPS grids do), but in {} the grid is [{}, {}] and the box [{}, {}] (keyword bounds): use "
                 "the fix's own vtk output", id, "xyz"[d], grid.lo[d], grid.hi(d), domain->boxlo[d],
                 domain->boxhi[d]);
    if (domain->boundary[d][0] >= 2 || domain->boundary[d][1] >= 2)
      error->all(FLERR, "Fix fluidbed/cfd {}: per-grid output needs fixed or periodic boundaries: in {} the box is "
                 "shrink-wrapped and moves away from the fixed fluid grid (LAMMPS places grid cells in the "
                 "current box): use boundary f or the fix's own vtk output", id, "xyz"[d]);
  }
  if (!coupled)
    error->all(FLERR, "Fix fluidbed/cfd {}: per-grid output needs the fix fluidbed/drag of this grid defined "
               "before the command that reads it (its species give the solids_fraction columns)", id);
  const int ns = coupled->nspecies();
  const int nf = 6 + ns;
  std::vector<FluidbedGridOutput::DataSet> sets = {
      {"porosity", 0, 0}, {"velocity", 3, 1}, {"pressure", 0, 4}, {"pressure_total", 0, 5}};
  if (ns > 0) sets.push_back({"solids_fraction", ns, 6});
  if (kepsilon) {
    sets.push_back({"k", 0, nf});
    sets.push_back({"epsilon_turbulence", 0, nf + 1});
    sets.push_back({"mu_t", 0, nf + 2});
  }
  grid_output = std::make_unique<FluidbedGridOutput>(lmp, grid.n, sets);
  grid_output_ns = ns;
  setup_grid_output();
  refresh_grid_output();
}

void FixFluidbedCFD::setup_grid_output()
{
  grid_output->setup(boxes);
  if (comm->me == 0)
    utils::logmesg(lmp, "Fix fluidbed/cfd {}: per-grid data on a {} x {} x {} Grid3d, {}\n", id, grid.n[0], grid.n[1],
                   grid.n[2], grid_output->identical()
                       ? std::string("partitioned like the fluid grid on every rank")
                       : fmt::format("{:.0f} cells owned by another rank than in the fluid grid (redistributed)",
                                     grid_output->moved()));
}

void FixFluidbedCFD::refresh_grid_output()
{
  if (grid_output) grid_output->fill(owned_fields(grid_output_ns).data());
}

void FixFluidbedCFD::reset_grid()
{
  // a balance command moved the subdomains: the Grid3d partition follows now, the fix's cells at the next
  // init (the data are redistributed between the two meanwhile)
  if (!grid_output) return;
  setup_grid_output();
  refresh_grid_output();
}

int FixFluidbedCFD::get_grid_by_name(const std::string &name, int &dim)
{
  if (name != "grid")
    error->all(FLERR, "Fix fluidbed/cfd {}: unknown grid name {}: the fluid fields are on the grid named grid "
               "(f_{}:grid:DATA)", id, name, id);
  ensure_grid_output();
  dim = 3;
  return 0;
}

void *FixFluidbedCFD::get_grid_by_index(int index)
{
  return index == 0 && grid_output ? grid_output->grid() : nullptr;
}

int FixFluidbedCFD::get_griddata_by_name(int igrid, const std::string &name, int &ncol)
{
  if (igrid != 0) return -1;
  ensure_grid_output();
  const int index = grid_output->find(name, ncol);
  if (index < 0) {
    std::string names;
    for (const auto &s : grid_output->sets())
      names += (names.empty() ? "" : ", ") + s.name + (s.ncol ? fmt::format("[{}]", s.ncol) : "");
    error->all(FLERR, "Fix fluidbed/cfd {}: unknown per-grid data name {}: the grid has {}{}", id, name, names,
               kepsilon ? "" : " (k, epsilon_turbulence and mu_t with turbulence k-epsilon)");
  }
  return index;
}

void *FixFluidbedCFD::get_griddata_by_index(int index)
{
  return grid_output ? grid_output->data(index) : nullptr;
}

#endif
