/* ----------------------------------------------------------------------
   USER-FLUIDBED: fix fluidbed/drag (see doc/fix_fluidbed_drag.rst)

   Drag f_d = K (u - v) and pressure-gradient force f_pg = -V grad p on every coupled particle, every step,
   with the fluid fields of fix fluidbed/cfd interpolated to the particle and any drag law of core/drag
   (selected by name, options as key/value). It also drives the coupling: on a coupling step it lets the
   grid deposit the particles, evaluates K_i in the pre-solve fluid, hands K_i to the grid (implicit drag)
   and applies K_i (u_new - v) -- so the fluid receives exactly minus what the particles receive.
   Between coupling steps (default 'update coupling') each particle keeps K_i and the fluid fields
   interpolated to it at the coupling step, and the force K_i (u - v) - V grad p follows its current
   velocity; 'update every' re-interpolates the fields at the current position and re-evaluates the law
   every step. The per-particle coupling state migrates with the atoms and is written to restart files, so
   that a restarted run repeats the uninterrupted one.
------------------------------------------------------------------------- */

#include "fix_fluidbed_drag.h"

#include "fix_fluidbed_cfd.h"

#include "drag/pressure_gradient_force.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
namespace geo = fluidbed::geometry;
namespace drg = fluidbed::drag;

enum { C_FDX, C_FDY, C_FDZ, C_FPGX, C_FPGY, C_FPGZ, C_RE, C_EPS, C_SLIPX, C_SLIPY, C_SLIPZ, C_K, C_CD, NCOLS };
enum { T_FDX, T_FDY, T_FDZ, T_FPGX, T_FPGY, T_FPGZ, T_BUOY, T_N, NTOT };
// per-atom coupling state (persistent): K < 0 marks "not set yet"
enum { S_K, S_EPS, S_UX, S_UY, S_UZ, S_GX, S_GY, S_GZ, S_RE, S_CD, S_VOL, NSTATE };


/* ---------------------------------------------------------------------- */

FixFluidbedDrag::FixFluidbedDrag(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), cfd(nullptr), species(lmp, "Fix fluidbed/drag", FluidbedSpeciesMap::Wording::Drag),
    shapes(lmp, "Fix fluidbed/drag"), update_every(0), stability_reported(0), pstate(nullptr), fluidforce(nullptr),
    nmax_out(0), ilevel_respa(0)
{
  if (narg < 5) error->all(FLERR, "Illegal fix fluidbed/drag command: need the fluidbed/cfd fix ID and a law");
  cfd_id = arg[3];
  law_name = arg[4];
  int iarg = 5;
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "option") {
      if (iarg + 2 >= narg) error->all(FLERR, "Fix fluidbed/drag: option needs a key and a value");
      law_options[arg[iarg + 1]] = arg[iarg + 2];
      iarg += 3;
    } else if (kw == "species") {
      iarg = species.parse(narg, arg, iarg, [](const char *w) {
        return strcmp(w, "option") == 0 || strcmp(w, "species") == 0 || strcmp(w, "update") == 0 ||
            strcmp(w, "uncoupled") == 0 || strcmp(w, "empty") == 0;
      });
    } else if (kw == "empty") {
      iarg = species.parse_empty(narg, arg, iarg);
    } else if (kw == "update") {
      if (iarg + 1 >= narg) error->all(FLERR, "Fix fluidbed/drag: update needs 'coupling' or 'every'");
      const std::string u = arg[iarg + 1];
      if (u == "coupling") update_every = 0;
      else if (u == "every") update_every = 1;
      else error->all(FLERR, "Fix fluidbed/drag: update {} must be 'coupling' or 'every'", u);
      iarg += 2;
    } else if (kw == "uncoupled") {
      if (iarg + 1 >= narg) error->all(FLERR, "Fix fluidbed/drag: uncoupled needs 'yes' or 'no'");
      const std::string u = arg[iarg + 1];
      if (u == "yes") allow_uncoupled = 1;
      else if (u == "no") allow_uncoupled = 0;
      else error->all(FLERR, "Fix fluidbed/drag: uncoupled {} must be 'yes' or 'no'", u);
      iarg += 2;
    } else {
      error->all(FLERR, "Illegal fix fluidbed/drag command: unknown keyword {}", kw);
    }
  }
  species.use_types_default();  // default: one species per atom type
  try {
    law = drg::make_drag_law(law_name, law_options);
  } catch (drg::DragError &e) {
    error->all(FLERR, "Fix fluidbed/drag: {}", e.what());
  }
  // the lengthwise sphericity (8 projected areas per particle) is computed only for laws that read it
  need_lengthwise = law->reads_lengthwise_sphericity();

  vector_flag = 1;
  size_vector = NTOT;
  extvector = 1;
  global_freq = 1;
  peratom_flag = 1;
  size_peratom_cols = NCOLS;
  peratom_freq = 1;
  restart_peratom = 1;
  create_attribute = 1;
  for (int k = 0; k < 8; k++) totals[k] = local_totals[k] = 0.0;
  totals_step = -1;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixFluidbedDrag::~FixFluidbedDrag()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(pstate);
  memory->destroy(fluidforce);
  const int ic = modify->find_fix(cfd_id);
  if (ic >= 0 && cfd == dynamic_cast<FixFluidbedCFD *>(modify->fix[ic])) cfd->detach(this);
}

