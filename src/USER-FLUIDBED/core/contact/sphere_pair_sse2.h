// Two sphere contacts at once with SSE2 (x86-64): evaluate_sphere_pair (sphere_pair.h) for the
// thesis' default model (Langston tangential law, contact-point levers, history advanced), lane by
// lane the same IEEE operations in the same order, so that each lane gives the same bits as the
// scalar kernel (tests/unit/test_contact_fastpaths.cpp checks this). The square roots and
// divisions, which bound the scalar kernel, run two lanes per instruction (sqrtpd, divpd); the
// branches of the scalar kernel become masks (both sides computed, the taken one selected).
//
// A batch is usable when both pairs overlap (delta > 0 and |d| > 0 in both lanes) and both type
// pairs have friction > 0; the caller checks batch_usable() and falls back to the scalar kernel.
#pragma once

#include "contact/sphere_pair.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#define FLUIDBED_SPHERE_PAIR_SSE2 1

namespace fluidbed {
namespace contact {

// Inputs of two contacts (lanes 0, 1), d = x_j - x_i and the kinematics as for
// evaluate_sphere_pair; h[l] the history of lane l (read and advanced).
struct SpherePairBatch {
  alignas(16) double dx[2], dy[2], dz[2], rsq[2], ri[2], rj[2];
  alignas(16) double vix[2], viy[2], viz[2], vjx[2], vjy[2], vjz[2];
  alignas(16) double wix[2], wiy[2], wiz[2], wjx[2], wjy[2], wjz[2];
  alignas(16) double meff[2];
  double *h[2];
  const ModelConstants *mc[2];
};

namespace sse2 {
struct V3 {
  __m128d x, y, z;
};
inline __m128d load(const double *p) { return _mm_load_pd(p); }
inline __m128d pair(double a, double b) { return _mm_set_pd(b, a); }  // lane 0 = a
inline __m128d neg(__m128d a) { return _mm_xor_pd(a, _mm_set1_pd(-0.0)); }  // exact, as -x
inline __m128d select(__m128d mask, __m128d yes, __m128d no) {
  return _mm_or_pd(_mm_and_pd(mask, yes), _mm_andnot_pd(mask, no));
}
inline __m128d dot(const V3 &a, const V3 &b) {
  return _mm_add_pd(_mm_add_pd(_mm_mul_pd(a.x, b.x), _mm_mul_pd(a.y, b.y)), _mm_mul_pd(a.z, b.z));
}
inline V3 cross(const V3 &a, const V3 &b) {
  return {_mm_sub_pd(_mm_mul_pd(a.y, b.z), _mm_mul_pd(a.z, b.y)),
          _mm_sub_pd(_mm_mul_pd(a.z, b.x), _mm_mul_pd(a.x, b.z)),
          _mm_sub_pd(_mm_mul_pd(a.x, b.y), _mm_mul_pd(a.y, b.x))};
}
inline V3 scale(__m128d s, const V3 &a) {
  return {_mm_mul_pd(s, a.x), _mm_mul_pd(s, a.y), _mm_mul_pd(s, a.z)};
}
inline void store(__m128d v, double &lane0, double &lane1) {
  alignas(16) double t[2];
  _mm_store_pd(t, v);
  lane0 = t[0];
  lane1 = t[1];
}
}  // namespace sse2

// Both lanes overlap and have friction (the scalar kernel's branches that the masks leave out).
inline bool batch_usable(const SpherePairBatch &b) {
  for (int l = 0; l < 2; ++l) {
    const double dist = std::sqrt(b.rsq[l]);
    if (!(b.ri[l] + b.rj[l] - dist > 0.0) || !(dist > 0.0)) return false;
    if (!(b.mc[l]->coeff.friction > 0.0)) return false;
  }
  return true;
}

// The forces of both lanes (out[0], out[1]); requires batch_usable(b) and the default options
// except the damping prefactor.
FLUIDBED_ALWAYS_INLINE void evaluate_sphere_pairs_sse2(const SpherePairBatch &b,
                                                       const ModelOptions &options, double dt,
                                                       SpherePairForces out[2]) {
  using namespace sse2;
  const ModelConstants &m0 = *b.mc[0], &m1 = *b.mc[1];
  const __m128d zero = _mm_setzero_pd(), one = _mm_set1_pd(1.0), half = _mm_set1_pd(0.5);
  const __m128d vdt = _mm_set1_pd(dt);

  const __m128d dist = _mm_sqrt_pd(load(b.rsq));
  const __m128d ri = load(b.ri), rj = load(b.rj);
  const __m128d delta = _mm_sub_pd(_mm_add_pd(ri, rj), dist);
  const __m128d inv = _mm_div_pd(one, dist);
  const V3 n{_mm_mul_pd(load(b.dx), inv), _mm_mul_pd(load(b.dy), inv), _mm_mul_pd(load(b.dz), inv)};
  const __m128d rstar = _mm_div_pd(_mm_mul_pd(ri, rj), _mm_add_pd(ri, rj));
  const __m128d hd = _mm_mul_pd(half, delta);
  const __m128d ai = _mm_sub_pd(ri, hd), aj = _mm_sub_pd(rj, hd);

  const V3 wi{load(b.wix), load(b.wiy), load(b.wiz)}, wj{load(b.wjx), load(b.wjy), load(b.wjz)};
  const V3 w{_mm_add_pd(_mm_mul_pd(ai, wi.x), _mm_mul_pd(aj, wj.x)),
             _mm_add_pd(_mm_mul_pd(ai, wi.y), _mm_mul_pd(aj, wj.y)),
             _mm_add_pd(_mm_mul_pd(ai, wi.z), _mm_mul_pd(aj, wj.z))};
  const V3 wxn = cross(w, n);
  const V3 u{_mm_add_pd(_mm_sub_pd(load(b.vix), load(b.vjx)), wxn.x),
             _mm_add_pd(_mm_sub_pd(load(b.viy), load(b.vjy)), wxn.y),
             _mm_add_pd(_mm_sub_pd(load(b.viz), load(b.vjz)), wxn.z)};
  const __m128d u_normal = dot(u, n);
  const V3 u_t{_mm_sub_pd(u.x, _mm_mul_pd(u_normal, n.x)), _mm_sub_pd(u.y, _mm_mul_pd(u_normal, n.y)),
               _mm_sub_pd(u.z, _mm_mul_pd(u_normal, n.z))};

  const __m128d meff = load(b.meff);
  const __m128d sqrt_rd = _mm_sqrt_pd(_mm_mul_pd(rstar, delta));
  const __m128d f_elastic =
      _mm_mul_pd(_mm_mul_pd(pair(m0.hertz_factor, m1.hertz_factor), sqrt_rd), delta);
  const __m128d eta_n = _mm_mul_pd(
      pair(m0.coeff.normal_damping, m1.coeff.normal_damping),
      _mm_sqrt_pd(_mm_mul_pd(
          _mm_mul_pd(_mm_mul_pd(_mm_set1_pd(options.normal_damping_prefactor), meff),
                     pair(m0.estar, m1.estar)),
          sqrt_rd)));
  const __m128d f_normal = _mm_add_pd(f_elastic, _mm_mul_pd(eta_n, u_normal));

  // history: rotate into the tangent plane keeping its length, then advance by u_t dt
  V3 h{pair(b.h[0][0], b.h[1][0]), pair(b.h[0][1], b.h[1][1]), pair(b.h[0][2], b.h[1][2])};
  const __m128d along = dot(h, n);
  const __m128d before2 = dot(h, h);
  h = {_mm_sub_pd(h.x, _mm_mul_pd(along, n.x)), _mm_sub_pd(h.y, _mm_mul_pd(along, n.y)),
       _mm_sub_pd(h.z, _mm_mul_pd(along, n.z))};
  const __m128d after2 = dot(h, h);
  const __m128d after_pos = _mm_cmpgt_pd(after2, zero);
  const __m128d factor =
      select(after_pos, _mm_sqrt_pd(_mm_div_pd(before2, select(after_pos, after2, one))), zero);
  h = scale(factor, h);
  h = {_mm_add_pd(h.x, _mm_mul_pd(u_t.x, vdt)), _mm_add_pd(h.y, _mm_mul_pd(u_t.y, vdt)),
       _mm_add_pd(h.z, _mm_mul_pd(u_t.z, vdt))};

  const __m128d mu = pair(m0.coeff.friction, m1.coeff.friction);
  const __m128d dt_max = _mm_mul_pd(pair(m0.dt_max_factor, m1.dt_max_factor), delta);
  const __m128d hm = _mm_sqrt_pd(dot(h, h));
  const __m128d hm_pos = _mm_cmpgt_pd(hm, zero);
  const __m128d inv_hm = select(hm_pos, _mm_div_pd(one, select(hm_pos, hm, one)), zero);
  const __m128d sliding = _mm_cmpge_pd(hm, dt_max);
  // sticking (|h| < dt_max); in sliding lanes these are unused (remaining < 0 gives NaN there)
  const __m128d inv_dt_max = _mm_div_pd(one, dt_max);
  const __m128d remaining = _mm_sub_pd(one, _mm_mul_pd(hm, inv_dt_max));
  const __m128d sqrt_remaining = _mm_sqrt_pd(remaining);
  const __m128d f_et = _mm_mul_pd(_mm_mul_pd(mu, f_elastic),
                                  _mm_sub_pd(one, _mm_mul_pd(remaining, sqrt_remaining)));
  const __m128d eta_t = _mm_mul_pd(
      pair(m0.coeff.tangential_damping, m1.coeff.tangential_damping),
      _mm_sqrt_pd(_mm_mul_pd(
          _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(_mm_mul_pd(_mm_set1_pd(6.0), mu), meff), f_elastic),
                     sqrt_remaining),
          inv_dt_max)));
  const __m128d along_stick = _mm_mul_pd(neg(f_et), inv_hm);
  // sliding: f_t = (-mu F_cn / |h|) h, h held at dt_max
  const __m128d along_slide = _mm_mul_pd(_mm_mul_pd(neg(mu), f_elastic), inv_hm);
  const __m128d along_h = select(sliding, along_slide, along_stick);
  const __m128d eta_u = select(sliding, zero, eta_t);
  const V3 f_t{_mm_sub_pd(_mm_mul_pd(along_h, h.x), _mm_mul_pd(eta_u, u_t.x)),
               _mm_sub_pd(_mm_mul_pd(along_h, h.y), _mm_mul_pd(eta_u, u_t.y)),
               _mm_sub_pd(_mm_mul_pd(along_h, h.z), _mm_mul_pd(eta_u, u_t.z))};
  const __m128d hold = select(sliding, _mm_mul_pd(dt_max, inv_hm), one);
  const V3 h_new = scale(hold, h);

