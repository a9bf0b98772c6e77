// Tangential sub-model "mindlin": LAMMPS pair granular's "tangential mindlin", for
// cross-validation with LAMMPS (Mindlin 1949; Thornton et al. 2013 as LAMMPS implements it):
//   linear spring k_t = 8 G* sqrt(R* delta_n), G* = G / (2 (2 - nu)), G = E / (2 (1 + nu));
//   damping eta_t = c_t eta_n; Coulomb limit mu_s |F_cn + F_dn|, at which the displacement is
//   reset to the limit (as LAMMPS, even when the history is not advanced).
#pragma once

#include "contact/contact_model_types.h"

namespace fluidbed {
namespace contact {

namespace detail {
// Rotate the stored tangential displacement into the current tangent plane, keeping its length
// (Luding 2008, Eq. 17; as LAMMPS pair granular), skipped when the normal part is negligible
// against the Coulomb limit (as LAMMPS).
inline void rotate_into_tangent_plane(double *h, const Vec3 &n, double normal_stiffness, double coulomb_limit) {
  const double along = h[0] * n[0] + h[1] * n[1] + h[2] * n[2];
  if (!(std::fabs(along) * normal_stiffness > 1e-10 * coulomb_limit)) return;
  const double before = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  for (int k = 0; k < 3; ++k) h[k] -= along * n[k];
  const double after = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  const double factor = after > 0.0 ? before / after : 0.0;
  for (int k = 0; k < 3; ++k) h[k] *= factor;
}
}  // namespace detail

struct MindlinTangential {
  static constexpr const char *name = "mindlin";
  static constexpr int history_size = 3;                   // the tangential displacement
  static constexpr const char *coefficients = "mu_s c_t";  // with E, nu through G*, c_n through eta_n
  static constexpr TangentialModel model = TangentialModel::Mindlin;

  // f_t of a touching contact from n, u_t, the normal force f_normal = F_cn + eta_n u_n, eta_n and
  // sqrt(R* delta); advances h if update_history. Returns true when sliding.
  FLUIDBED_ALWAYS_INLINE static bool force(const Vec3 &n, const Vec3 &u_t, double /*f_elastic*/, double f_normal,
                                           double eta_n, double sqrt_rd, double /*delta*/, double /*meff*/,
                                           const ModelConstants &mc, double dt, double *h, bool update_history,
                                           Vec3 &f_t) {
    const InteractionCoefficients &c = mc.coeff;
    const double k_t = 8.0 * mc.gstar * sqrt_rd;  // k_t = 8 G* sqrt(R* delta)
    const double eta_t = c.tangential_damping * eta_n;
    const double coulomb = c.friction * std::fabs(f_normal);
    if (update_history) {
      detail::rotate_into_tangent_plane(h, n, k_t, coulomb);
      for (int d = 0; d < 3; ++d) h[d] += u_t[d] * dt;
    }
    for (int d = 0; d < 3; ++d) f_t[d] = -k_t * h[d] - eta_t * u_t[d];
    const double ft2 = detail::dot(f_t, f_t);
    if (ft2 > coulomb * coulomb) {  // |f_t| > mu |F_n| (no square root while sticking)
      const double hm2 = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
      if (hm2 != 0.0) {
        const double ratio = coulomb / std::sqrt(ft2), inv_kt = 1.0 / k_t;
        for (int d = 0; d < 3; ++d) {
          f_t[d] *= ratio;
          h[d] = -(f_t[d] + eta_t * u_t[d]) * inv_kt;
        }
      } else {
        f_t = {0.0, 0.0, 0.0};
      }
      return true;
    }
    return false;
  }
};

}  // namespace contact
}  // namespace fluidbed
