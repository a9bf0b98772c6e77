// The Hertz-Mindlin contact law of thesis Table 4-1, formula by formula, written directly from the
// equations (with Tables 2-3 / 3-1 for the tangential elastic force, and Langston et al. 1995): the
// reference the fused contact kernels (core/contact/hertz_mindlin.h, sphere_pair.h and the SIMD
// kernels over contact_formulas_body.h) are tested against. Test code only: the kernels do not
// call these.
#pragma once

#include <algorithm>
#include <cmath>

#include "contact/ellipsoid_contact.h"

namespace fluidbed_test {
namespace contact_ref {

using Vec3 = fluidbed::contact::Vec3;

// F_cn = 4/3 E* sqrt(R*) delta^(3/2).
inline double hertz_normal_force(double estar, double rstar, double delta) {
  return 4.0 / 3.0 * estar * std::sqrt(rstar * delta) * delta;
}
// eta_n = c_n sqrt(P m E* sqrt(R* delta)), P = 8 (Table 4-1) or 6 (Tables 2-3, 3-1).
inline double normal_damping_coefficient(double c_n, double prefactor, double meff, double estar, double rstar,
                                         double delta) {
  return c_n * std::sqrt(prefactor * meff * estar * std::sqrt(rstar * delta));
}
// delta_t,max = mu_s (2 - nu) / (2 (1 - nu)) delta_n.
inline double langston_max_tangential_displacement(double mu_s, double nu, double delta) {
  return mu_s * (2.0 - nu) / (2.0 * (1.0 - nu)) * delta;
}
// F_ct = mu_s F_cn [1 - (1 - min(dt, dt_max)/dt_max)^(3/2)].
inline double langston_tangential_elastic_force(double mu_s, double fcn, double dt, double dt_max) {
  const double remaining = 1.0 - std::fmin(dt, dt_max) / dt_max;
  return mu_s * fcn * (1.0 - std::pow(remaining, 1.5));
}
// eta_t = c_t sqrt(6 mu_s m F_cn sqrt(1 - dt/dt_max) / dt_max), dt < dt_max.
inline double langston_tangential_damping_coefficient(double c_t, double mu_s, double meff, double fcn, double dt,
                                                      double dt_max) {
  const double remaining = std::fmax(0.0, 1.0 - dt / dt_max);
  return c_t * std::sqrt(6.0 * mu_s * meff * fcn * std::sqrt(remaining) / dt_max);
}
// k_t = 8 G* sqrt(R* delta) (Mindlin 1949; LAMMPS pair granular "tangential mindlin").
inline double mindlin_tangential_stiffness(double gstar, double rstar, double delta) {
  return 8.0 * gstar * std::sqrt(rstar * delta);
}
// M_r = -mu_r F_cn w/|w| (zero for w = 0).
inline Vec3 rolling_friction_torque(double mu_r, double fcn, const Vec3 &w) {
  const double wm = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  if (mu_r == 0.0 || wm == 0.0) return {0.0, 0.0, 0.0};
  const double s = -mu_r * fcn / wm;
  return {s * w[0], s * w[1], s * w[2]};
}

}  // namespace contact_ref
}  // namespace fluidbed_test