  const V3 force{_mm_sub_pd(f_t.x, _mm_mul_pd(f_normal, n.x)), _mm_sub_pd(f_t.y, _mm_mul_pd(f_normal, n.y)),
                 _mm_sub_pd(f_t.z, _mm_mul_pd(f_normal, n.z))};
  const V3 nxf = cross(n, f_t);
  // rolling friction M_r = -mu_r F_cn w/|w|, w = w_i - w_j (zero for mu_r = 0 or w = 0)
  const V3 w_rel{_mm_sub_pd(wi.x, wj.x), _mm_sub_pd(wi.y, wj.y), _mm_sub_pd(wi.z, wj.z)};
  const __m128d mu_r = pair(m0.coeff.rolling_friction, m1.coeff.rolling_friction);
  const __m128d wm = _mm_sqrt_pd(dot(w_rel, w_rel));
  const __m128d roll_on = _mm_and_pd(_mm_cmpneq_pd(mu_r, zero), _mm_cmpneq_pd(wm, zero));
  const __m128d roll = select(
      roll_on,
      _mm_div_pd(_mm_mul_pd(neg(mu_r), f_elastic), select(roll_on, wm, one)), zero);
  const V3 m_roll = scale(roll, w_rel);
  const V3 ti{_mm_add_pd(_mm_mul_pd(ai, nxf.x), m_roll.x), _mm_add_pd(_mm_mul_pd(ai, nxf.y), m_roll.y),
              _mm_add_pd(_mm_mul_pd(ai, nxf.z), m_roll.z)};
  const V3 tj{_mm_sub_pd(_mm_mul_pd(aj, nxf.x), m_roll.x), _mm_sub_pd(_mm_mul_pd(aj, nxf.y), m_roll.y),
              _mm_sub_pd(_mm_mul_pd(aj, nxf.z), m_roll.z)};

  store(force.x, out[0].force_i[0], out[1].force_i[0]);
  store(force.y, out[0].force_i[1], out[1].force_i[1]);
  store(force.z, out[0].force_i[2], out[1].force_i[2]);
  store(ti.x, out[0].torque_i[0], out[1].torque_i[0]);
  store(ti.y, out[0].torque_i[1], out[1].torque_i[1]);
  store(ti.z, out[0].torque_i[2], out[1].torque_i[2]);
  store(tj.x, out[0].torque_j[0], out[1].torque_j[0]);
  store(tj.y, out[0].torque_j[1], out[1].torque_j[1]);
  store(tj.z, out[0].torque_j[2], out[1].torque_j[2]);
  store(f_elastic, out[0].normal_elastic, out[1].normal_elastic);
  store(h_new.x, b.h[0][0], b.h[1][0]);
  store(h_new.y, b.h[0][1], b.h[1][1]);
  store(h_new.z, b.h[0][2], b.h[1][2]);
  const int slide_bits = _mm_movemask_pd(sliding);
  out[0].sliding = (slide_bits & 1) != 0;
  out[1].sliding = (slide_bits & 2) != 0;
}

}  // namespace contact
}  // namespace fluidbed
#endif
