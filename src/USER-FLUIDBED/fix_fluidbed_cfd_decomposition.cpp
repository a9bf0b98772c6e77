/* ----------------------------------------------------------------------
   USER-FLUIDBED: fix fluidbed/cfd, part 2 of 3 - the input checks run at init (no silently wrong run)
   and the decomposition of the fluid grid over the LAMMPS subdomains, with the gather/scatter of the
   global fluid state (restart, VTK). Part 1 (fix_fluidbed_cfd.cpp): keywords, coupling loop, outputs,
   restart; part 3 (fix_fluidbed_cfd_output.cpp): VTK files and per-grid data.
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
    // precond auto: hypre's PFMG for grids that are not thin, where it is ~10x faster than the built-in
    // CG at 10^6 cells (bench/cfd/RESULTS.md); thin grids keep the exact Cholesky blocks
    fl::CellBox whole;
    whole.hi = grid.n;
    const bool by_hypre = use_hypre || (params.precond == fl::Preconditioner::Auto && fluidbed_hypre_available() &&
                                        !fl::thin_cell_box(whole));
    if (by_hypre) {
      const MPI_Comm comm_world = world;
      const FluidbedHypreOptions opt = hypre_opt;
      solver->set_pressure_backend([comm_world, opt](const fl::Block &b, std::shared_ptr<fl::HaloExchange>) {
        return fluidbed_hypre_make(b, comm_world, opt);
      });
    }
    if (turbulence) kepsilon = std::make_unique<fl::KEpsilon>(block, kparams);
    const std::string how = solver->prepare_pressure_solver();
    if (how != logged_pressure_solver && comm->me == 0)
      utils::logmesg(lmp, "Fix fluidbed/cfd {}: pressure solve by {}\n", id, how);
    logged_pressure_solver = how;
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
