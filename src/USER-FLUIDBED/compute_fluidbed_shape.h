/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   compute fluidbed/shape: per-atom shape descriptors of spheres and ellipsoids.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(fluidbed/shape,ComputeFluidbedShape);
// clang-format on
#else

#ifndef LMP_COMPUTE_FLUIDBED_SHAPE_H
#define LMP_COMPUTE_FLUIDBED_SHAPE_H

#include "compute.h"

#include "fluidbed_particle_geometry.h"

#include "geometry/ellipsoid.h"

namespace LAMMPS_NS {

class ComputeFluidbedShape : public Compute {
 public:
  ComputeFluidbedShape(class LAMMPS *, int, char **);
  ~ComputeFluidbedShape() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

  enum { COL_DV, COL_AR, COL_SPHERICITY, COL_THETA, COL_PHIPERP, COL_APERP, COL_VOLUME, NCOLS };

 private:
  int nmax;
  double axis[3];  // unit lab direction that theta and the projected area refer to
  FluidbedParticleGeometry shapes;  // the package's one reader of the particle sizes
  fluidbed::geometry::ShapeInvariantsCache cache;  // per distinct shape: d_v, AR, sphericity, V
};

}    // namespace LAMMPS_NS

#endif
#endif
