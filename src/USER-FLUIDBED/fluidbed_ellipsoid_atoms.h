/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   Helpers shared by the ellipsoid contact styles: the pose and the angular velocity of an
   atom_style ellipsoid particle (which stores the angular momentum, not omega).
------------------------------------------------------------------------- */

#ifndef LMP_FLUIDBED_ELLIPSOID_ATOMS_H
#define LMP_FLUIDBED_ELLIPSOID_ATOMS_H

#include "atom.h"
#include "atom_vec_ellipsoid.h"
#include "math_extra.h"

#include "contact/ellipsoid_contact.h"

namespace LAMMPS_NS {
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