void FixFluidbedDrag::post_constructor()
{
  const int ic = modify->find_fix(cfd_id);
  if (ic < 0) error->all(FLERR, "Fix fluidbed/drag: fix fluidbed/cfd {} does not exist", cfd_id);
  cfd = dynamic_cast<FixFluidbedCFD *>(modify->fix[ic]);
  if (!cfd) error->all(FLERR, "Fix fluidbed/drag: fix {} is not a fix fluidbed/cfd", cfd_id);
  cfd->attach(this);
}

int FixFluidbedDrag::setmask()
{
  return POST_FORCE;
}

void FixFluidbedDrag::init()
{
  const int ic = modify->find_fix(cfd_id);
  if (ic < 0) error->all(FLERR, "Fix fluidbed/drag: fix fluidbed/cfd {} does not exist", cfd_id);
  cfd = dynamic_cast<FixFluidbedCFD *>(modify->fix[ic]);
  if (!cfd) error->all(FLERR, "Fix fluidbed/drag: fix {} is not a fix fluidbed/cfd", cfd_id);
  cfd->attach(this);
  shapes.require_sizes();
  if (!atom->rmass_flag) error->all(FLERR, "Fix fluidbed/drag requires per-atom mass (rmass)");
  if (strstr(update->integrate_style, "respa")) error->all(FLERR, "Fix fluidbed/drag does not support run_style respa");
  species.check_populated(groupbit, group->names[igroup]);
  check_coverage();
}

// every particle of the group is in a species (or 'uncoupled yes' says some are not), in one species only
// (species groups), and coupled by this fix only (one fluid grid and one drag fix per particle)
void FixFluidbedDrag::check_coverage()
{
  const int *mask = atom->mask;
  std::vector<FixFluidbedDrag *> others;
  for (int k = 0; k < modify->nfix; k++) {
    auto *d = dynamic_cast<FixFluidbedDrag *>(modify->fix[k]);
    if (d && d != this) others.push_back(d);
  }
  // counts: uncoupled, in two species groups, coupled by another drag fix; the first atom of each
  double cnt[3] = {0, 0, 0}, all[3] = {0, 0, 0};
  tagint first[3] = {0, 0, 0};
  int other_index = -1;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int s = species_of(i);
    int c = -1;
    if (s < 0) c = 0;
    if (species.in_two(i, s)) c = 1;
    if (c >= 0 && (c == 1 || !allow_uncoupled)) {
      if (cnt[c] == 0) first[c] = atom->tag[i];
      cnt[c] += 1.0;
    }
    if (s >= 0)
      for (std::size_t q = 0; q < others.size(); q++)
        if (others[q]->species_of(i) >= 0) {
          if (cnt[2] == 0) first[2] = atom->tag[i];
          cnt[2] += 1.0;
          if (other_index < 0) other_index = int(q);
          break;
        }
  }
  MPI_Allreduce(cnt, all, 3, MPI_DOUBLE, MPI_SUM, world);
  tagint firstall[3];
  for (int c = 0; c < 3; c++) {
    tagint mine = cnt[c] > 0 ? first[c] : MAXTAGINT;
    MPI_Allreduce(&mine, &firstall[c], 1, MPI_LMP_TAGINT, MPI_MIN, world);
  }
  int oth = other_index, othall = -1;
  MPI_Allreduce(&oth, &othall, 1, MPI_INT, MPI_MAX, world);
  if (all[0] > 0)
    error->all(FLERR,
               "Fix fluidbed/drag {}: {:.0f} particles of group {} (e.g. atom {}) are in no species, so they would "
               "feel no fluid force and be missing from the porosity: add their {} to 'species', or say "
               "'uncoupled yes' to leave them uncoupled", id, all[0], group->names[igroup], firstall[0],
               species.by_group() ? "groups" : "types");
  if (all[1] > 0)
    error->all(FLERR, "Fix fluidbed/drag {}: {:.0f} particles (e.g. atom {}) are in two species groups: the species "
               "groups must not overlap", id, all[1], firstall[1]);
  if (all[2] > 0)
    error->all(FLERR,
               "Fix fluidbed/drag {}: {:.0f} particles (e.g. atom {}) are also coupled by fix fluidbed/drag {}: a "
               "particle may be coupled to one fluid grid by one drag fix only (its drag, buoyancy and volume "
               "would count twice)", id, all[2], firstall[2], othall >= 0 ? others[othall]->id : "?");
}

