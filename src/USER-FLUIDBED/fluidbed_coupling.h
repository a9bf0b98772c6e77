/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   What the fluid grid (fix fluidbed/cfd) and the particle side of the coupling (fix fluidbed/drag)
   exchange, in a header of its own so that the dependency runs one way: the drag fix uses the grid
   (FixFluidbedCFD) and implements FluidbedCoupledParticles; the grid knows only this interface, in the
   style of fluid::HaloExchange (core/fluid/block.h).
------------------------------------------------------------------------- */

#ifndef LMP_FLUIDBED_COUPLING_H
#define LMP_FLUIDBED_COUPLING_H

#include "fluid/particle_fields.h"

#include <string>

namespace LAMMPS_NS {

// geometry of one particle as the coupling needs it (fluidbed_particle_geometry.h reads it)
struct FluidbedParticleGeom {
  double volume = 0.0;
  double semi[3] = {0, 0, 0};
  double rot[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // body -> lab, row-major
  double d_v = 0.0;
  double d_p_vertical = 0.0;  // projected-area diameter for a vertical flow (cell means of the mixture)
  double sphericity = 1.0;
  bool sphere = true;
};

// What the fluid grid tells about the fluid around one particle (core/fluid/particle_fields.h).
using FluidbedLocalFluid = fluidbed::fluid::LocalFluid;

// The particles coupled to one fluid grid, as the grid sees them: which local atoms deposit into it (and
// into which species field), and their geometry.
class FluidbedCoupledParticles {
 public:
  virtual const char *coupling_id() const = 0;            // for messages (the drag fix's ID)
  virtual const std::string &grid_id() const = 0;         // the ID of the grid fix it couples to
  virtual int nspecies() const = 0;
  virtual int species_of(int i) const = 0;                // -1: local atom i is not coupled
  virtual void geometry(int i, FluidbedParticleGeom &g) = 0;

 protected:
  ~FluidbedCoupledParticles() = default;  // not owned through the interface (LAMMPS deletes the fix)
};

}    // namespace LAMMPS_NS

#endif
