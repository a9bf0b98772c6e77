/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   fix fluidbed/wall/ellipsoid: planar walls with the Hertz-Mindlin contact model of
   pair fluidbed/hertz/ellipsoid (thesis Table 4-1; a wall is a body of infinite radius and mass).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(fluidbed/wall/ellipsoid,FixFluidbedWallEllipsoid);
// clang-format on
#else

#ifndef LMP_FIX_FLUIDBED_WALL_ELLIPSOID_H
#define LMP_FIX_FLUIDBED_WALL_ELLIPSOID_H

#include "fix.h"

#include "fluidbed_particle_geometry.h"

#include "contact/ellipsoid_contact.h"
#include "contact/hertz_mindlin.h"

#include <vector>

namespace LAMMPS_NS {

class FixFluidbedWallEllipsoid : public Fix {
 public:
  FixFluidbedWallEllipsoid(class LAMMPS *, int, char **);
  ~FixFluidbedWallEllipsoid() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_vector(int) override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

 private:
  struct Wall {
    int axis;        // 0, 1, 2
    double coord;    // position of the plane
    double inward;   // +1: lo wall (domain at larger coordinate), -1: hi wall
  };
  std::vector<Wall> walls;
  fluidbed::contact::InteractionCoefficients coeff;
  fluidbed::contact::ModelConstants constants;  // E*, G*, ... of coeff (init)
  fluidbed::contact::HertzMindlinModel model;
  fluidbed::contact::EllipsoidContactDetector detector;
  class AtomVecEllipsoid *avec;
  FluidbedParticleGeometry shapes;  // the package's one reader of the particle sizes
  bool sphere_style;  // atom_style sphere (radius, omega) instead of ellipsoid

  int nvalues;          // history values per atom: 3 per wall
  double **history;     // per-atom tangential displacement with each wall
  double **wallforce;   // per-atom output: force of all walls on the atom (this step)
  double force_local[3], force_total[3];
  int force_reduced;
  // largest semi-axis of the owned atoms, recomputed at setup and after every neighbour-list build
  // (atoms arrive only then): atoms farther than it from every wall skip the per-atom tests
  double max_bound;
  bigint bound_build;  // neighbor->ncalls of max_bound
  void update_max_bound();
};

}    // namespace LAMMPS_NS

#endif
#endif
