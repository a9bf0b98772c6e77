// Particle <-> grid transfer of the CFD-DEM coupling (plain C++): deposition of the particles onto the cells
// of a block and interpolation of the fluid fields back to a particle, with the same mapping weights
// (void_fraction_mapping.h).
//
// Deposition (thesis Sec. 3.3, locally averaged equations; the porosity of a cell is
// eps_c = 1 - sum_i w_ic V_i / V_c): per cell the solids volume sum_i w_ic V_i and, per species s, the volume
// fraction phi_s = sum_i w_ic V_i / V_c and the sums sum_i w_ic V_i / d_v,i / V_c and sum_i w_ic V_i / d_p,i / V_c
// whose ratios phi_s / (...) are the cell's Sauter-mean equivalent-volume and projected-area diameters of the
// species (the mixture a polydisperse drag law reads). The momentum-exchange coefficients K_i of the particles
// (f_d,i = K_i (u - v_i)) are deposited with the same weights as beta_c = sum_i w_ic K_i / V_c and
// S_c = sum_i w_ic K_i v_i / V_c, so that the force on the fluid is minus the sum of the forces on the
// particles (to round-off).
// Interpolation: the weighted average sum_c w_ic f_c of a cell field f at particle i.
#pragma once

#include "fluid/void_fraction_mapping.h"

#include "drag/drag_law.h"

#include <array>
#include <cstddef>
#include <vector>

namespace fluidbed::fluid {

class Block;

// What the fluid grid tells about the fluid around one particle (weighted average over the particle's cells).
struct LocalFluid {
  double eps = 1.0;             // voidage
  double u[3] = {0, 0, 0};      // interstitial fluid velocity
  double gradp[3] = {0, 0, 0};  // gradient of the TOTAL pressure (dynamic + hydrostatic)
  drag::Mixture mix;            // species volume fractions and diameters (species with phi > 0 only)
};

// The deposited volume of one particle and the diameters its species' cell means are made of.
struct DepositedParticle {
  int species = 0;
  double volume = 0.0;
  double d_v = 0.0;  // volume-equivalent diameter
  double d_p = 0.0;  // projected-area diameter for a vertical flow
};

// Map one particle (void_fraction_mapping.h) to the local cells of a block. Returns false (out empty) if a
// cell lies beyond the block's halo; bad_cell is then that cell's global index.
bool map_to_block(const Grid &g, const Block &b, const MappingParams &p, const double x[3], const double semi[3],
                  const double rot[9], std::vector<CellWeight> &out, std::size_t &bad_cell);

class ParticleFields {
 public:
  // Start a deposit on ncells local cells for particles 0 .. nparticles-1, added in that order (add / skip).
  void begin(std::size_t ncells, int nspecies, int nparticles);
  void add(const DepositedParticle &p, const std::vector<CellWeight> &w);  // the next particle and its weights
  void skip();                                                           // the next particle deposits nothing
  void finish();
  // The fields a halo exchange sums into the owners: solids, then phi, 1/d_v and 1/d_p sums of each species.
  std::vector<std::vector<double> *> fields();
  // Species sums divided by the cell volume on the given (owned) cells.
  void to_fractions(const std::vector<std::size_t> &cells, double cell_volume);

  int nspecies() const { return int(phi_.size()); }
  const std::vector<double> &solids() const { return solids_; }
  const std::vector<double> &phi(int s) const { return phi_[s]; }
  // The weights particle i was deposited with (false: not deposited, or not in the last deposit).
  bool weights(int i, const CellWeight *&w, std::size_t &n) const;
  int nparticles() const { return nparticles_; }
  void clear();  // forget the weights (a new decomposition)
  std::size_t capacity() const { return wlist_.capacity(); }

  // beta_c and source_c (K_i, v_i of the deposited particles 0 .. n-1; beta and source are zeroed first)
  void deposit_coefficients(int n, const double *K, const double *const *v, double cell_volume,
                            std::vector<double> &beta, std::array<std::vector<double>, 3> &source) const;

  // Interpolate eps, u and grad p (and the species mixture) with weights w. gradp is the gradient of the
  // dynamic pressure; rho_g (fluid density times gravity) adds the hydrostatic part, -rho g in z.
  void interpolate(const CellWeight *w, std::size_t n, const std::vector<double> &eps,
                   const std::array<std::vector<double>, 3> &u, const std::array<std::vector<double>, 3> &gradp,
                   double rho_g, LocalFluid &out) const;

 private:
  std::vector<double> solids_;
  std::vector<std::vector<double>> phi_, invdv_, invdp_;  // [s][c]
  std::vector<int> woff_;                                 // particle i: wlist_[woff_[i] .. woff_[i+1])
  std::vector<CellWeight> wlist_;
  int nparticles_ = 0, next_ = 0;
};

}  // namespace fluidbed::fluid
