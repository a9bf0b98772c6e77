/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED: fix fluidbed/drag -- drag and pressure-gradient forces on particles from the fluid grid of
   fix fluidbed/cfd, with any law of core/drag. See doc/fix_fluidbed_drag.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(fluidbed/drag,FixFluidbedDrag);
// clang-format on
#else

#ifndef LMP_FIX_FLUIDBED_DRAG_H
#define LMP_FIX_FLUIDBED_DRAG_H

#include "fix.h"
#include "fluidbed_coupling.h"
#include "fluidbed_particle_geometry.h"
#include "fluidbed_rank_error.h"
#include "fluidbed_species_map.h"

#include "drag/drag_law.h"

#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixFluidbedCFD;

// The particle side of the coupling: it drives the grid fix (FixFluidbedCFD) and is seen by it only as
// FluidbedCoupledParticles (fluidbed_coupling.h).
class FixFluidbedDrag : public Fix, public FluidbedCoupledParticles {
 public:
  FixFluidbedDrag(class LAMMPS *, int, char **);
  ~FixFluidbedDrag() override;
  int setmask() override;
  void post_constructor() override;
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

  // ---- FluidbedCoupledParticles: what fix fluidbed/cfd sees of the coupled particles
  const char *coupling_id() const override { return id; }
  const std::string &grid_id() const override { return cfd_id; }
  int nspecies() const override { return species.count(); }
  int species_of(int i) const override;  // -1: atom not coupled
  void geometry(int i, FluidbedParticleGeom &g) override { shapes.geometry(i, g); }

 private:
  std::string cfd_id;
  FixFluidbedCFD *cfd;
  std::string law_name;
  fluidbed::drag::Options law_options;
  std::unique_ptr<fluidbed::drag::DragLaw> law;
  FluidbedSpeciesMap species;
  FluidbedParticleGeometry shapes;

  int update_every;     // 1: re-interpolate and re-evaluate the law every step
  int stability_reported;  // the time-step / coupling-interval estimate was printed
  void check_stability();
  bool need_lengthwise; // the law reads Particle::lengthwise_sphericity
  double **pstate;      // per atom coupling state: K, eps, u, grad p, Re, Cd (persistent, migrates, restart)
  std::vector<double> kbuf;
  double **fluidforce;  // per atom output: see doc (13 columns)
  int nmax_out;
  double totals[8], local_totals[8];
  bigint totals_step;
  int ilevel_respa;

  // momentum-exchange coefficient K (f_d = K (u - v)) of owned atom i in the given local fluid
  double coefficient(int i, const FluidbedLocalFluid &lf, const FluidbedParticleGeom &g, double *re = nullptr,
                     double *cd = nullptr);
  void apply_forces();
  void sample_fields(bool cached_weights, bool new_coefficient);
  // reliability checks: species cover the group, no particle coupled twice; collective law errors
  int allow_uncoupled = 0;    // 'uncoupled yes': particles of the group in no species get no fluid force
  double stability_dt = 0.0;  // timestep of the last stability report
  FluidbedRankError rank_error;
  void check_coverage();
};

}    // namespace LAMMPS_NS

#endif
#endif
