// The Hertz-Mindlin formulas of thesis Table 4-1 (equations at the top of hertz_mindlin.h), the body
// of namespace formulas (see contact_formulas.h). Written once over an arithmetic policy S and
// included once per instruction set: by contact_formulas.h for the scalar kernels, and by
// sphere_pair_simd_body.h inside each SIMD namespace (sse2, avx2), so that the AVX2 instantiations
// are compiled for AVX2 (a template defined outside sphere_pair_avx2.cpp's target region could not
// inline the AVX2 intrinsics). No include guard on purpose; no includes (S::sqrt etc. come from S).

// Normal force of a touching contact: F_cn = (4/3 E*) sqrt(R* delta) delta (Hertz) and
// eta_n = c_n sqrt(P m_ij E* sqrt(R* delta)) (thesis Table 4-1; P the damping prefactor), with
// sqrt(R* delta) shared; the normal force magnitude on i along -n is F_cn + eta_n u_n.
template <class S> struct NormalTerms {  // (over S, not S::V: a vector type loses its attributes as a template argument)
  using V = typename S::V;
  V sqrt_rd;    // sqrt(R* delta)
  V f_elastic;  // F_cn
  V eta_n;      // eta_n
  V f_normal;   // F_cn + eta_n u_n
};
template <class S>
FLUIDBED_ALWAYS_INLINE NormalTerms<S> normal_terms(typename S::V rstar, typename S::V delta,
                                               typename S::V u_normal, typename S::V meff,
                                               typename S::V hertz_factor, typename S::V estar,
                                               typename S::V c_n, typename S::V prefactor) {
  NormalTerms<S> t;
  t.sqrt_rd = S::sqrt(S::mul(rstar, delta));
  t.f_elastic = S::mul(S::mul(hertz_factor, t.sqrt_rd), delta);
  t.eta_n = S::mul(c_n, S::sqrt(S::mul(S::mul(S::mul(prefactor, meff), estar), t.sqrt_rd)));
  t.f_normal = S::add(t.f_elastic, S::mul(t.eta_n, u_normal));
  return t;
}

// 1/x for x > 0, else 0 (the direction h/|h| of a zero history is zero).
template <class S> FLUIDBED_ALWAYS_INLINE typename S::V inverse_or_zero(typename S::V x) {
  return S::div_or_zero(S::gt(x, S::set1(0.0)), S::set1(1.0), x);
}

// The factor |h_before| / |h_after| = sqrt(before2 / after2) that restores the length of the
// tangential history after its normal part is removed (Luding 2008, Eq. 17), 0 when nothing is left.
template <class S>
FLUIDBED_ALWAYS_INLINE typename S::V length_keeping_factor(typename S::V before2, typename S::V after2) {
  return S::sqrt(S::div_or_zero(S::gt(after2, S::set1(0.0)), before2, after2));
}

// Langston et al. (1995) tangential law while sticking, |delta_t| < delta_t,max (thesis Table 4-1
// with Tables 2-3/3-1): remaining = 1 - |delta_t|/delta_t,max,
//   F_ct = mu_s F_cn (1 - remaining^(3/2)),  eta_t = c_t sqrt(6 mu_s m_ij F_cn sqrt(remaining) / delta_t,max),
// f_t = -F_ct h/|h| - eta_t u_t: returned as along_h = -F_ct / |h| and eta_t.
template <class S> struct TangentialTerms {
  using V = typename S::V;
  V along_h;  // f_t = along_h h - eta_t u_t
  V eta_t;
};
template <class S>
FLUIDBED_ALWAYS_INLINE TangentialTerms<S> langston_sticking(typename S::V mu, typename S::V c_t,
                                                        typename S::V meff, typename S::V f_elastic,
                                                        typename S::V hm, typename S::V inv_hm,
                                                        typename S::V dt_max) {
  const typename S::V one = S::set1(1.0);
  const typename S::V inv_dt_max = S::div(one, dt_max);
  const typename S::V remaining = S::sub(one, S::mul(hm, inv_dt_max));
  const typename S::V sqrt_remaining = S::sqrt(remaining);
  const typename S::V f_et = S::mul(S::mul(mu, f_elastic), S::sub(one, S::mul(remaining, sqrt_remaining)));
  TangentialTerms<S> t;
  t.eta_t = S::mul(c_t, S::sqrt(S::mul(S::mul(S::mul(S::mul(S::mul(S::set1(6.0), mu), meff), f_elastic),
                                              sqrt_remaining),
                                       inv_dt_max)));
  t.along_h = S::mul(S::neg(f_et), inv_hm);
  return t;
}

// Langston law while sliding, |delta_t| >= delta_t,max: Coulomb, f_t = -mu_s F_cn h/|h| (no
// damping), returned as along_h = -mu_s F_cn / |h|; the history is then held at delta_t,max by the
// factor hold = delta_t,max / |h|.
template <class S>
FLUIDBED_ALWAYS_INLINE typename S::V langston_sliding(typename S::V mu, typename S::V f_elastic, typename S::V inv_hm) {
  return S::mul(S::mul(S::neg(mu), f_elastic), inv_hm);
}
template <class S> FLUIDBED_ALWAYS_INLINE typename S::V langston_hold(typename S::V dt_max, typename S::V inv_hm) {
  return S::mul(dt_max, inv_hm);
}

// Rolling friction M_r = -mu_r F_cn w/|w| (w the relative angular velocity, |w| = wm), returned as
// the factor of w; zero for mu_r = 0 or w = 0.
template <class S>
FLUIDBED_ALWAYS_INLINE typename S::V rolling_factor(typename S::V mu_r, typename S::V f_elastic, typename S::V wm) {
  const typename S::V zero = S::set1(0.0);
  const auto on = S::band(S::neq(mu_r, zero), S::neq(wm, zero));
  return S::div_or_zero(on, S::mul(S::neg(mu_r), f_elastic), wm);
}
