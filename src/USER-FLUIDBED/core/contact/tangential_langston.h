// Tangential sub-model "langston" (the thesis' law; Langston et al. 1995, thesis Table 4-1 with
// Tables 2-3 / 3-1 for the elastic force):
//   delta_t,max = mu_s (2 - nu) / (2 (1 - nu)) delta_n
//   F_ct = mu_s F_cn [1 - (1 - min(|delta_t|, delta_t,max) / delta_t,max)^(3/2)], along -delta_t
//   eta_t = c_t sqrt(6 mu_s m_ij F_cn sqrt(1 - |delta_t|/delta_t,max) / delta_t,max)
//   |delta_t| >= delta_t,max: sliding, f_t = -mu_s F_cn delta_t/|delta_t|, |delta_t| held at
//   delta_t,max so that a reversal unloads from the Coulomb limit.
// The history delta_t is rotated into the current tangent plane keeping its length, then advanced
// by u_t dt. The formulas are those of contact_formulas_body.h, which the SIMD sphere kernels share.
#pragma once

#include "contact/contact_model_types.h"

namespace fluidbed {
namespace contact {

namespace detail {
// Rotate the stored tangential displacement into the current tangent plane, keeping its length
// (Luding 2008, Granular Matter 10:235, Eq. 17), always (the langston law): |h| before / after as
// one square root (formulas::length_keeping_factor).
inline void rotate_into_tangent_plane(double *h, const Vec3 &n) {
  const double along = h[0] * n[0] + h[1] * n[1] + h[2] * n[2];
  const double before2 = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
  for (int k = 0; k < 3; ++k) h[k] -= along * n[k];
  const double after2 = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
  const double factor = formulas::length_keeping_factor<ScalarOps>(before2, after2);
  for (int k = 0; k < 3; ++k) h[k] *= factor;
}
}  // namespace detail

struct LangstonTangential {
  static constexpr const char *name = "langston";
  static constexpr int history_size = 3;             // delta_t (lab frame, i relative to j)
  static constexpr const char *coefficients = "mu_s c_t";  // with nu through delta_t,max
  static constexpr TangentialModel model = TangentialModel::Langston;

  // f_t of a touching contact from the normal n, the tangential relative velocity u_t, F_cn =
  // f_elastic, delta and m_ij (the other arguments, which the mindlin law uses, are unused);
  // advances the history h if update_history. Returns true when sliding.
  FLUIDBED_ALWAYS_INLINE static bool force(const Vec3 &n, const Vec3 &u_t, double f_elastic, double /*f_normal*/,
                                           double /*eta_n*/, double /*sqrt_rd*/, double delta, double meff,
                                           const ModelConstants &mc, double dt, double *h, bool update_history,
                                           Vec3 &f_t) {
    const InteractionCoefficients &c = mc.coeff;
    f_t = Vec3{0.0, 0.0, 0.0};
    if (!(c.friction > 0.0)) {
      if (update_history) h[0] = h[1] = h[2] = 0.0;
      return false;
    }
    if (update_history) {
      detail::rotate_into_tangent_plane(h, n);
      for (int d = 0; d < 3; ++d) h[d] += u_t[d] * dt;
    }
    const double dt_max = mc.dt_max_factor * delta;  // delta_t,max
    const double hm = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    const double inv_hm = formulas::inverse_or_zero<ScalarOps>(hm);  // direction h / |h|
    if (hm >= dt_max) {
      // Coulomb sliding, f_t = -mu_s F_cn delta_t / |delta_t|; hold |delta_t| at delta_t,max
      const double f = formulas::langston_sliding<ScalarOps>(c.friction, f_elastic, inv_hm);
      for (int d = 0; d < 3; ++d) f_t[d] = f * h[d];
      if (update_history) {
        const double hold = formulas::langston_hold<ScalarOps>(dt_max, inv_hm);
        for (int d = 0; d < 3; ++d) h[d] *= hold;
      }
      return true;
    }
    // |delta_t| < delta_t,max: F_ct and eta_t of the sticking contact
    const formulas::TangentialTerms<ScalarOps> tt =
        formulas::langston_sticking<ScalarOps>(c.friction, c.tangential_damping, meff, f_elastic, hm, inv_hm, dt_max);
    for (int d = 0; d < 3; ++d) f_t[d] = tt.along_h * h[d] - tt.eta_t * u_t[d];
    return false;
  }
};

}  // namespace contact
}  // namespace fluidbed
