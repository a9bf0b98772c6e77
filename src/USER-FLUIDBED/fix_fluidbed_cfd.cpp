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
   This file: construction, init, the coupling loop, thermo/array outputs and restart. The keywords are
   parsed in fix_fluidbed_cfd_keywords.cpp, the init checks and the grid decomposition are in
   fix_fluidbed_cfd_decomposition.cpp, VTK and per-grid output in fix_fluidbed_cfd_output.cpp.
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
    Fix(lmp, narg, arg), halo_user(0), use_hypre(0), turbulence(0), coupled(nullptr), shapes(lmp, "Fix fluidbed/cfd"), every(1), u0_const(0.0), u0_var(nullptr), u0_ivar(-1), u0_now(0.0),
    bed_threshold(0.99), last_solve_step(-1), floored(0), entrained(0.0),
    fluid_reaction{0.0, 0.0, 0.0}, warned_cfl(0), warned_visc(0), out_dp_dyn(0.0), out_bed_eps(1.0),
    vtk_every(0)
{
  std::array<int, 3> n;
  std::array<double, 3> lo, hi;
  parse_keywords(narg, arg, n, lo, hi);  // fix_fluidbed_cfd_keywords.cpp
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
  // a coupled particle may not cross more than the smallest cell edge (of the resolved directions) in one
  // coupling interval: the mapping would skip cells, and no physical bed moves so fast; it is how a DEM
  // blow-up (a contact that the time step does not resolve) shows itself, before the fluid diverges
  double **v = atom->v;
  const double dtf = every * update->dt;
  double hmin = 0.0;
  for (int d = 0; d < 3; d++)
    if (grid.n[d] > 1 && (hmin == 0.0 || grid.h[d] < hmin)) hmin = grid.h[d];
  const double vlim2 = hmin > 0.0 && dtf > 0.0 ? (hmin / dtf) * (hmin / dtf) : 0.0;
  for (int i = 0; i < nlocal; i++) {
    const int s = coupled->species_of(i);
    if (s < 0) {
      particles.skip();
      continue;
    }
    const double v2 = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
    if (vlim2 > 0.0 && !(v2 <= vlim2))
      rank_error.set(fmt::format(
          "Fix fluidbed/cfd: particle {} at ({:.6g}, {:.6g}, {:.6g}) has speed {:.4g}, so it crosses more than the "
          "smallest fluid cell edge {:.4g} in one coupling interval every*dt = {:.4g} (at most {:.4g}): the DEM has "
          "most likely blown up (a contact not resolved by the time step: reduce timestep), or the coupling "
          "interval is too long (reduce every)",
          atom->tag[i], x[i][0], x[i][1], x[i][2], std::sqrt(v2), hmin, dtf, hmin / dtf));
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
    // (collective: the solver throws on every rank) name the fastest coupled particle, so that a DEM
    // blow-up is told apart from a fluid instability
    double vmax = 0.0, vall = 0.0;
    for (int i = 0; i < atom->nlocal; i++)
      if (coupled->species_of(i) >= 0)
        vmax = std::max(vmax, std::sqrt(atom->v[i][0] * atom->v[i][0] + atom->v[i][1] * atom->v[i][1] +
                                        atom->v[i][2] * atom->v[i][2]));
    MPI_Allreduce(&vmax, &vall, 1, MPI_DOUBLE, MPI_MAX, world);
    error->all(FLERR,
               "Fix fluidbed/cfd {}: {} at step {} (fluid CFL number of the last step {:.3g}; the fastest coupled "
               "particle has speed {:.4g}: particles far faster than the flow mean a DEM blow-up, reduce timestep)",
               id, e.what(), update->ntimestep, report.cfl, vall);
  }
  if (!report.converged && comm->me == 0)
    error->warning(FLERR, "Fix fluidbed/cfd: pressure solve stopped at maxiter {} with residual {:.3g} > tol {:.3g}",
                   params.maxiter, report.residual, params.tol);
  if (report.cfl > 0.5 && !warned_cfl && comm->me == 0) {
    error->warning(FLERR,
                   "Fix fluidbed/cfd: fluid CFL number {:.3g} > 0.5 with every*dt = {:.3g}: the explicit convection "
                   "may be unstable; reduce 'every' (unless particles much faster than the flow drive it: a DEM "
                   "blow-up, reduce timestep)",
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
