/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   compute fluidbed/forces: per-atom and per-species force decomposition (drag, pressure gradient,
   particle-fluid, particle-particle, particle-wall), normalised by the particle weight (thesis
   Sec. 3.5.2). See doc/compute_fluidbed_forces.rst.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(fluidbed/forces,ComputeFluidbedForces);
// clang-format on
#else

#ifndef LMP_COMPUTE_FLUIDBED_FORCES_H
#define LMP_COMPUTE_FLUIDBED_FORCES_H

#include "compute.h"
#include "fluidbed_species_map.h"

#include "metrics/force_decomposition.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputeFluidbedForces : public Compute {
 public:
  ComputeFluidbedForces(class LAMMPS *, int, char **);
  ~ComputeFluidbedForces() override;
  void init() override;
  void compute_vector() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  // where each force comes from
  std::string drag_id;  // empty: no fluid
  class Fix *drag;
  std::string gravity_id;  // empty: the one fix gravity
  class Fix *gravity;
  bool walls_given;
  std::vector<std::string> wall_ids;
  struct WallSource {
    class Fix *fix;
    int first_column;  // of the force x in its per-atom array
  };
  std::vector<WallSource> walls;
  std::string store_id;
  class FixFluidbedPairForce *store;

  FluidbedSpeciesMap species;
  int ratio_num, ratio_den;  // 0-based species of the force ratio

  int nmax;
  double **rows;                // per-atom output
  fluidbed::metrics::ForceSums sums;  // this rank's sums
  std::vector<double> vec;      // global vector
  bigint rows_record;           // the pair-force recording the rows were made from

  void find_walls();
  void add_wall(class Fix *f);
  void fill_rows();
};

}    // namespace LAMMPS_NS

#endif
#endif
