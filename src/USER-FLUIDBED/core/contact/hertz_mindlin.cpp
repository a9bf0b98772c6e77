// Hertz-Mindlin contact model of thesis Table 4-1; see hertz_mindlin.h for the equations.
#include "contact/hertz_mindlin.h"

#include <cmath>

namespace fluidbed {
namespace contact {

double effective_modulus(double e, double nu) { return e / (2.0 * (1.0 - nu * nu)); }

double effective_shear_modulus(double e, double nu) {
  const double g = e / (2.0 * (1.0 + nu));
  return g / (2.0 * (2.0 - nu));
}

const char *invalid_coefficient(const InteractionCoefficients &c) {
  if (!(c.youngs_modulus > 0.0)) return "E";
  if (!(c.poisson_ratio >= 0.0 && c.poisson_ratio < 0.5)) return "nu";
  if (!(c.friction >= 0.0)) return "mu_s";
  if (!(c.normal_damping >= 0.0)) return "c_n";
  if (!(c.tangential_damping >= 0.0)) return "c_t";
  if (!(c.rolling_friction >= 0.0)) return "mu_r";
  return nullptr;
}

ModelConstants model_constants(const InteractionCoefficients &c) {
  ModelConstants m;
  m.coeff = c;
  m.estar = effective_modulus(c.youngs_modulus, c.poisson_ratio);
  m.gstar = effective_shear_modulus(c.youngs_modulus, c.poisson_ratio);
  m.hertz_factor = 4.0 / 3.0 * m.estar;  // F_cn = (4/3 E*) sqrt(R* delta) delta
  m.dt_max_factor = c.friction * (2.0 - c.poisson_ratio) / (2.0 * (1.0 - c.poisson_ratio));
  return m;
}

ContactForces HertzMindlinModel::evaluate(const ContactGeometry &g, const ContactKinematics &k,
                                          const InteractionCoefficients &c, double dt,
                                          double *h, bool update_history) const {
  return evaluate_contact(g, k, model_constants(c), options_, dt, h, update_history);
}

}  // namespace contact
}  // namespace fluidbed