int FixFluidbedDrag::species_of(int i) const
{
  return (atom->mask[i] & groupbit) ? species.of(i) : -1;
}

double FixFluidbedDrag::coefficient(int i, const FluidbedLocalFluid &lf, const FluidbedParticleGeom &g, double *re,
                                    double *cd)
{
  const double *v = atom->v[i];
  const double slipv[3] = {lf.u[0] - v[0], lf.u[1] - v[1], lf.u[2] - v[2]};
  const double slip = std::sqrt(slipv[0] * slipv[0] + slipv[1] * slipv[1] + slipv[2] * slipv[2]);
  drg::Particle p;
  p.d_v = g.d_v;
  if (law->shape_aware()) {
    geo::Ellipsoid e;
    e.semi = {g.semi[0], g.semi[1], g.semi[2]};
    p.sphericity = g.sphericity;
    if (!g.sphere) {
      const geo::Vec3 n = slip > 0.0 ? geo::Vec3{slipv[0] / slip, slipv[1] / slip, slipv[2] / slip}
                                     : geo::Vec3{0.0, 0.0, 1.0};
      // body frame of the flow direction: R^T n
      const geo::Vec3 nb{g.rot[0] * n[0] + g.rot[3] * n[1] + g.rot[6] * n[2],
                         g.rot[1] * n[0] + g.rot[4] * n[1] + g.rot[7] * n[2],
                         g.rot[2] * n[0] + g.rot[5] * n[1] + g.rot[8] * n[2]};
      p.area_perp = geo::projected_area_body(e, nb);
      p.crosswise_sphericity = geo::crosswise_sphericity(g.d_v, p.area_perp);
      if (need_lengthwise) p.lengthwise_sphericity = geo::lengthwise_sphericity_body(e, nb);
    }
  }
  drg::Fluid f{cfd->fluid_density(), cfd->fluid_viscosity()};
  drg::Result r;
  try {
    r = law->evaluate(f, lf.mix, p, slip);
  } catch (drg::DragError &e) {
    rank_error.set(fmt::format("Fix fluidbed/drag: law {} failed for atom {}: {}", law_name, atom->tag[i], e.what()));
    r = drg::Result();
    r.K = 0.0;  // the run stops at the end of the caller's loop (rank_error.raise, collective)
  }
  if (!std::isfinite(r.K) || r.K < 0.0) {
    rank_error.set(fmt::format("Fix fluidbed/drag: law {} gave K = {} for atom {}", law_name, r.K, atom->tag[i]));
    r.K = 0.0;
  }
  if (re) *re = r.Re;
  if (cd) *cd = r.Cd;
  return r.K;
}

/* ---------------------------------------------------------------------- */

void FixFluidbedDrag::setup(int /*vflag*/)
{
  // porosity of the current configuration; no fluid step here (a restarted run continues exactly).
  // Particles with a stored coupling state keep it; new ones are coupled to the current fields.
  cfd->deposit_particles();
  sample_fields(true, true);
  apply_forces();
  check_stability();  // (in setup: printed before the thermo header)
}

