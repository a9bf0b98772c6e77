/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   compute fluidbed/mixing: Lacey mixing index of two species over the bins of a compute chunk/atom.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(fluidbed/mixing,ComputeFluidbedMixing);
// clang-format on
#else

#ifndef LMP_COMPUTE_FLUIDBED_MIXING_H
#define LMP_COMPUTE_FLUIDBED_MIXING_H

#include "compute.h"

#include "fluidbed_particle_geometry.h"
#include "fluidbed_species_map.h"
#include "metrics/lacey_mixing.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputeFluidbedMixing : public Compute {
 public:
  ComputeFluidbedMixing(class LAMMPS *, int, char **);
  ~ComputeFluidbedMixing() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;

  // vector: p, S^2, S0^2, SR^2, samples used, mean particles per sample, valid (1/0)
  enum { V_P, V_S2, V_S02, V_SR2, V_NSAMPLES, V_NMEAN, V_VALID, NVECTOR };

 private:
  std::string idchunk;
  class ComputeChunkAtom *cchunk;
  FluidbedSpeciesMap species;        // the two species (exactly two)
  FluidbedParticleGeometry shapes;  // particle volumes
  fluidbed::metrics::LaceyOptions options;
  fluidbed::metrics::LaceyResult result;
  std::vector<double> local, global;

  void evaluate();
};

}    // namespace LAMMPS_NS

#endif
#endif
