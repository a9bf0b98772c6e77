/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   fix fluidbed/nve/spheroid: constant-NVE integration of ellipsoidal particles with the splitting of
   fix nve/asphere (velocity Verlet for the translation; angular momentum kicked by the torque over
   half steps), whose orientation drift of spheroids (and spheres) is the exact torque-free rotation of
   a symmetric top (core/models/rigid_rotation.h) instead of the Richardson iteration. Triaxial
   ellipsoids, and every particle with 'rotation richardson', take nve/asphere's update.
   See doc/fix_fluidbed_nve_spheroid.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(fluidbed/nve/spheroid,FixFluidbedNVESpheroid);
// clang-format on
#else

#ifndef LMP_FIX_FLUIDBED_NVE_SPHEROID_H
#define LMP_FIX_FLUIDBED_NVE_SPHEROID_H

#include "fix_nve.h"

namespace LAMMPS_NS {

class FixFluidbedNVESpheroid : public FixNVE {
 public:
  FixFluidbedNVESpheroid(class LAMMPS *, int, char **);
  void init() override;
  void initial_integrate(int) override;
  void final_integrate() override;

 private:
  bool exact;  // 'rotation exact' (default) or 'richardson'
  class AtomVecEllipsoid *avec;
  void half_kick(int nlocal);
  int integrated_atoms() const;
};

}    // namespace LAMMPS_NS
#endif
#endif
