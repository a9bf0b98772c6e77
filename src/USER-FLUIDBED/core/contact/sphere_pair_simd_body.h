// The body of the SIMD sphere-contact kernels: evaluate_sphere_pair (sphere_pair.h) for the
// thesis' default model (Langston tangential law, contact-point levers, history advanced) on the
// W lanes of a SpherePairLanes<W>, lane by lane the same IEEE operations in the same order as the
// scalar kernel, so that each lane gives its bits (tests/unit/test_contact_fastpaths.cpp). The
// branches of the scalar kernel become masks (both sides computed, the taken one selected).
//
// Written once over an instruction-set policy S (S::V the vector type, S::V3 three of them, S::width
// the lanes; add,
// sub, mul, div, sqrt, comparisons as masks, select(mask, yes, no), load/store), and included by
// each instruction set's header or source inside its own namespace (sse2, avx2) after defining
// its policy there: no include guard on purpose. Requires lanes_usable(b). The physics formulas
// (normal force, Langston sticking and sliding, the history's length-keeping rotation, rolling
// friction) are those of contact_formulas_body.h, the same text as the scalar kernels', included
// here into this instruction set's namespace; what remains below is the vector algebra of the
// sphere geometry and the lane bookkeeping.
namespace formulas {
#include "contact/contact_formulas_body.h"
}  // namespace formulas
// (a0 c0 + a1 c1) + a2 c2, the cross product and s a, as detail::dot, cross, scale
template <class S> inline typename S::V lanes_dot(const typename S::V3 &a, const typename S::V3 &c) {
  return S::add(S::add(S::mul(a.x, c.x), S::mul(a.y, c.y)), S::mul(a.z, c.z));
}
template <class S>
inline typename S::V3 lanes_cross(const typename S::V3 &a, const typename S::V3 &c) {
  return {S::sub(S::mul(a.y, c.z), S::mul(a.z, c.y)), S::sub(S::mul(a.z, c.x), S::mul(a.x, c.z)),
          S::sub(S::mul(a.x, c.y), S::mul(a.y, c.x))};
}
template <class S> inline typename S::V3 lanes_scale(typename S::V s, const typename S::V3 &a) {
  return {S::mul(s, a.x), S::mul(s, a.y), S::mul(s, a.z)};
}
// a per-lane value of the type pairs' constants (B: SpherePairLanes<W> or GeneralPairLanes<W>)
template <class S, class B> inline typename S::V lanes_of(const B &b, double ModelConstants::*field) {
  alignas(32) double v[B::width];
  for (int l = 0; l < B::width; ++l) v[l] = b.mc[l]->*field;
  return S::load(v);
}
template <class S, class B> inline typename S::V lanes_of(const B &b, double InteractionCoefficients::*field) {
  alignas(32) double v[B::width];
  for (int l = 0; l < B::width; ++l) v[l] = b.mc[l]->coeff.*field;
  return S::load(v);
}

// The normal part of a contact on W lanes (evaluate_contact's order): u_n = u.n, u_t = u - u_n n, and
// the Hertz force with its damping (formulas::normal_terms) from R*, delta and the lanes' m_ij.
template <class S> struct NormalLanes {
  typename S::V3 u_t;
  typename S::V meff, f_elastic, f_normal;
};
template <class S, class B>
inline NormalLanes<S> normal_lanes(const B &b, const typename S::V3 &u, const typename S::V3 &n, typename S::V rstar,
                                   typename S::V delta, const ModelOptions &options) {
  using V = typename S::V;
  const V u_normal = lanes_dot<S>(u, n);
  NormalLanes<S> r;
  r.u_t = {S::sub(u.x, S::mul(u_normal, n.x)), S::sub(u.y, S::mul(u_normal, n.y)), S::sub(u.z, S::mul(u_normal, n.z))};
  r.meff = S::load(b.meff);
  const auto nt = formulas::normal_terms<S>(rstar, delta, u_normal, r.meff, lanes_of<S>(b, &ModelConstants::hertz_factor),
                                            lanes_of<S>(b, &ModelConstants::estar),
                                            lanes_of<S>(b, &InteractionCoefficients::normal_damping),
                                            S::set1(options.normal_damping_prefactor));
  r.f_elastic = nt.f_elastic;
  r.f_normal = nt.f_normal;
  return r;
}

