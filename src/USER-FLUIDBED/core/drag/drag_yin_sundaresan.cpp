// Yin & Sundaresan (2009), "Drag law for bidisperse gas-solid suspensions containing equally sized
// spheres", AIChE J. 55:1352-1368, low-Reynolds-number form as in the thesis Table 3-2 and MFiX
// DRAG_HYS (confirmed against MFiX; doc/fluidbed_physics_reference.rst):
//
//   F_i = f_i / (3 pi mu d_i eps |u-v_i|) = 1/eps + (F* - 1/eps) [a y_i + (1 - a) y_i^2]
//   a(phi) = 1 - 2.66 phi + 9.096 phi^2 - 11.338 phi^3,     phi = 1 - eps
//   y_i = d_i/<d>,  <d> = [sum_j x_j/d_j]^-1,  x_j = phi_j/phi
//
// Option `form`:
//   `low-re` (default): F* = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi))  (van der Hoef et al. 2005, Re -> 0);
//      the form of the paper and of the thesis Table 3-2.
//   `beetstra`: F* = Beetstra et al. (2007) F(phi, <Re>), <Re> = rho eps <d> |u-v_i|/mu, as MFiX "HYS"
//      does to add the inertial contribution (Holloway's particle-particle term of MFiX is not a
//      fluid-particle force and is not included).
// Reported Re: <Re>; Cd: the Stokes-normalised equivalent 24 F_i / Re_i with Re_i = rho eps d_i |u-v_i|/mu.
// Hand value (monodisperse, eps = 0.6, phi = 0.4): F = F* = 4/0.36 + 0.36 (1 + 1.5*0.6324555) = 11.111111
// + 0.7015260 = 11.812637.
#include "drag/drag_common.h"
#include "drag/drag_registry.h"

#include <cmath>

namespace fluidbed::drag::detail {

namespace {

class YinSundaresan final : public DragLaw {
 public:
  explicit YinSundaresan(const Options &opts)
  {
    set_options(resolve_options(name(), {{"form", {"low-re", "beetstra"}, "low-re"}}, opts));
    beetstra_form_ = options().at("form") == "beetstra";
  }
  std::string name() const override { return "yin-sundaresan"; }
  bool polydisperse() const override { return true; }

  Result evaluate(const Fluid &fluid, const Mixture &mix, const Particle &p, double slip) const override
  {
    validate_common(name(), fluid, mix, p, slip);
    const PolydisperseBed b = polydisperse_bed(fluid, mix, p, slip);
    const double eps = b.eps, phi = b.phi, y = b.y;
    const double F_star = beetstra_form_ ? beetstra_F(eps, b.Re_mean) : vanderhoef_F_low_re(eps);
    const double a = 1.0 - 2.66 * phi + 9.096 * phi * phi - 11.338 * phi * phi * phi;
    const double F = 1.0 / eps + (F_star - 1.0 / eps) * (a * y + (1.0 - a) * y * y);
    return result_from_normalised_drag(name(), F, fluid, b, p, slip);
  }

 private:
  bool beetstra_form_ = false;
};

const DragLawRegistrar registrar("yin-sundaresan", [](const Options &o) -> std::unique_ptr<DragLaw> {
  return std::make_unique<YinSundaresan>(o);
});

}  // namespace

}  // namespace fluidbed::drag::detail
