/* ----------------------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   fix fluidbed/wall/ellipsoid: planar walls, Hertz-Mindlin contact of thesis Table 4-1 through
   the same core model as pair fluidbed/hertz/ellipsoid (R* from the particle's curvature alone,
   m_ij = m_i). The tangential history with each wall is a per-atom array that migrates with the
   atoms and is written to restart files.
------------------------------------------------------------------------- */

#include "fix_fluidbed_wall_ellipsoid.h"

#include "atom.h"
#include "atom_vec_ellipsoid.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

#include "fluidbed_particle_geometry.h"

#include "contact/model_options.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
namespace ct = fluidbed::contact;

static const char *const STYLE = "fix fluidbed/wall/ellipsoid";

/* ----------------------------------------------------------------------
   fix ID group fluidbed/wall/ellipsoid E v nu v mu_s v c_n v c_t v mu_r v
       [damping_prefactor 8|6] [tangential langston|mindlin] [lever contact|lammps]
       [xplane lo hi] [yplane lo hi] [zplane lo hi]      (lo or hi may be NULL)
------------------------------------------------------------------------- */

FixFluidbedWallEllipsoid::FixFluidbedWallEllipsoid(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), avec(nullptr), shapes(lmp, STYLE), sphere_style(false), nvalues(0), history(nullptr), wallforce(nullptr), force_reduced(0),
    max_bound(0.0), bound_build(-1)
{
  ct::ModelOptions options;
  bool given[ct::kNumCoefficients] = {false, false, false, false, false, false};
  for (int iarg = 3; iarg < narg; iarg++) {
    const std::string key = arg[iarg];
    if (key == "xplane" || key == "yplane" || key == "zplane") {
      if (iarg + 2 >= narg)
        error->all(FLERR, "Illegal {} command: {} needs two values (lo hi, NULL to omit one)",
                   STYLE, key);
      const int axis = key[0] - 'x';
      for (int side = 0; side < 2; side++) {
        const char *value = arg[iarg + 1 + side];
        if (strcmp(value, "NULL") == 0) continue;
        Wall w;
        w.axis = axis;
        w.coord = utils::numeric(FLERR, value, false, lmp);
        w.inward = side == 0 ? 1.0 : -1.0;
        walls.push_back(w);
      }
      if (strcmp(arg[iarg + 1], "NULL") != 0 && strcmp(arg[iarg + 2], "NULL") != 0 &&
          !(walls[walls.size() - 2].coord < walls.back().coord))
        error->all(FLERR, "Illegal {} command: {} lo {} must be below hi {} (the particles are between the walls)",
                   STYLE, key, arg[iarg + 1], arg[iarg + 2]);
      iarg += 2;
      continue;
    }
    if (iarg + 1 >= narg)
      error->all(FLERR, "Illegal {} command: missing value for keyword '{}'", STYLE, key);
    if (double *slot = ct::coefficient_by_name(coeff, key)) {
      *slot = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      for (int k = 0; k < ct::kNumCoefficients; k++)
        if (key == ct::kCoefficientNames[k]) given[k] = true;
      iarg++;
      continue;
    }
    std::string message;
    if (ct::parse_model_option(key, arg[iarg + 1], options, message)) {
      if (!message.empty()) error->all(FLERR, "Illegal {} command: {}", STYLE, message);
      iarg++;
      continue;
    }
    error->all(FLERR, "Illegal {} command: unknown keyword '{}'", STYLE, key);
  }
  for (int k = 0; k < ct::kNumCoefficients; k++)
    if (!given[k])
      error->all(FLERR, "Illegal {} command: missing coefficient '{}'", STYLE,
                 ct::kCoefficientNames[k]);
  if (const char *bad = ct::invalid_coefficient(coeff))
    error->all(FLERR, "Illegal {} command: invalid value of '{}' (E > 0, 0 <= nu < 0.5, others >= 0)",
               STYLE, bad);
  if (walls.empty())
    error->all(FLERR, "Illegal {} command: no wall given (xplane, yplane or zplane)", STYLE);
  model = ct::HertzMindlinModel(options);

  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  peratom_flag = 1;  // the wall force on each atom (used by compute fluidbed/forces)
  size_peratom_cols = 3;
  peratom_freq = 1;
  restart_peratom = 1;
  create_attribute = 1;  // atoms created later (create_atoms, fix pour, fix deposit) start without history
  force_local[0] = force_local[1] = force_local[2] = 0.0;
  force_total[0] = force_total[1] = force_total[2] = 0.0;

  nvalues = ct::kTangentialHistorySize * static_cast<int>(walls.size());
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++) set_arrays(i);
}

