/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   compute fluidbed/segregation: species mean heights, bed and layer heights, entrained particles,
   species volume-fraction and orientation profiles along the height of a binary bed.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(fluidbed/segregation,ComputeFluidbedSegregation);
// clang-format on
#else

#ifndef LMP_COMPUTE_FLUIDBED_SEGREGATION_H
#define LMP_COMPUTE_FLUIDBED_SEGREGATION_H

#include "compute.h"

#include "fluidbed_particle_geometry.h"
#include "fluidbed_species_map.h"
#include "metrics/segregation_metrics.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputeFluidbedSegregation : public Compute {
 public:
  ComputeFluidbedSegregation(class LAMMPS *, int, char **);
  ~ComputeFluidbedSegregation() override;
  void init() override;
  void compute_vector() override;
  void compute_array() override;
  double memory_usage() override;

  // global vector (see doc/compute_fluidbed_segregation.rst)
  enum {
    V_BED, V_HBN, V_HTP, V_BOTTOM_SPECIES, V_H1, V_H2, V_H1N, V_H2N, V_N1, V_N2, V_E1, V_E2, V_THETA1, V_THETA2,
    NVECTOR
  };
  // global array: one row per slab
  enum { A_Z, A_PHI1, A_PHI2, A_PHI, A_X1, A_THETA1, A_THETA2, A_N1, A_N2, NCOLS };

 private:
  FluidbedSpeciesMap species;        // the two species (exactly two)
  FluidbedParticleGeometry shapes;  // particle volumes
  fluidbed::metrics::SegregationOptions options;
  int axis;
  int bottom_set, top_set, gap_set;
  double bottom_user, top_user;
  std::string idshape;
  class Compute *cshape;
  fluidbed::metrics::SegregationResult result;

  void evaluate();
};

}    // namespace LAMMPS_NS

#endif
#endif