void FixFluidbedDrag::post_force(int /*vflag*/)
{
  if (cfd->coupling_step(update->ntimestep)) {
    cfd->deposit_particles();
    // K_i in the pre-solve fluid, handed to the grid (implicit drag) and kept for the force
    FluidbedLocalFluid lf;
    FluidbedParticleGeom g;
    kbuf.assign(atom->nlocal, 0.0);
    for (int i = 0; i < atom->nlocal; i++) {
      pstate[i][S_K] = 0.0;
      if (species_of(i) < 0 || !cfd->local_fluid(i, atom->x[i], lf, true)) continue;
      geometry(i, g);
      pstate[i][S_K] = kbuf[i] = coefficient(i, lf, g, &pstate[i][S_RE], &pstate[i][S_CD]);
    }
    rank_error.raise(lmp, FLERR);
    cfd->solve_fluid(kbuf.data());
    sample_fields(true, false);  // the new fields at the particles, same weights
  } else if (update_every) {
    sample_fields(false, true);  // fields at the current positions, law re-evaluated
  }
  apply_forces();
}

void FixFluidbedDrag::check_stability()
{
  // Explicit particle drag between coupling steps, f = K (u - v) with v advanced by the DEM step, is stable
  // for dt K / m < 2; the fluid step N dt is bounded by the explicit convection (CFL 0.5 over N dt). Report
  // both once (and warn if the DEM step exceeds the shortest relaxation time m/K).
  double tau = std::numeric_limits<double>::max();
  for (int i = 0; i < atom->nlocal; i++)
    if (pstate[i][S_K] > 0.0) tau = std::min(tau, atom->rmass[i] / pstate[i][S_K]);
  double all = tau;
  MPI_Allreduce(&tau, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  if (all == std::numeric_limits<double>::max()) return;
  const double dt = update->dt;
  const int every = cfd->coupling_interval();
  const double cfl = cfd->last_cfl();
  // reported once per timestep (a later run with another timestep reports again); warned in every run
  if (stability_reported && dt != stability_dt) stability_reported = 0;
  stability_dt = dt;
  if (!stability_reported && comm->me == 0) {
    // the CFL of the last fluid step (none before the first): every <= N keeps it <= 0.5
    const std::string cfl_text =
        cfl > 0.0 ? fmt::format("; fluid CFL {:.3g} over every {} steps: every <= {} keeps CFL <= 0.5", cfl, every,
                                std::max(1, int(0.5 * every / cfl)))
                  : std::string();
    utils::logmesg(lmp,
                   "Fix fluidbed/drag {}: shortest particle relaxation time m/K = {:.3g} (DEM timestep {:.3g}, "
                   "stable below 2 m/K){}\n",
                   id, all, dt, cfl_text);
  }
  if (dt > all && comm->me == 0)
    error->warning(FLERR,
                   "Fix fluidbed/drag: the timestep {:.3g} exceeds the shortest particle relaxation time m/K = "
                   "{:.3g}: the explicit particle drag becomes unstable at dt > 2 m/K{}; reduce the timestep",
                   dt, all, dt > 2.0 * all ? " (it is unstable now: particles will be lost)" : "");
  stability_reported = 1;
}

void FixFluidbedDrag::sample_fields(bool cached_weights, bool new_coefficient)
{
  // store the fluid fields at each particle (and, if asked, a fresh K); on setup only unset particles
  FluidbedLocalFluid lf;
  FluidbedParticleGeom g;
  for (int i = 0; i < atom->nlocal; i++) {
    double *st = pstate[i];
    if (update->setupflag && st[S_K] >= 0.0) continue;
    if (species_of(i) < 0 || !cfd->local_fluid(i, atom->x[i], lf, cached_weights)) {
      // not coupled, or entrained above the outlet: no fluid force
      for (int k = 0; k < NSTATE; k++) st[k] = 0.0;
      continue;
    }
    st[S_EPS] = lf.eps;
    for (int m = 0; m < 3; m++) {
      st[S_UX + m] = lf.u[m];
      st[S_GX + m] = lf.gradp[m];
    }
    geometry(i, g);
    st[S_VOL] = g.volume;
    if (new_coefficient) st[S_K] = coefficient(i, lf, g, &st[S_RE], &st[S_CD]);
  }
  cfd->raise_errors();
  rank_error.raise(lmp, FLERR);
}

void FixFluidbedDrag::apply_forces()
{
  if (atom->nmax > nmax_out) grow_arrays(atom->nmax);
  double **v = atom->v, **f = atom->f;
  const double rhog = cfd->fluid_density() * cfd->gravity();
  double loc[NTOT] = {0, 0, 0, 0, 0, 0, 0, 0};
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    double *out = fluidforce[i];
    const double *st = pstate[i];
    for (int k = 0; k < NCOLS; k++) out[k] = 0.0;
    // coupled particles carry the state of their last sampling (the species and volume were checked then)
    if (!(mask[i] & groupbit) || !(st[S_EPS] > 0.0)) continue;
    const double K = st[S_K], volume = st[S_VOL];
    for (int m = 0; m < 3; m++) {
      const double slip = st[S_UX + m] - v[i][m];
      const double fd = K * slip, fpg = drg::pressure_gradient_force(volume, st[S_GX + m]);
      f[i][m] += fd + fpg;
      out[C_FDX + m] = fd;
      out[C_FPGX + m] = fpg;
      out[C_SLIPX + m] = slip;
      loc[T_FDX + m] += fd;
      loc[T_FPGX + m] += fpg;
    }
    out[C_RE] = st[S_RE];
    out[C_EPS] = st[S_EPS];
    out[C_K] = K;
    out[C_CD] = st[S_CD];
    loc[T_BUOY] += volume * rhog;
    loc[T_N] += 1.0;
  }
  for (int k = 0; k < NTOT; k++) local_totals[k] = loc[k];
  totals_step = -1;  // summed over ranks on demand (compute_vector)
}