// The langston law on W lanes (LangstonTangential::force with the history advanced, friction > 0):
// the history h rotated into the tangent plane keeping its length (Luding 2008, Eq. 17), advanced by
// u_t dt, then the sticking or sliding force selected per lane by mask (both computed) and the history
// held at delta_t,max while sliding. B: the lanes' constants (lanes_of). The one text of both SIMD kernels.
template <class S> struct LanesTangential {
  typename S::V3 f_t, h_new;
  decltype(S::ge(S::set1(0.0), S::set1(0.0))) sliding;
};
template <class S, class B>
inline LanesTangential<S> langston_lanes(const B &b, typename S::V3 h, const typename S::V3 &n,
                                        const typename S::V3 &u_t, typename S::V delta, typename S::V meff,
                                        typename S::V f_elastic, typename S::V vdt) {
  using V = typename S::V;
  using V3 = typename S::V3;
  const V zero = S::set1(0.0), one = S::set1(1.0);
  const V along = lanes_dot<S>(h, n);
  const V before2 = lanes_dot<S>(h, h);
  h = V3{S::sub(h.x, S::mul(along, n.x)), S::sub(h.y, S::mul(along, n.y)), S::sub(h.z, S::mul(along, n.z))};
  const V after2 = lanes_dot<S>(h, h);
  h = lanes_scale<S>(formulas::length_keeping_factor<S>(before2, after2), h);
  h = V3{S::add(h.x, S::mul(u_t.x, vdt)), S::add(h.y, S::mul(u_t.y, vdt)), S::add(h.z, S::mul(u_t.z, vdt))};

  const V mu = lanes_of<S>(b, &InteractionCoefficients::friction);
  const V dt_max = S::mul(lanes_of<S>(b, &ModelConstants::dt_max_factor), delta);
  const V hm = S::sqrt(lanes_dot<S>(h, h));
  const V inv_hm = formulas::inverse_or_zero<S>(hm);
  const auto sliding = S::ge(hm, dt_max);
  // sticking (|h| < dt_max); in sliding lanes these are unused (remaining < 0 gives NaN there)
  const auto stick = formulas::langston_sticking<S>(mu, lanes_of<S>(b, &InteractionCoefficients::tangential_damping),
                                                    meff, f_elastic, hm, inv_hm, dt_max);
  // sliding: f_t = (-mu F_cn / |h|) h, h held at dt_max
  const V along_h = S::select(sliding, formulas::langston_sliding<S>(mu, f_elastic, inv_hm), stick.along_h);
  const V eta_u = S::select(sliding, zero, stick.eta_t);
  const V3 f_t{S::sub(S::mul(along_h, h.x), S::mul(eta_u, u_t.x)),
               S::sub(S::mul(along_h, h.y), S::mul(eta_u, u_t.y)),
               S::sub(S::mul(along_h, h.z), S::mul(eta_u, u_t.z))};
  const V hold = S::select(sliding, formulas::langston_hold<S>(dt_max, inv_hm), one);
  return LanesTangential<S>{f_t, lanes_scale<S>(hold, h), sliding};
}

