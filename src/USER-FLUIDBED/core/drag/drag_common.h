// Shared building blocks of the USER-FLUIDBED drag laws (internal to core/drag; the public interface
// is drag_law.h). Every formula here cites its source; the reference derivations are in
// doc/fluidbed_drag_laws.rst and doc/fluidbed_physics_reference.rst.
//
// Numerical convention used by all Di-Felice-type laws: a force of the form
//     f = 0.5 C_D rho A eps^(2-x) |u-v| (u-v)
// is evaluated through the product C_D Re (finite at Re = 0) instead of C_D (which diverges), so that
// K = f/(u-v) is finite and exact in the slip -> 0 limit:
//     K = 0.5 A mu eps^(1-x) (C_D Re) / d,      Re = rho eps d |u-v| / mu.
#pragma once

#include "drag/drag_law.h"

#include <memory>
#include <string>
#include <vector>

namespace fluidbed::drag::detail {

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------- input validation
// Throws DragError naming the quantity and its value when the input is non-physical:
// rho <= 0, mu <= 0, eps outside (0, 1], d_v <= 0, slip < 0, any non-finite value, species phi < 0,
// species d_v <= 0, species d_p < 0.
void validate_common(const std::string &law, const Fluid &fluid, const Mixture &mix, const Particle &p,
                     double slip);
// Additionally for shape-aware laws: sphericity in (0, 1], crosswise and lengthwise sphericity > 0,
// area_perp >= 0.
void validate_shape(const std::string &law, const Particle &p);

// Builds the Result from K and the law's Re, C_D Re, checking that K is finite and >= 0
// (DragError naming the law otherwise). F = K / (3 pi mu d_v eps); Cd = CdRe / Re (+infinity at Re = 0).
Result make_result(const std::string &law, double K, double Re, double cd_re, const Fluid &fluid, double eps,
                   double d_v);

// Reynolds number rho eps d |u-v| / mu (the interstitial-slip definition of Di Felice 1994).
double bed_reynolds(const Fluid &fluid, double eps, double d, double slip);

// Projected area normal to the slip of a particle: Particle::area_perp, or, when that is 0, the area
// implied by its crosswise sphericity, (pi d_v^2/4) / Phi_perp (pi d_v^2/4 for a sphere).
double projected_area(const Particle &p);

// ---------------------------------------------------------------- options
// One option of a law: key, accepted values, and the value used when the user gives none.
struct OptionSpec {
  std::string key;
  std::vector<std::string> values;
  std::string default_value;
};
// Resolves user options against the specs: unknown key or value -> DragError naming it and listing
// what is accepted. Returns the full option set (defaults filled in).
Options resolve_options(const std::string &law, const std::vector<OptionSpec> &specs, const Options &given);

// ---------------------------------------------------------------- single-particle drag coefficients
// Dallavalle (1948) C_D = (0.63 + 4.8/sqrt(Re))^2, returned as C_D Re = (0.63 sqrt(Re) + 4.8)^2
// (23.04 at Re = 0, i.e. 23.04/Re rather than Stokes' 24/Re in the creeping limit).
double dallavalle_cd_re(double Re);

// Hoelzer & Sommerfeld (2008) C_D times Re (Powder Technol. 184:361-365, Eq. 10; the thesis' Eq. 4-6/5-2
// "16/sqrt(Re)" third term is an OCR error for 3/sqrt(Re)):
//   C_D = 8/(Re sqrt(phi_1)) + 16/(Re sqrt(phi)) + 3/(sqrt(Re) phi^(3/4)) + 0.42 10^(0.4 (-log phi)^0.2)/phi_perp
// phi_1 = the sphericity used in the first term (crosswise or lengthwise, an option of the laws);
// natural_log selects ln (true) or log10 (false) in the last term.
double holzer_sommerfeld_cd_re(double Re, double phi, double phi_first_term, double phi_perp, bool natural_log);

// ---------------------------------------------------------------- voidage functions
// Di Felice (1994) exponent chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2); chi(0) = 3.7 exactly.
double difelice_chi(double Re);
// Rong, Dong & Yu (2013) exponent beta = 2.65 (eps + 1) - (5.3 - 3.5 eps) eps^2 exp(-(1.5 - log10 Re)^2/2);
// beta(eps, 0) = 2.65 (eps + 1) exactly.
double rong_beta(double eps, double Re);
// Rong, Zhou & Yu (2015) shape exponent (thesis Ch. 5, after Eq. 5-3):
//   lambda = (1 - phi) { C - D exp[-0.5 (3.5 - log Re)^2] },  C = 39 phi - 20.6,  D = 101.8 (phi - 0.81)^2 + 2.4
// natural_log selects ln (true) or log10 (false); lambda(phi, 0) = (1 - phi) C exactly.
double rong2015_lambda(double phi, double Re, bool natural_log);

// ---------------------------------------------------------------- Stokes-normalised bed laws
// Beetstra, van der Hoef & Kuipers (2007) monodisperse F(phi, Re), phi = 1 - eps (AIChE J. 53:489, Eq. 16):
//   F = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi))
//     + 0.413 Re/(24 eps^2) [1/eps + 3 eps phi + 8.4 Re^-0.343] / [1 + 10^(3 phi) Re^-(1 + 4 phi)/2]
// The inertial term is evaluated in a form without overflow for Re -> 0 (where it vanishes).
double beetstra_F(double eps, double Re);
// van der Hoef et al. (2005) low-Re monodisperse F*(phi) = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi)).
double vanderhoef_F_low_re(double eps);

// ---------------------------------------------------------------- mixture means
// Harmonic (Sauter) mean diameter <d> = [sum_j x_j / d_j]^-1 of the cell, x_j = phi_j / sum_k phi_k, and
// the sums the allocation rules need. With no species, or all phi_j = 0, the particle alone defines the
// mixture (monodisperse bed of its own diameter).
struct MixtureMean {
  double d_mean = 0.0;         // <d>
  double sum_x_over_y2 = 1.0;  // sum_j x_j / y_j^2, y_j = d_j / <d>
  double sum_x_times_y = 1.0;  // sum_j x_j y_j
  int n_species = 1;           // species with phi_j > 0 (1 for the monodisperse fall-back)
  bool monodisperse = true;    // the fall-back was used
};
// use_projected: use SpeciesInCell::d_p (0 -> d_v) instead of d_v; own_d = the particle's diameter in
// the same sense (used for the fall-back).
MixtureMean mixture_mean(const Mixture &mix, double own_d, bool use_projected);

// ---------------------------------------------------------------- polydisperse Stokes-normalised laws
// The bed state the polydisperse laws (Beetstra et al. 2007, Yin & Sundaresan 2009) read: eps, phi =
// 1 - eps, the cell's Sauter mean <d>, y = d_v/<d> and Re = rho eps <d> |u-v| / mu of the mean diameter.
struct PolydisperseBed {
  double eps, phi, y, Re_mean;
  MixtureMean m;
};
PolydisperseBed polydisperse_bed(const Fluid &fluid, const Mixture &mix, const Particle &p, double slip);
// The Result of a drag given as the Stokes-normalised F = K / (3 pi mu d_v eps) (van der Hoef et al.
// 2005): K = 3 pi mu d_v eps F, Re of the mixture mean, and C_D = 24 F / Re with the particle's own Re.
Result result_from_normalised_drag(const std::string &law, double F, const Fluid &fluid, const PolydisperseBed &bed,
                                   const Particle &p, double slip);

}  // namespace fluidbed::drag::detail
