// Beetstra, van der Hoef & Kuipers (2007), "Drag force of intermediate Reynolds number flow past mono-
// and bidisperse arrays of spheres", AIChE J. 53:489-501 (monodisperse F confirmed in three public
// codes; the polydisperse correction is normalised differently by MFiX and CFDEMcoupling,
// doc/fluidbed_physics_reference.rst):
//
//   F(phi, Re) = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi))
//              + 0.413 Re/(24 eps^2) [1/eps + 3 eps phi + 8.4 Re^-0.343] / [1 + 10^(3 phi) Re^-(1+4 phi)/2]
//   f_i = F_i 3 pi mu d_i eps (u - v_i),   Re = <Re> = rho eps <d> |u-v_i| / mu,  <d> = [sum x_j/d_j]^-1
//
// Polydisperse correction F_i = F(phi, <Re>) c(y_i), y_i = d_i/<d>, option `poly`:
//   `mfix` (default): c = eps y + phi y^2 + 0.064 eps y^3 (Beetstra et al. 2007 with its erratum, as MFiX
//      DRAG_GS implements it: the y^3 term is dropped when the cell holds a single species);
//   `cfdem`: c = y + 0.064 y^3 (CFDEMcoupling-PFM BeetstraDragPoly, effD = d (y + 0.064 y^3));
//   `none`:  c = 1 (the monodisperse law at <Re> applied to each particle).
// Sum rule (total drag of the cell over N f_mono(<d>), = sum_j x_j c(y_j) / y_j^2): `mfix` gives
// 1 + 0.064 eps sum x y (1.050 for Jean & Fan mixture I at eps = 0.5), `cfdem` 1 + 0.064 sum x y (1.100;
// also 1.064 for a monodisperse bed), `none` sum x/y^2 (1.346). `mfix` is the default as the closest to
// drag conservation and the only one that reduces to F for a monodisperse bed; note that it has a
// 0.064 eps y^3 step between "one species" and "two identical species" (documented MFiX behaviour).
// Reported Cd: the Stokes-normalised equivalent 24 F_i / Re_i, Re_i = rho eps d_i |u-v_i|/mu.
// Hand value (mono, eps = 0.6, Re = 10): F = 11.812637 + 0.413*10/(24*0.36) (1.6667 + 0.72 + 8.4*0.4539416)
// / (1 + 10^1.2 * 10^-1.3) = 11.812637 + 0.4780093*6.1997762/1.7943282 = 13.464258.
#include "drag/drag_common.h"
#include "drag/drag_registry.h"

#include <cmath>

namespace fluidbed::drag::detail {

namespace {

enum class PolyCorrection { mfix, cfdem, none };

class Beetstra final : public DragLaw {
 public:
  explicit Beetstra(const Options &opts)
  {
    set_options(resolve_options(name(), {{"poly", {"mfix", "cfdem", "none"}, "mfix"}}, opts));
    const std::string &poly = options().at("poly");
    poly_ = poly == "mfix" ? PolyCorrection::mfix : poly == "cfdem" ? PolyCorrection::cfdem : PolyCorrection::none;
  }
  std::string name() const override { return "beetstra"; }
  bool polydisperse() const override { return true; }

  Result evaluate(const Fluid &fluid, const Mixture &mix, const Particle &p, double slip) const override
  {
    validate_common(name(), fluid, mix, p, slip);
    const PolydisperseBed b = polydisperse_bed(fluid, mix, p, slip);
    const double F = beetstra_F(b.eps, b.Re_mean) * correction(b.eps, b.phi, b.y, b.m);
    return result_from_normalised_drag(name(), F, fluid, b, p, slip);
  }

 private:
  double correction(double eps, double phi, double y, const MixtureMean &m) const
  {
    switch (poly_) {
      case PolyCorrection::mfix:
        return eps * y + phi * y * y + (m.n_species > 1 ? 0.064 * eps * y * y * y : 0.0);
      case PolyCorrection::cfdem:
        return y + 0.064 * y * y * y;
      case PolyCorrection::none:
        break;
    }
    return 1.0;
  }

  PolyCorrection poly_ = PolyCorrection::mfix;
};

const DragLawRegistrar registrar("beetstra", [](const Options &o) -> std::unique_ptr<DragLaw> {
  return std::make_unique<Beetstra>(o);
});

}  // namespace

}  // namespace fluidbed::drag::detail
