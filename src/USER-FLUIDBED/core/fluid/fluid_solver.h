// Locally averaged incompressible fluid solver of USER-FLUIDBED (plain C++, no LAMMPS headers).
//
// Equations (thesis Eqs. 3-3/3-4 and 4-3/4-4; Anderson & Jackson 1967; "set I" of Zhou et al. 2010):
//   d(eps)/dt + div(eps u) = 0
//   d(rho eps u)/dt + div(rho eps u u) = -grad p - F_pf + div(eps tau) + rho eps g
// with F_pf = sum_i (f_d,i + f_pg,i)/dV, f_pg,i = -V_i grad p. With a consistent void-fraction mapping
// (sum_i w_ic V_i = (1 - eps_c) V_c) this is identical to -eps grad p - sum_i f_d,i/dV, the form solved here.
// The hydrostatic part rho_f g.x is removed from p: the solver works with the dynamic pressure p_d
// (p = p_d + rho_f g (z_top - z)); particles receive the hydrostatic part as buoyancy.
//
// Discretisation: finite volumes on a uniform collocated grid; cell-centred velocity, face volume fluxes.
// One fluid step of size dt:
//   1. predictor with explicit first-order upwind convection and explicit viscous stress (mu eps grad u),
//      and the particle drag implicit: (rho eps/dt + beta) u* = rho eps_old u^n/dt + S + explicit terms,
//      beta = sum_i w_ic K_i / V_c, S = sum_i w_ic K_i v_i / V_c (K_i from the drag law, f_d = K (u - v));
//   2. projection: face fluxes F_f = eps_f (u*_f - D_f dp/dn) A_f from a face momentum balance of the normal
//      velocity (a_f = rho eps_f/dt + beta_f, eps_f the mean of the two cells and beta_f = eps_f (beta_a/eps_a +
//      beta_b/eps_b)/2, which makes the fluid's drag equal the particles' also across porosity jumps; the
//      face's own old velocity in the transient term, interpolated explicit forces; D_f = eps_f/a_f), inserted
//      in the discrete continuity equation -> a symmetric positive definite pressure system, solved by
//      deflated preconditioned conjugate gradients (see Parallel below);
//   3. cell velocities reconstructed from the face fluxes (mean superficial velocity of the two faces per
//      direction over the cell porosity);
//      the cell pressure gradient handed to the particles is the mean of the two face gradients.
// Boundaries: z-lo inlet with uniform superficial velocity U0; z-hi outlet at p_d = 0 (zero-gradient velocity);
// non-periodic x, y faces are no-slip walls; periodic x, y wrap.
//
// Parallel: the solver works on one Block of the grid (block.h): the cells this rank owns plus a halo of
// ghost cells. Every field is stored on the block's ext box; the owned cells are computed, the ghosts are
// filled by forward exchanges before a stencil reads them. Face fluxes are stored per cell as the flux
// through the cell's + face along each direction (the - face is the + face of the neighbour, a ghost at the
// block edge). The pressure system is solved by a distributed preconditioned conjugate gradient: one
// narrow ghost exchange per iteration for the matrix-vector product, one reduction of two dot products,
// and a block-Jacobi preconditioner whose blocks are the incomplete Cholesky factors (Eigen) of each
// rank's owned rows (on one rank: the incomplete Cholesky factor of the whole matrix). The iteration count
// therefore depends on the number of ranks; the converged solution does not, to the solver tolerance.
// Block Jacobi alone leaves the smooth, long-wavelength error modes that span several ranks' blocks
// (a tall column cut lengthwise needs ~80 iterations on 2 ranks with exact blocks, 1 on one rank), so the CG
// is deflated (Nicolaides 1987; Frank & Vuik 2001 "subdomain deflation", the DEF1 variant of Tang et al.
// 2009): the coarse space is spanned by piecewise-constant vectors, one per slab of z-layers of each
// rank's block (params.deflation slabs per rank); its Galerkin matrix E = W^T A W is assembled by one
// reduction per fluid step and factorised on every rank (dense, so the coarse space is capped at
// kMaxCoarse vectors in all). Per CG iteration the deflation adds W^T A p to the existing reduction. On one
// rank with the exact (Cholesky) preconditioner there is nothing to deflate and the coarse space is empty.
#pragma once

#include "block.h"
#include "grid.h"
#include "pressure_pcg.h"  // Preconditioner, kMaxCoarse
#include "pressure_system.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace fluidbed::fluid {

struct FluidParams {
  double rho = 1000.0;      // fluid density [kg/m^3]
  double mu = 1.0e-3;       // dynamic viscosity [Pa s]
  double gravity = 9.81;    // magnitude of g, acting in -z [m/s^2]
  double eps_min = 0.2;     // porosity floor (numerical safeguard, counted when active)
  double tol = 1.0e-10;     // pressure solve: relative residual ||b - A p|| / ||b||
  int maxiter = 10000;      // pressure solve: iteration limit
  int deflation = 64;       // pressure solve: coarse (deflation) vectors per rank, 0 = none (fluid_solver.h)
  Preconditioner precond = Preconditioner::Auto;  // pressure_pcg.h
};

struct StepReport {
  int iterations = 0;        // CG iterations of the pressure solve
  double residual = 0.0;     // final relative residual of the pressure solve
  bool converged = true;
  double continuity = 0.0;   // max over cells |sum of outward fluxes + V d(eps)/dt| / A_z  [m/s]
  double inflow = 0.0;       // volume flow through the inlet [m^3/s]
  double outflow = 0.0;      // volume flow through the outlet [m^3/s]
  double cfl = 0.0;          // max over cells of sum_d |u_d| dt / h_d
};

