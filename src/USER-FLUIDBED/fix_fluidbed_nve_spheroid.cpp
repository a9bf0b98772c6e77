/* ----------------------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   fix fluidbed/nve/spheroid (see the header and doc/fix_fluidbed_nve_spheroid.rst).
------------------------------------------------------------------------- */

#include "fix_fluidbed_nve_spheroid.h"

#include "atom.h"
#include "atom_vec_ellipsoid.h"
#include "error.h"
#include "math_extra.h"
#include "update.h"

#include "models/rigid_rotation.h"

#include <cstring>

using namespace LAMMPS_NS;
namespace fm = fluidbed::models;

static const char *const STYLE = "Fix fluidbed/nve/spheroid";
static constexpr double INERTIA = 0.2;  // moment of inertia prefactor of a solid ellipsoid

FixFluidbedNVESpheroid::FixFluidbedNVESpheroid(LAMMPS *lmp, int narg, char **arg) :
    FixNVE(lmp, 3, arg), exact(true), avec(nullptr)
{
  // FixNVE reads exactly "fix ID group style": the keywords are ours
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "rotation") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: rotation needs a value: exact or richardson", STYLE);
      if (strcmp(arg[iarg + 1], "exact") == 0) exact = true;
      else if (strcmp(arg[iarg + 1], "richardson") == 0) exact = false;
      else error->all(FLERR, "{}: rotation {} must be 'exact' or 'richardson'", STYLE, arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "{}: unknown keyword {}", STYLE, arg[iarg]);
    }
  }
}

void FixFluidbedNVESpheroid::init()
{
  avec = dynamic_cast<AtomVecEllipsoid *>(atom->style_match("ellipsoid"));
  if (!avec) error->all(FLERR, "{} requires atom style ellipsoid", STYLE);
  const int *ellipsoid = atom->ellipsoid;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if ((mask[i] & groupbit) && ellipsoid[i] < 0)
      error->one(FLERR, "{}: atom {} has no ellipsoid shape (point particles cannot rotate)", STYLE,
                 atom->tag[i]);
  FixNVE::init();
}

// the half kick of every atom of the group: v by the force, L by the torque (both stages of the step)
void FixFluidbedNVESpheroid::half_kick(int nlocal)
{
  double **v = atom->v, **f = atom->f, **angmom = atom->angmom, **torque = atom->torque;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / rmass[i];
    for (int d = 0; d < 3; d++) {
      v[i][d] += dtfm * f[i][d];
      angmom[i][d] += dtf * torque[i][d];
    }
  }
}

int FixFluidbedNVESpheroid::integrated_atoms() const
{
  return igroup == atom->firstgroup ? atom->nfirst : atom->nlocal;
}

void FixFluidbedNVESpheroid::initial_integrate(int /*vflag*/)
{
  const int nlocal = integrated_atoms();
  half_kick(nlocal);
  AtomVecEllipsoid::Bonus *bonus = avec->bonus;
  const int *ellipsoid = atom->ellipsoid;
  double **x = atom->x, **v = atom->v, **angmom = atom->angmom;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const double dtq = 0.5 * dtv;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int d = 0; d < 3; d++) x[i][d] += dtv * v[i][d];  // drift
    double *shape = bonus[ellipsoid[i]].shape;
    double *quat = bonus[ellipsoid[i]].quat;
    if (exact) {
      const fm::SymmetricTop top = fm::symmetric_top(shape, rmass[i]);
      if (top.axisymmetric) {  // the exact free rotation over dt with the half-kicked L
        fm::rotate_free_symmetric_top(top, angmom[i], dtv, quat);
        continue;
      }
    }
    // triaxial (or rotation richardson): fix nve/asphere's update
    double inertia[3], omega[3];
    inertia[0] = INERTIA * rmass[i] * (shape[1] * shape[1] + shape[2] * shape[2]);
    inertia[1] = INERTIA * rmass[i] * (shape[0] * shape[0] + shape[2] * shape[2]);
    inertia[2] = INERTIA * rmass[i] * (shape[0] * shape[0] + shape[1] * shape[1]);
    MathExtra::mq_to_omega(angmom[i], quat, inertia, omega);
    MathExtra::richardson(quat, angmom[i], omega, inertia, dtq);
  }
}

void FixFluidbedNVESpheroid::final_integrate()
{
  half_kick(integrated_atoms());
}