double FixFluidbedDrag::compute_vector(int n)
{
  // (all ranks call compute_vector for thermo, variables and fix ave/*: one reduction per step)
  if (totals_step != update->ntimestep) {
    MPI_Allreduce(local_totals, totals, NTOT, MPI_DOUBLE, MPI_SUM, world);
    totals_step = update->ntimestep;
  }
  return totals[n];
}

/* ---------------------------------------------------------------------- per-atom state */

void FixFluidbedDrag::grow_arrays(int nmax)
{
  memory->grow(pstate, nmax, NSTATE, "fluidbed/drag:pstate");
  memory->grow(fluidforce, nmax, NCOLS, "fluidbed/drag:fluidforce");
  nmax_out = nmax;
  array_atom = fluidforce;
}

void FixFluidbedDrag::set_arrays(int i)
{
  for (int k = 0; k < NSTATE; k++) pstate[i][k] = 0.0;
  pstate[i][S_K] = -1.0;  // not coupled yet
  for (int k = 0; k < NCOLS; k++) fluidforce[i][k] = 0.0;
}

void FixFluidbedDrag::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < NSTATE; k++) pstate[j][k] = pstate[i][k];
  for (int k = 0; k < NCOLS; k++) fluidforce[j][k] = fluidforce[i][k];
}

int FixFluidbedDrag::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NSTATE; k++) buf[k] = pstate[i][k];
  return NSTATE;
}

int FixFluidbedDrag::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NSTATE; k++) pstate[nlocal][k] = buf[k];
  for (int k = 0; k < NCOLS; k++) fluidforce[nlocal][k] = 0.0;
  return NSTATE;
}

int FixFluidbedDrag::pack_restart(int i, double *buf)
{
  buf[0] = NSTATE + 1;  // number of values including this count (LAMMPS convention)
  for (int k = 0; k < NSTATE; k++) buf[1 + k] = pstate[i][k];
  return NSTATE + 1;
}

void FixFluidbedDrag::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  for (int k = 0; k < NSTATE; k++) pstate[nlocal][k] = extra[nlocal][m + 1 + k];
}

int FixFluidbedDrag::size_restart(int /*nlocal*/)
{
  return NSTATE + 1;
}

int FixFluidbedDrag::maxsize_restart()
{
  return NSTATE + 1;
}

double FixFluidbedDrag::memory_usage()
{
  return double(nmax_out) * (NSTATE + NCOLS) * sizeof(double);
}
