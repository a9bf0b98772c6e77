/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   The one reader of LAMMPS' particle geometry for every style of the package: radius (atom_style
   sphere) or semi-axes and orientation (atom_style ellipsoid) of an atom.
   - FluidbedParticleGeometry, for the coupling side and the analysis (fix fluidbed/cfd, fix
     fluidbed/drag, compute fluidbed/mixing, fluidbed/segregation, fluidbed/shape) and the per-atom
     sizes of the contact styles: shape, volume, bounding radius, smallest semi-axis, and the full
     coupling geometry (volume, diameters, rotation of core/geometry/ellipsoid.h);
   - namespace fluidbed_atoms, the contact styles' per-contact accessors (pair fluidbed/hertz/ellipsoid,
     fix fluidbed/wall/ellipsoid): the atom styles they accept, the pose of an ellipsoid and its angular
     velocity (atom_style ellipsoid stores the angular momentum, not omega).
------------------------------------------------------------------------- */

#ifndef LMP_FLUIDBED_PARTICLE_GEOMETRY_H
#define LMP_FLUIDBED_PARTICLE_GEOMETRY_H

#include "atom.h"
#include "atom_vec_ellipsoid.h"
#include "math_extra.h"
#include "pointers.h"

#include "fluidbed_coupling.h"
#include "contact/ellipsoid_contact.h"
#include "geometry/ellipsoid.h"

#include <algorithm>
#include <string>

namespace LAMMPS_NS {

class FluidbedParticleGeometry : protected Pointers {
 public:
  // style: the style as it starts every message ("Fix fluidbed/drag")
  FluidbedParticleGeometry(class LAMMPS *lmp, const std::string &style);
  // the atom style gives particle sizes (sphere or ellipsoid, or a hybrid of them); else an error whose
  // text ends with purpose (e.g. " for the particle volumes")
  void require_sizes(const char *purpose = "");
  // full coupling geometry of local atom i; an atom without size is an error (error->one)
  void geometry(int i, FluidbedParticleGeom &g);
  double volume(int i) const;          // 4/3 pi a b c (ellipsoid), 4/3 pi r^3 (sphere), 0 (point)
  double bounding_radius(int i) const;  // largest semi-axis or radius, 0 (point)
  double smallest_semi_axis(int i) const;  // smallest semi-axis or radius, 0 (point)
  // semi-axes and orientation of atom i (a sphere: radius, identity); false for a point particle
  bool shape(int i, fluidbed::geometry::Ellipsoid &e, fluidbed::geometry::Quat &q) const;
  // look the atom style up again (init of a style: the atom style may have changed since construction)
  void refresh() { find_style(); }
  bool ellipsoid_style() const { return avec_ellipsoid_ != nullptr; }

 private:
  std::string style_;
  class AtomVecEllipsoid *avec_ellipsoid_;
  fluidbed::geometry::ShapeInvariantsCache shape_cache_;
  void find_style();
};

// The contact styles' per-contact accessors (their hot loops read the bonus data of atom_style
// ellipsoid directly, through these).
namespace fluidbed_atoms {

// The atom styles the contact styles accept: atom_style ellipsoid (spheres: equal shape values), whose
// atom vector this returns, or else (nullptr) a bed of spheres with radius and omega (atom_style
// sphere, fix nve/sphere), usable if sphere_style_usable().
inline AtomVecEllipsoid *ellipsoid_style(Atom *atom)
{
  auto *avec = dynamic_cast<AtomVecEllipsoid *>(atom->style_match("ellipsoid"));
  return (avec && atom->ellipsoid_flag) ? avec : nullptr;
}
inline bool sphere_style_usable(const Atom *atom)
{
  return atom->radius_flag && atom->omega_flag && atom->rmass_flag && atom->torque_flag;
}

inline fluidbed::contact::EllipsoidPose pose(const AtomVecEllipsoid::Bonus &b, const double *x)
{
  fluidbed::contact::EllipsoidPose p;
  for (int k = 0; k < 3; k++) {
    p.centre[k] = x[k];
    p.semi[k] = b.shape[k];
  }
  for (int k = 0; k < 4; k++) p.quat[k] = b.quat[k];
  return p;
}

// omega = R diag(1/I) R^T L with the principal moments of a solid ellipsoid,
// I_x = m (b^2 + c^2) / 5 etc. (as fix nve/asphere).
inline void angular_velocity(const AtomVecEllipsoid::Bonus &b, double mass, double *angmom,
                             double *omega)
{
  const double *s = b.shape;
  if (s[0] == s[1] && s[1] == s[2]) {  // sphere: isotropic inertia 2/5 m r^2, no rotation needed
    const double inverse = 1.0 / (0.4 * mass * s[0] * s[0]);
    for (int k = 0; k < 3; k++) omega[k] = angmom[k] * inverse;
    return;
  }
  double moments[3];
  moments[0] = 0.2 * mass * (s[1] * s[1] + s[2] * s[2]);
  moments[1] = 0.2 * mass * (s[0] * s[0] + s[2] * s[2]);
  moments[2] = 0.2 * mass * (s[0] * s[0] + s[1] * s[1]);
  double q[4] = {b.quat[0], b.quat[1], b.quat[2], b.quat[3]};
  MathExtra::mq_to_omega(angmom, q, moments, omega);
}

// The same with the rotation matrix R (row-major, body -> lab) of the particle already computed:
// omega = R (R^T L / I), the operations of MathExtra::mq_to_omega.
inline void angular_velocity(const AtomVecEllipsoid::Bonus &b, double mass, const double *angmom,
                             const double *rot, double *omega)
{
  const double *s = b.shape;
  const double moments[3] = {0.2 * mass * (s[1] * s[1] + s[2] * s[2]),
                             0.2 * mass * (s[0] * s[0] + s[2] * s[2]),
                             0.2 * mass * (s[0] * s[0] + s[1] * s[1])};
  double wbody[3];
  for (int k = 0; k < 3; k++) {
    wbody[k] = rot[k] * angmom[0] + rot[3 + k] * angmom[1] + rot[6 + k] * angmom[2];
    wbody[k] = moments[k] == 0.0 ? 0.0 : wbody[k] / moments[k];
  }
  for (int k = 0; k < 3; k++)
    omega[k] = rot[3 * k] * wbody[0] + rot[3 * k + 1] * wbody[1] + rot[3 * k + 2] * wbody[2];
}
}    // namespace fluidbed_atoms

}    // namespace LAMMPS_NS

#endif