class FluidSolver {
 public:
  // one rank owning the whole grid (halo 1, local exchange)
  FluidSolver(const Grid &g, const FluidParams &p);
  // one block of a decomposed grid; halo exchanges and reductions through `halo` (shared by the caller)
  FluidSolver(const Block &b, const FluidParams &p, std::shared_ptr<HaloExchange> halo);

  const Grid &grid() const { return blk_.grid(); }
  const Block &block() const { return blk_; }
  HaloExchange &halo() const { return *halo_; }
  const FluidParams &params() const { return par_; }
  // local index of the owned or ghost cell with global coordinates (i, j, k)
  std::size_t cell(int i, int j, int k) const { return blk_.local(i, j, k); }

  // Set the porosity of the new time level from the solids volume per cell [m^3] (a field on the ext box;
  // its owned cells are read); applies the floor and fills the ghosts. Returns the number of owned cells
  // where the floor was active. The previous level becomes eps_old.
  int set_solids_volume(const std::vector<double> &solids_volume);
  // Momentum-exchange fields for the next step (owned cells): beta [kg/(m^3 s)], S [N/m^3] per cell
  std::vector<double> beta;
  std::array<std::vector<double>, 3> source;
  // Turbulence (optional, set by a turbulence model; zero for laminar flow): turbulent viscosity per cell
  // [Pa s], and per cell the effective viscosity of its wall faces from a wall function (0: mu + mu_t)
  std::vector<double> mu_t, mu_wall;

  // Advance the fluid by dt with inlet superficial velocity U0 (collective). Throws std::runtime_error on
  // NaN/divergence, on every rank.
  StepReport step(double dt, double U0);

  // state (public for output, restart and tests), fields on the ext box; after step() the ghosts of eps, u,
  // p and gradp are current over the whole halo
  std::vector<double> eps, eps_old;          // porosity, new and previous level
  std::array<std::vector<double>, 3> u;      // interstitial cell velocity [m/s]
  std::vector<double> p;                      // dynamic pressure p_d [Pa]
  std::array<std::vector<double>, 3> gradp;   // cell gradient of p_d [Pa/m]
  std::array<std::vector<double>, 3> flux;    // volume flux through the cell's + face along d [m^3/s]

  // Collective diagnostics.
  // Dynamic pressure at the inlet plane, area-averaged [Pa] (extrapolated from the bottom cells with the
  // inlet face gradient). The total pressure drop is this plus rho g H.
  double inlet_dynamic_pressure() const;
  // Mean of p_d over the cells of layer k [Pa].
  double layer_pressure(int k) const;
  // Per layer k: mean porosity, mean p_d, mean superficial velocity eps u_z (3 nz values, layer-major)
  std::vector<double> layer_profiles() const;
  // Sum of f over the owned cells of all ranks.
  double total(const std::vector<double> &f) const;

  // Restart: the state fields in a fixed order; with pack_owned each rank packs its owned cells
  // (field-major, owned-box order) and with unpack_global each rank fills its ext box from whole-grid
  // fields (field-major, global order), so a restart may use another decomposition.
  static constexpr int kStateFields = 13;
  void pack_owned(std::vector<double> &out) const;
  void unpack_global(const double *global, bool have_old_flux);
  bool have_old_flux() const { return have_old_flux_; }
  // the preconditioner used for this block (Auto resolved)
  Preconditioner resolved_preconditioner() const;
  // Solve the pressure system with backends made by `factory` instead of the built-in deflated PCG
  // (pressure_system.h); takes effect at the next step (the current backend is dropped).
  void set_pressure_backend(PressureBackendFactory factory);
  // Make the pressure backend now instead of at the first step (collective), and say what it is.
  std::string prepare_pressure_solver();

 private:
  Block blk_;
  FluidParams par_;
  std::shared_ptr<HaloExchange> halo_;
  std::vector<double> inlet_grad_;  // face gradient of p_d at the inlet face (bottom cells)
  // work fields of one step, kept to avoid reallocating them (entries a step does not write are not read)
  std::array<std::vector<double>, 3> us_, E_, coef_, Fstar_;
  std::vector<double> a_, D_, coef_out_, b_;
  bool have_old_flux_ = false;
  std::vector<const std::vector<double> *> state_fields() const;
  // the pressure matrix and its preconditioner, kept between steps (made on the first step: collective)
  std::shared_ptr<PressureSystemSolver> pcg_;
  PressureBackendFactory backend_;  // empty: the built-in PressurePcg

  void init_fields();
  // the parts of step(), in order (fluid_solver.cpp; the numbers are those of the steps above)
  void predictor(double dt, double U0);           // 1. u*, E_, a_, D_
  void face_fluxes(double dt);                    // 2. coef_, coef_out_, Fstar_
  void pressure_rhs(double dt, double U0);        // 2. b_ (continuity)
  void solve_pressure(StepReport &rep);           // 2. assembly and solution of the pressure system -> p
  void correct_fluxes(double dt, double U0);      // 3. flux, gradp, inlet_grad_
  void reconstruct_velocities(double U0);         // 3. u
  void diagnostics(double dt, double U0, StepReport &rep) const;
  double minus_flux(std::size_t c, const int ijk[3], int d, double U0) const;
};

}  // namespace fluidbed::fluid
