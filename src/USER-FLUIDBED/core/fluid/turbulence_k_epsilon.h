// Standard k-epsilon turbulence model (Launder & Spalding 1974) with standard wall functions, for the
// locally averaged fluid of USER-FLUIDBED (plain C++, no LAMMPS headers).
//
//   d(eps rho k)/dt + div(rho F k)  = div(eps (mu + mu_t/sigma_k) grad k) + eps (G - rho e)
//   d(eps rho e)/dt + div(rho F e)  = div(eps (mu + mu_t/sigma_e) grad e) + eps (C1 G - C2 rho e) e/k
//   mu_t = rho C_mu k^2 / e,   G = mu_t 2 S:S   (S = symmetric part of grad u)
// with F the face volume fluxes of the fluid solver (eps u A) and eps the porosity; the particles' effect on
// the turbulence (modulation) is not modelled. Constants C_mu 0.09, C1 1.44, C2 1.92, sigma_k 1.0,
// sigma_e 1.3 (Launder & Spalding 1974). Walls: the standard wall functions (log law with kappa 0.41 and
// E 9.793 beyond y* = 11.225, laminar below; Launder & Spalding 1974): the wall shear of the first cell,
// the production of k there from it, and e = C_mu^(3/4) k^(3/2) / (kappa y). Inlet: k = 1.5 (I U)^2 and
// e = C_mu^(3/4) k^(3/2) / l with the intensity I and the length scale l given by the user (CFD
// conventions, not properties of the bed). Outlet: zero gradient. The equations are advanced explicitly
// (upwind convection) with the destruction terms implicit, so k and e stay positive.
#pragma once

#include "fluid_solver.h"

#include <vector>

namespace fluidbed::fluid {

struct KEpsilonParams {
  double C_mu = 0.09, C1 = 1.44, C2 = 1.92, sigma_k = 1.0, sigma_e = 1.3;
  double kappa = 0.41, E = 9.793;
  double inlet_intensity = 0.05;  // turbulence intensity of the inflow
  double inlet_length = 0.0;      // turbulence length scale of the inflow [m]; must be > 0
};

class KEpsilon {
 public:
  // on the whole grid (one rank), or on the block of the fluid solver it will follow
  KEpsilon(const Grid &g, const KEpsilonParams &p);
  KEpsilon(const Block &b, const KEpsilonParams &p);
  // initialise k and e uniformly from the inlet conditions for a velocity scale U
  void initialise(double U);
  // advance k and e by dt with the fluid's current velocity, porosity and fluxes; then update the
  // solver's turbulent viscosity (s.mu_t) and wall viscosity (s.mu_wall) fields (collective)
  void step(FluidSolver &s, double dt, double U0);

  // fields on the ext box of the block (owned cells and ghosts)
  std::vector<double> k, e, mut;
  const KEpsilonParams &params() const { return par_; }

 private:
  Block blk_;
  KEpsilonParams par_;
};

}  // namespace fluidbed::fluid