template <class S>
inline void sphere_pairs_lanes(const SpherePairLanes<S::width> &b, const ModelOptions &options,
                               double dt, SpherePairForces *out) {
  using V = typename S::V;
  constexpr int W = S::width;
  using V3 = typename S::V3;
  const V zero = S::set1(0.0), one = S::set1(1.0), half = S::set1(0.5);
  const V vdt = S::set1(dt);

  const V dist = S::sqrt(S::load(b.rsq));
  const V ri = S::load(b.ri), rj = S::load(b.rj);
  const V delta = S::sub(S::add(ri, rj), dist);
  const V inv = S::div(one, dist);
  const V3 n{S::mul(S::load(b.dx), inv), S::mul(S::load(b.dy), inv), S::mul(S::load(b.dz), inv)};
  const V rstar = S::div(S::mul(ri, rj), S::add(ri, rj));
  const V hd = S::mul(half, delta);
  const V ai = S::sub(ri, hd), aj = S::sub(rj, hd);

  const V3 wi{S::load(b.wix), S::load(b.wiy), S::load(b.wiz)}, wj{S::load(b.wjx), S::load(b.wjy), S::load(b.wjz)};
  const V3 w{S::add(S::mul(ai, wi.x), S::mul(aj, wj.x)), S::add(S::mul(ai, wi.y), S::mul(aj, wj.y)),
             S::add(S::mul(ai, wi.z), S::mul(aj, wj.z))};
  const V3 wxn = lanes_cross<S>(w, n);
  const V3 u{S::add(S::sub(S::load(b.vix), S::load(b.vjx)), wxn.x),
             S::add(S::sub(S::load(b.viy), S::load(b.vjy)), wxn.y),
             S::add(S::sub(S::load(b.viz), S::load(b.vjz)), wxn.z)};
  const auto nl = normal_lanes<S>(b, u, n, rstar, delta, options);
  const V3 &u_t = nl.u_t;
  const V meff = nl.meff, f_elastic = nl.f_elastic, f_normal = nl.f_normal;

  // history: rotate into the tangent plane keeping its length, then advance by u_t dt
  V3 h;
  {
    alignas(32) double hx[W], hy[W], hz[W];
    for (int l = 0; l < W; ++l) hx[l] = b.h[l][0], hy[l] = b.h[l][1], hz[l] = b.h[l][2];
    h = V3{S::load(hx), S::load(hy), S::load(hz)};
  }
  const auto lt = langston_lanes<S>(b, h, n, u_t, delta, meff, f_elastic, vdt);
  const V3 &f_t = lt.f_t, &h_new = lt.h_new;
  const auto &sliding = lt.sliding;

  const V3 force{S::sub(f_t.x, S::mul(f_normal, n.x)), S::sub(f_t.y, S::mul(f_normal, n.y)),
                 S::sub(f_t.z, S::mul(f_normal, n.z))};
  const V3 nxf = lanes_cross<S>(n, f_t);
  // rolling friction M_r = -mu_r F_cn w/|w|, w = w_i - w_j (zero for mu_r = 0 or w = 0)
  const V3 w_rel{S::sub(wi.x, wj.x), S::sub(wi.y, wj.y), S::sub(wi.z, wj.z)};
  const V mu_r = lanes_of<S>(b, &InteractionCoefficients::rolling_friction);
  const V wm = S::sqrt(lanes_dot<S>(w_rel, w_rel));
  const V roll = formulas::rolling_factor<S>(mu_r, f_elastic, wm);
  const V3 m_roll = lanes_scale<S>(roll, w_rel);
  const V3 ti{S::add(S::mul(ai, nxf.x), m_roll.x), S::add(S::mul(ai, nxf.y), m_roll.y),
              S::add(S::mul(ai, nxf.z), m_roll.z)};
  const V3 tj{S::sub(S::mul(aj, nxf.x), m_roll.x), S::sub(S::mul(aj, nxf.y), m_roll.y),
              S::sub(S::mul(aj, nxf.z), m_roll.z)};

  alignas(32) double o[16][W];
  const V outs[16] = {force.x, force.y, force.z, ti.x, ti.y, ti.z, tj.x, tj.y, tj.z,
                      f_elastic, h_new.x, h_new.y, h_new.z, zero, zero, zero};
  for (int k = 0; k < 13; ++k) S::store(o[k], outs[k]);
  const int slide_bits = S::movemask(sliding);
  for (int l = 0; l < W; ++l) {
    SpherePairForces &r = out[l];
    for (int k = 0; k < 3; ++k) {
      r.force_i[k] = o[k][l];
      r.torque_i[k] = o[3 + k][l];
      r.torque_j[k] = o[6 + k][l];
      b.h[l][k] = o[10 + k][l];
    }
    r.normal_elastic = o[9][l];
    r.sliding = (slide_bits >> l & 1) != 0;
  }
}
