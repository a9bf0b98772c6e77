// Hertz-Mindlin contact model of thesis Table 4-1; see hertz_mindlin.h for the equations.
#include "contact/hertz_mindlin.h"

#include <cmath>

namespace fluidbed {
namespace contact {

using detail::dot;
using detail::scale;

double effective_modulus(double e, double nu) { return e / (2.0 * (1.0 - nu * nu)); }

double effective_shear_modulus(double e, double nu) {
  const double g = e / (2.0 * (1.0 + nu));
  return g / (2.0 * (2.0 - nu));
}

double hertz_normal_force(double estar, double rstar, double delta) {
  return 4.0 / 3.0 * estar * std::sqrt(rstar * delta) * delta;
}

double normal_damping_coefficient(double c_n, double prefactor, double meff, double estar,
                                  double rstar, double delta) {
  return c_n * std::sqrt(prefactor * meff * estar * std::sqrt(rstar * delta));
}

double langston_max_tangential_displacement(double mu_s, double nu, double delta) {
  return mu_s * (2.0 - nu) / (2.0 * (1.0 - nu)) * delta;
}

double langston_tangential_elastic_force(double mu_s, double fcn, double dt, double dt_max) {
  const double remaining = 1.0 - std::fmin(dt, dt_max) / dt_max;
  return mu_s * fcn * (1.0 - remaining * std::sqrt(remaining));
}

double langston_tangential_damping_coefficient(double c_t, double mu_s, double meff, double fcn,
                                               double dt, double dt_max) {
  const double remaining = std::fmax(0.0, 1.0 - dt / dt_max);
  return c_t * std::sqrt(6.0 * mu_s * meff * fcn * std::sqrt(remaining) / dt_max);
}

double mindlin_tangential_stiffness(double gstar, double rstar, double delta) {
  return 8.0 * gstar * std::sqrt(rstar * delta);
}

Vec3 rolling_friction_torque(double mu_r, double fcn, const Vec3 &w) {
  const double wm = std::sqrt(dot(w, w));
  if (mu_r == 0.0 || wm == 0.0) return {0.0, 0.0, 0.0};
  return scale(-mu_r * fcn / wm, w);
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
  m.hertz_factor = 4.0 / 3.0 * m.estar;  // as in hertz_normal_force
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
