/* ----------------------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   The particle geometry of the coupling side (fluidbed_particle_geometry.h).
------------------------------------------------------------------------- */

#include "fluidbed_particle_geometry.h"

#include "atom.h"
#include "atom_vec_ellipsoid.h"
#include "error.h"
#include "math_extra.h"

#include <cmath>

using namespace LAMMPS_NS;
namespace geo = fluidbed::geometry;

static constexpr double MY_PI = 3.14159265358979323846;

FluidbedParticleGeometry::FluidbedParticleGeometry(LAMMPS *lmp, const std::string &style) :
    Pointers(lmp), style_(style), avec_ellipsoid_(nullptr)
{
  find_style();
}

void FluidbedParticleGeometry::find_style()
{
  avec_ellipsoid_ = fluidbed_atoms::ellipsoid_style(atom);
}

void FluidbedParticleGeometry::require_sizes(const char *purpose)
{
  find_style();
  if (!avec_ellipsoid_ && !atom->radius_flag)
    error->all(FLERR, "{} requires atom style sphere or ellipsoid (or a hybrid of them){}", style_, purpose);
}

void FluidbedParticleGeometry::geometry(int i, FluidbedParticleGeom &g)
{
  geo::Ellipsoid e;
  geo::Quat q{1.0, 0.0, 0.0, 0.0};
  const int *ell = avec_ellipsoid_ ? atom->ellipsoid : nullptr;
  if (ell && ell[i] >= 0) {
    const AtomVecEllipsoid::Bonus &b = avec_ellipsoid_->bonus[ell[i]];
    e.semi = {b.shape[0], b.shape[1], b.shape[2]};
    q = {b.quat[0], b.quat[1], b.quat[2], b.quat[3]};
    double m[3][3];
    MathExtra::quat_to_mat(b.quat, m);
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 3; c++) g.rot[3 * r + c] = m[r][c];
  } else if (atom->radius_flag && atom->radius[i] > 0.0) {
    // sphere: closed forms, no shape lookup (this runs for every particle every step)
    const double r = atom->radius[i];
    for (int k = 0; k < 3; k++) g.semi[k] = r;
    for (int k = 0; k < 9; k++) g.rot[k] = (k % 4 == 0) ? 1.0 : 0.0;
    g.volume = 4.0 / 3.0 * MY_PI * r * r * r;
    g.d_v = g.d_p_vertical = 2.0 * r;
    g.sphere = true;
    return;
  } else {
    error->one(FLERR, "{}: atom {} has no size (point particle)", style_, atom->tag[i]);
  }
  const geo::ShapeInvariants &inv = shape_cache_.get(e);
  for (int k = 0; k < 3; k++) g.semi[k] = e.semi[k];
  g.volume = inv.volume;
  g.d_v = inv.equivalent_diameter;
  g.sphere = inv.sphere;
  g.sphericity = inv.sphericity;
  if (inv.sphere) {
    g.d_p_vertical = g.d_v;
  } else {
    const double a = geo::projected_area_body(e, geo::lab_to_body(q, {0.0, 0.0, 1.0}));
    g.d_p_vertical = std::sqrt(4.0 * a / MY_PI);
  }
}

bool FluidbedParticleGeometry::shape(int i, geo::Ellipsoid &e, geo::Quat &q) const
{
  q = {1.0, 0.0, 0.0, 0.0};
  if (avec_ellipsoid_ && atom->ellipsoid[i] >= 0) {
    const AtomVecEllipsoid::Bonus &b = avec_ellipsoid_->bonus[atom->ellipsoid[i]];
    e.semi = {b.shape[0], b.shape[1], b.shape[2]};
    q = {b.quat[0], b.quat[1], b.quat[2], b.quat[3]};
    return true;
  }
  if (atom->radius_flag && atom->radius[i] > 0.0) {
    e.semi = {atom->radius[i], atom->radius[i], atom->radius[i]};
    return true;
  }
  return false;
}

// the sizes below read the atom through shape(): 0 for a point particle
double FluidbedParticleGeometry::volume(int i) const
{
  geo::Ellipsoid e;
  geo::Quat q;
  return shape(i, e, q) ? geo::volume(e) : 0.0;
}

double FluidbedParticleGeometry::smallest_semi_axis(int i) const
{
  geo::Ellipsoid e;
  geo::Quat q;
  return shape(i, e, q) ? std::min(e.semi[0], std::min(e.semi[1], e.semi[2])) : 0.0;
}

double FluidbedParticleGeometry::bounding_radius(int i) const
{
  geo::Ellipsoid e;
  geo::Quat q;
  return shape(i, e, q) ? std::max(e.semi[0], std::max(e.semi[1], e.semi[2])) : 0.0;
}