/* ---------------------------------------------------------------------- */

FixFluidbedWallEllipsoid::~FixFluidbedWallEllipsoid()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(history);
  memory->destroy(wallforce);
}

int FixFluidbedWallEllipsoid::setmask()
{
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixFluidbedWallEllipsoid::init()
{
  shapes.refresh();
  avec = fluidbed_atoms::ellipsoid_style(atom);
  sphere_style = avec == nullptr;
  if (sphere_style && !fluidbed_atoms::sphere_style_usable(atom))
    error->all(FLERR, "{} requires atom_style ellipsoid or sphere", STYLE);
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "{} does not support run_style respa (its forces would not be applied)", STYLE);
  for (const Wall &w : walls)
    if (domain->periodicity[w.axis])
      error->all(FLERR, "{}: a {}plane wall in the periodic direction {} is not meaningful", STYLE, "xyz"[w.axis],
                 "xyz"[w.axis]);
  constants = ct::model_constants(coeff);
}

void FixFluidbedWallEllipsoid::setup(int vflag)
{
  bound_build = -1;  // shapes may have changed between runs
  post_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixFluidbedWallEllipsoid::update_max_bound()
{
  int *mask = atom->mask;
  double bound = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (!sphere_style && atom->ellipsoid[i] < 0)
      error->one(FLERR, "{}: atom {} has no ellipsoid shape", STYLE, atom->tag[i]);
    bound = MAX(bound, shapes.bounding_radius(i));
  }
  max_bound = bound;
  bound_build = neighbor->ncalls;
}

/* ---------------------------------------------------------------------- */

void FixFluidbedWallEllipsoid::post_force(int /*vflag*/)
{
  const bool update_history = update->setupflag == 0;
  const double dt = update->dt;
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **torque = atom->torque;
  double **angmom = atom->angmom;
  double *rmass = atom->rmass;
  int *ellipsoid = atom->ellipsoid;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  force_local[0] = force_local[1] = force_local[2] = 0.0;
  force_reduced = 0;

  for (int i = 0; i < nlocal; i++) wallforce[i][0] = wallforce[i][1] = wallforce[i][2] = 0.0;
  if (bound_build != neighbor->ncalls) update_max_bound();
  const int nwalls = static_cast<int>(walls.size());
  // the tangential sub-model is a compile-time policy of the loop, picked here once
  ct::with_tangential(model.options().tangential, [&](auto tangential) {
    using T = decltype(tangential);
    (void) tangential;
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      // cheap test first: farther than the largest semi-axis of all atoms from every wall
      int near = 0;
      for (int w = 0; w < nwalls; w++) {
        double *h = &history[i][ct::kTangentialHistorySize * w];
        if (walls[w].inward * (x[i][walls[w].axis] - walls[w].coord) >= max_bound) {
          if (h[0] != 0.0 || h[1] != 0.0 || h[2] != 0.0) h[0] = h[1] = h[2] = 0.0;
        } else {
          near = 1;
        }
      }
      if (!near) continue;
      const AtomVecEllipsoid::Bonus *b = nullptr;
      ct::EllipsoidPose pose;
      bool omega_known = false;
      double omega[3] = {0.0, 0.0, 0.0};
      if (sphere_style) {
        const double r = atom->radius[i];
        pose = ct::EllipsoidPose{{x[i][0], x[i][1], x[i][2]}, {r, r, r}, {1.0, 0.0, 0.0, 0.0}};
        for (int k = 0; k < 3; k++) omega[k] = atom->omega[i][k];
        omega_known = true;
      } else {
        if (ellipsoid[i] < 0) error->one(FLERR, "{}: atom {} has no ellipsoid shape", STYLE, atom->tag[i]);
        b = &avec->bonus[ellipsoid[i]];
        pose = fluidbed_atoms::pose(*b, x[i]);
      }
      const double bound = MAX(pose.semi[0], MAX(pose.semi[1], pose.semi[2]));
      for (int w = 0; w < nwalls; w++) {
        double *h = &history[i][ct::kTangentialHistorySize * w];
        if (walls[w].inward * (x[i][walls[w].axis] - walls[w].coord) >= bound) {  // bounding sphere clear
          h[0] = h[1] = h[2] = 0.0;
          continue;
        }
        ct::Vec3 point{0.0, 0.0, 0.0}, normal{0.0, 0.0, 0.0};
        point[walls[w].axis] = walls[w].coord;
        normal[walls[w].axis] = walls[w].inward;
        const ct::ContactGeometry g = detector.detect_plane(pose, point, normal);
        if (!g.touching) {
          h[0] = h[1] = h[2] = 0.0;
          continue;
        }
        if (!omega_known) {
          fluidbed_atoms::angular_velocity(*b, rmass[i], angmom[i], omega);
          omega_known = true;
        }
        ct::ContactKinematics kin;
        kin.wall = true;
        kin.meff = rmass[i];
        for (int k = 0; k < 3; k++) {
          kin.x_i[k] = x[i][k];
          kin.v_i[k] = v[i][k];
          kin.omega_i[k] = omega[k];
        }
        const ct::ContactForces out = model.evaluate_with<T>(g, kin, constants, dt, h, update_history);
        for (int k = 0; k < 3; k++) {
          f[i][k] += out.force_i[k];
          wallforce[i][k] += out.force_i[k];
          torque[i][k] += out.torque_i[k];
          force_local[k] -= out.force_i[k];  // reaction on the wall
        }
      }
    }
  });
}

