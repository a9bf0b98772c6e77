/* ----------------------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.

   compute fluidbed/shape: per-atom shape descriptors of spheres and ellipsoids, a thin adapter
   over core/geometry/ellipsoid.h. Columns (see doc/compute_fluidbed_shape.rst):
     1 d_v      volume-equivalent diameter
     2 AR       aspect ratio (polar/equatorial radius of a spheroid; 1 for spheres)
     3 Phi      Wadell sphericity
     4 theta    angle between the symmetry axis and the "axis" direction, degrees, [0,90]
     5 Phi_perp crosswise sphericity for a flow along "axis" (Hoelzer & Sommerfeld 2008)
     6 A_perp   area projected onto the plane normal to "axis"
     7 V        particle volume
------------------------------------------------------------------------- */

#include "compute_fluidbed_shape.h"

#include "atom.h"
#include "atom_vec_ellipsoid.h"
#include "error.h"
#include "fluidbed_rank_error.h"
#include "memory.h"
#include "update.h"

#include "geometry/ellipsoid.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
namespace geo = fluidbed::geometry;

static constexpr double RAD2DEG = 57.295779513082320876798;

ComputeFluidbedShape::ComputeFluidbedShape(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), shapes(lmp, "Compute fluidbed/shape")
{
  peratom_flag = 1;
  size_peratom_cols = NCOLS;
  axis[0] = axis[1] = 0.0;
  axis[2] = 1.0;

  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "axis") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Illegal compute fluidbed/shape command: missing value for 'axis'");
      const char *v = arg[iarg + 1];
      if (strcmp(v, "x") == 0 || strcmp(v, "y") == 0 || strcmp(v, "z") == 0) {
        axis[0] = axis[1] = axis[2] = 0.0;
        axis[v[0] - 'x'] = 1.0;
        iarg += 2;
      } else {
        if (iarg + 4 > narg)
          error->all(FLERR, "Illegal compute fluidbed/shape axis value '{}': expected x, y, z or three numbers", v);
        for (int k = 0; k < 3; k++) axis[k] = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
        const double len = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
        if (!(len > 0.0) || !std::isfinite(len))
          error->all(FLERR, "Illegal compute fluidbed/shape axis: vector must be non-zero and finite");
        for (double &a : axis) a /= len;
        iarg += 4;
      }
    } else {
      error->all(FLERR, "Illegal compute fluidbed/shape command: unknown keyword '{}'", arg[iarg]);
    }
  }
}

ComputeFluidbedShape::~ComputeFluidbedShape()
{
  memory->destroy(array_atom);
}

void ComputeFluidbedShape::init()
{
  shapes.require_sizes();
}

void ComputeFluidbedShape::compute_peratom()
{
  invoked_peratom = update->ntimestep;

  if (atom->nmax > nmax) {
    memory->destroy(array_atom);
    nmax = atom->nmax;
    memory->create(array_atom, nmax, NCOLS, "fluidbed/shape:array_atom");
  }

  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const geo::Vec3 dir{axis[0], axis[1], axis[2]};
  FluidbedRankError fail;

  for (int i = 0; i < nlocal; i++) {
    double *out = array_atom[i];
    for (int k = 0; k < NCOLS; k++) out[k] = 0.0;
    if (!(mask[i] & groupbit)) continue;

    geo::Ellipsoid e;
    geo::Quat q;
    if (!shapes.shape(i, e, q)) continue;  // point particle: all columns 0

    const geo::ShapeInvariants &inv = cache.get(e);
    const geo::Vec3 n_body = geo::lab_to_body(q, dir);
    const double aperp = geo::projected_area_body(e, n_body);
    out[COL_DV] = inv.equivalent_diameter;
    out[COL_AR] = inv.aspect_ratio;
    out[COL_SPHERICITY] = inv.sphericity;
    out[COL_THETA] = inv.sphere ? 0.0 : geo::angle_to_body_axis(n_body, inv.symmetry_axis) * RAD2DEG;
    out[COL_PHIPERP] = geo::crosswise_sphericity(inv.equivalent_diameter, aperp);
    out[COL_APERP] = aperp;
    out[COL_VOLUME] = inv.volume;
    // shapes beyond double precision (1e200: the volume overflows; 1e-200: it underflows to 0)
    bool finite = inv.volume > 0.0;
    for (int k = 0; k < NCOLS; k++) finite = finite && std::isfinite(out[k]);
    if (!finite) {
      fail.set(fmt::format("Compute fluidbed/shape {}: atom {} has semi-axes {} {} {} whose shape descriptors are "
                           "not finite in double precision (volume {}): check the shape / diameter values (units?)",
                           id, atom->tag[i], e.semi[0], e.semi[1], e.semi[2], inv.volume));
      for (int k = 0; k < NCOLS; k++) out[k] = 0.0;
    }
  }
  fail.raise(lmp, FLERR);
}

double ComputeFluidbedShape::memory_usage()
{
  return static_cast<double>(nmax) * NCOLS * sizeof(double);
}
