/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED: fix fluidbed/cfd -- the coupled, locally averaged fluid grid (a LAMMPS adapter over
   core/fluid). See doc/fix_fluidbed_cfd.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(fluidbed/cfd,FixFluidbedCFD);
// clang-format on
#else

#ifndef LMP_FIX_FLUIDBED_CFD_H
#define LMP_FIX_FLUIDBED_CFD_H

#include "fix.h"
#include "fluidbed_coupling.h"
#include "fluidbed_pressure_hypre.h"
#include "fluidbed_lammps_compat.h"
#include "fluidbed_particle_geometry.h"
#include "fluidbed_rank_error.h"

#include "fluid/block.h"
#include "fluid/fluid_solver.h"
#include "fluid/particle_fields.h"
#include "fluid/turbulence_k_epsilon.h"
#include "fluid/void_fraction_mapping.h"
#include "fluid/vtk_writer.h"

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

#if FLUIDBED_HAVE_GRID3D
class FluidbedGridOutput;  // fluidbed_grid_output.h
#endif

// The grid knows the coupled particles only through FluidbedCoupledParticles (fluidbed_coupling.h).
class FixFluidbedCFD : public Fix {
 public:
  FixFluidbedCFD(class LAMMPS *, int, char **);
  ~FixFluidbedCFD() override;
  int setmask() override;
  void init() override;
  double compute_vector(int) override;
  double compute_array(int, int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;
#if FLUIDBED_HAVE_GRID3D
  // per-grid data (LAMMPS 2023+): grid "grid", data porosity, velocity[3], pressure, ... (fluidbed_grid_output.h)
  void reset_grid() override;
  int get_grid_by_name(const std::string &, int &) override;
  void *get_grid_by_index(int) override;
  int get_griddata_by_name(int, const std::string &, int &) override;
  void *get_griddata_by_index(int) override;
#endif

  // ---- coupling interface used by fix fluidbed/drag (one drag fix per grid)
  // the particles coupled to this grid (one set); detach: only if p is the attached one
  void attach(FluidbedCoupledParticles *p);
  void detach(FluidbedCoupledParticles *p);
  // Deposit porosity and species fields of the current particle configuration (all ranks).
  void deposit_particles();
  // Deposit the momentum-exchange coefficients K_i (and K_i v_i) and advance the fluid by one fluid step.
  void solve_fluid(const double *kcoef);
  // Local fluid around owned atom i; use_cache: reuse the weights of the last deposit (same step).
  // Returns false when the particle is above the outlet (entrained): it then feels no fluid force.
  bool local_fluid(int i, const double *x, FluidbedLocalFluid &out, bool use_cache);
  bool coupling_step(bigint step) const { return step % every == 0; }
  bigint last_solve() const { return last_solve_step; }
  double fluid_density() const { return params.rho; }
  double last_cfl() const { return report.cfl; }
  int coupling_interval() const { return every; }
  double fluid_viscosity() const { return params.mu; }
  double gravity() const { return params.gravity; }

 private:
  fluidbed::fluid::Grid grid;
  // this rank's block of the decomposed grid, all ranks' owned boxes, the halo exchange
  fluidbed::fluid::Block block;
  std::vector<fluidbed::fluid::CellBox> boxes;
  std::shared_ptr<fluidbed::fluid::HaloExchange> halo;
  int halo_user;  // 0: automatic halo width; > 0: the user's width in cells
  fluidbed::fluid::FluidParams params;
  fluidbed::fluid::MappingParams mapping;
  std::unique_ptr<fluidbed::fluid::FluidSolver> solver;
  // pressure solve by hypre asked for by the keyword (solver precond pfmg/smg; fluidbed_pressure_hypre.h);
  // precond auto also takes it on grids that are not thin (decompose)
  int use_hypre;
  FluidbedHypreOptions hypre_opt;
  std::string logged_pressure_solver;  // the last description written to the log
  int turbulence;  // 0 laminar, 1 k-epsilon
  fluidbed::fluid::KEpsilonParams kparams;
  std::unique_ptr<fluidbed::fluid::KEpsilon> kepsilon;
  fluidbed::fluid::StepReport report;
  FluidbedCoupledParticles *coupled;  // the coupled particles (fix fluidbed/drag)
  FluidbedParticleGeometry shapes;   // particle sizes for the halo width and the cell-size check
  int every;
  double u0_const;
  char *u0_var;
  int u0_ivar;
  double u0_now;
  double bed_threshold;
  bigint last_solve_step;
  int nspecies;
  int floored;
  double entrained;            // particles above the outlet (current)
  double fluid_reaction[3];    // force of the particles' drag on the fluid, sum over cells [N]
  int warned_cfl, warned_visc;

  // deposited particle fields on this rank's ext box (owned cells and ghosts) and the mapping weights of
  // the last deposit (core/fluid/particle_fields.h)
  fluidbed::fluid::ParticleFields particles;
  std::vector<fluidbed::fluid::CellWeight> scratch;
  // replicated outputs, refreshed (collectively) after every deposit and fluid step
  std::vector<double> profiles;  // per layer: mean eps, mean p_d, mean eps u_z
  double out_dp_dyn, out_bed_eps;

  // VTK output (core/fluid/vtk_writer.h)
  int vtk_every;
  std::string vtk_prefix;
  fluidbed::fluid::RunningMean vtk_mean;  // of the owned cells' fields (field-major), time-averaged file
  // the output fields of the owned cells, field-major: eps, u (3), p_dyn, p_total, solids fraction per species
  // (nspecies of them), then k, epsilon, mu_t with k-epsilon (the VTK files and the per-grid data)
  std::vector<double> owned_fields(int nspecies) const;

#if FLUIDBED_HAVE_GRID3D
  // per-grid data: created by the first get_grid_by_name, refreshed by update_outputs (after every deposit
  // and fluid step, a new decomposition and a restart)
  std::unique_ptr<FluidbedGridOutput> grid_output;
  int grid_output_ns = 0;  // its solids_fraction columns
  void ensure_grid_output();
  void setup_grid_output();    // (collective) Grid3d of the current decomposition, after the fix's boxes
  void refresh_grid_output();  // (collective) the current fields into its arrays
#endif

  // decomposition: the owned box of this rank's subdomain, the halo width the particles need
  fluidbed::fluid::CellBox owned_box() const;
  std::array<int, 3> halo_width();
  void decompose(bool keep_state);
  std::vector<double> gather_global(const std::vector<double> &packed, int nfields, bool all);
  std::vector<double> state_global(bool all);
  void load_state_global(const double *state, bool have_old_flux);

  // mapping weights of atom i (geometry g) as local cell indices of this rank's block
  void map_atom(int i, const double *x, const FluidbedParticleGeom &g, std::vector<fluidbed::fluid::CellWeight> &out);
  void update_outputs();
  void write_vtk(bigint step);

  // reliability checks (fix_fluidbed_cfd.cpp, "checks")
  FluidbedRankError rank_error;  // a particle outside the grid or beyond the halo (collective)
  double box_lo0[3], box_hi0[3];  // the box when the fix was defined
  double solids_moment[3] = {0.0, 0.0, 0.0};  // coupled particles below the outlet: count, sum V, sum V (z - z_lo)
  int warned_cells = 0;  // the mapping line / centre-divided warning was printed
  bool sigma_auto = false;  // mapping kernel auto: sigma from the grid (fl::auto_kernel_sigma)
  void check_memory(const std::array<int, 3> &n);
  // the arguments nx ny nz and the keywords (fix_fluidbed_cfd_keywords.cpp)
  void parse_keywords(int narg, char **arg, std::array<int, 3> &n, std::array<double, 3> &lo, std::array<double, 3> &hi);
  void check_box_fixed();
  void check_cell_size();
  std::vector<std::pair<std::string, double>> restart_definition() const;  // core/fluid/restart_layout.h

 public:
  // a particle-mapping error of this step on any rank stops every rank (collective; call after map loops)
  void raise_errors();
};

}    // namespace LAMMPS_NS

#endif
#endif