/* ---------------------------------------------------------------------- */

double FixFluidbedWallEllipsoid::compute_vector(int n)
{
  if (!force_reduced) {
    MPI_Allreduce(force_local, force_total, 3, MPI_DOUBLE, MPI_SUM, world);
    force_reduced = 1;
  }
  return force_total[n];
}

/* ---------------------------------------------------------------------- */

double FixFluidbedWallEllipsoid::memory_usage()
{
  return (double) atom->nmax * (nvalues + 3) * sizeof(double);
}

void FixFluidbedWallEllipsoid::grow_arrays(int nmax)
{
  memory->grow(history, nmax, MAX(nvalues, 1), "fix_fluidbed_wall_ellipsoid:history");
  memory->grow(wallforce, nmax, 3, "fix_fluidbed_wall_ellipsoid:wallforce");
  array_atom = wallforce;
}

void FixFluidbedWallEllipsoid::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < nvalues; k++) history[j][k] = history[i][k];
  for (int k = 0; k < 3; k++) wallforce[j][k] = wallforce[i][k];
}

void FixFluidbedWallEllipsoid::set_arrays(int i)
{
  for (int k = 0; k < nvalues; k++) history[i][k] = 0.0;
  for (int k = 0; k < 3; k++) wallforce[i][k] = 0.0;
}

int FixFluidbedWallEllipsoid::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < nvalues; k++) buf[k] = history[i][k];
  return nvalues;
}

int FixFluidbedWallEllipsoid::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < nvalues; k++) history[nlocal][k] = buf[k];
  return nvalues;
}

int FixFluidbedWallEllipsoid::pack_restart(int i, double *buf)
{
  buf[0] = nvalues + 1;
  for (int k = 0; k < nvalues; k++) buf[k + 1] = history[i][k];
  return nvalues + 1;
}

void FixFluidbedWallEllipsoid::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int stored = static_cast<int>(extra[nlocal][m]) - 1;
  if (stored != nvalues)
    error->one(FLERR, "{}: restart file has {} history values per atom, this fix needs {} "
               "(the walls must be the same as when the restart was written)", STYLE, stored, nvalues);
  m++;
  for (int k = 0; k < nvalues; k++) history[nlocal][k] = extra[nlocal][m++];
}

int FixFluidbedWallEllipsoid::size_restart(int /*nlocal*/)
{
  return nvalues + 1;
}

int FixFluidbedWallEllipsoid::maxsize_restart()
{
  return nvalues + 1;
}
