/* ----------------------------------------------------------------------
   USER-FLUIDBED: fix fluidbed/cfd, part 3 of 3 - the field outputs: the owned cells' fields, the
   legacy VTK files gathered on rank 0, and (LAMMPS 2023+) the per-grid data of fluidbed_grid_output.h.
   Parts 1 and 2: fix_fluidbed_cfd.cpp, fix_fluidbed_cfd_decomposition.cpp.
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
