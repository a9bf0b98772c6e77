/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   The one reader of the particle geometry for the coupling side (fix fluidbed/cfd, fix fluidbed/drag,
   compute fluidbed/mixing and fluidbed/segregation): radius (atom_style sphere) or semi-axes and
   orientation (atom_style ellipsoid) of a local atom, turned into the volume, diameters and rotation
   of core/geometry/ellipsoid.h.
------------------------------------------------------------------------- */

#ifndef LMP_FLUIDBED_PARTICLE_GEOMETRY_H
#define LMP_FLUIDBED_PARTICLE_GEOMETRY_H

#include "pointers.h"

#include "fluidbed_coupling.h"
#include "geometry/ellipsoid.h"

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

 private:
  std::string style_;
  class AtomVecEllipsoid *avec_ellipsoid_;
  fluidbed::geometry::ShapeInvariantsCache shape_cache_;
  void find_style();
};

}    // namespace LAMMPS_NS

#endif
