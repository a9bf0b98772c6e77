// The body of the SIMD general-contact kernel: evaluate_contact<LangstonTangential> (hertz_mindlin.h,
// with tangential_langston.h) for touching contacts of any geometry with the thesis' options, on the
// W lanes of a GeneralPairLanes<W>, lane by lane the same IEEE operations in the same order as the
// scalar kernel, so that each lane gives its bits (tests/unit/test_contact_fastpaths.cpp). The
// sticking / sliding branch becomes a mask (both sides computed, the taken one selected).
//
// Included inside an instruction set's namespace after its policy S and sphere_pair_simd_body.h
// (the formulas of contact_formulas_body.h and the lane helpers lanes_dot, lanes_cross, lanes_scale,
// lanes_of): no include guard on purpose, no includes. Requires every lane to satisfy
// general_lane_usable and the options general_lanes_options.
template <class S>
inline void general_pairs_lanes(const GeneralPairLanes<S::width> &b, const ModelOptions &options, double dt,
                                GeneralPairForces *out) {
  using V = typename S::V;
  using V3 = typename S::V3;
  constexpr int W = S::width;
  const V vdt = S::set1(dt);

  const V3 n{S::load(b.nx), S::load(b.ny), S::load(b.nz)};
  const V delta = S::load(b.delta), rstar = S::load(b.rstar);
  const V3 li{S::load(b.lix), S::load(b.liy), S::load(b.liz)}, lj{S::load(b.ljx), S::load(b.ljy), S::load(b.ljz)};
  const V3 wi{S::load(b.wix), S::load(b.wiy), S::load(b.wiz)}, wj{S::load(b.wjx), S::load(b.wjy), S::load(b.wjz)};

  // relative velocity of i's material point at the contact with respect to j's:
  // u = (v_i + w_i x l_i) - (v_j + w_j x l_j)
  const V3 wxli = lanes_cross<S>(wi, li), wxlj = lanes_cross<S>(wj, lj);
  const V3 ui{S::add(S::load(b.vix), wxli.x), S::add(S::load(b.viy), wxli.y), S::add(S::load(b.viz), wxli.z)};
  const V3 uj{S::add(S::load(b.vjx), wxlj.x), S::add(S::load(b.vjy), wxlj.y), S::add(S::load(b.vjz), wxlj.z)};
  const V3 u{S::sub(ui.x, uj.x), S::sub(ui.y, uj.y), S::sub(ui.z, uj.z)};
  const auto nl = normal_lanes<S>(b, u, n, rstar, delta, options);
  const V3 &u_t = nl.u_t;
  const V meff = nl.meff, f_elastic = nl.f_elastic, f_normal = nl.f_normal;

  // the history and the tangential force (langston_lanes of sphere_pair_simd_body.h)
  const V3 h{S::load(b.hx), S::load(b.hy), S::load(b.hz)};
  const auto lt = langston_lanes<S>(b, h, n, u_t, delta, meff, f_elastic, vdt);
  const V3 &f_t = lt.f_t, &h_new = lt.h_new;
  const auto &sliding = lt.sliding;

  // force on i: -(F_cn + eta_n u_n) n + f_t; torques l_i x f_i + M_r and l_j x (-f_i) - M_r
  const V3 force{S::sub(f_t.x, S::mul(f_normal, n.x)), S::sub(f_t.y, S::mul(f_normal, n.y)),
                 S::sub(f_t.z, S::mul(f_normal, n.z))};
  const V3 w_rel{S::sub(wi.x, wj.x), S::sub(wi.y, wj.y), S::sub(wi.z, wj.z)};
  const V mu_r = lanes_of<S>(b, &InteractionCoefficients::rolling_friction);
  const V wm = S::sqrt(lanes_dot<S>(w_rel, w_rel));
  const V3 m_roll = lanes_scale<S>(formulas::rolling_factor<S>(mu_r, f_elastic, wm), w_rel);
  const V3 lxf = lanes_cross<S>(li, force);
  const V3 minus_f{S::neg(force.x), S::neg(force.y), S::neg(force.z)};
  const V3 ljxf = lanes_cross<S>(lj, minus_f);
  const V3 ti{S::add(lxf.x, m_roll.x), S::add(lxf.y, m_roll.y), S::add(lxf.z, m_roll.z)};
  const V3 tj{S::sub(ljxf.x, m_roll.x), S::sub(ljxf.y, m_roll.y), S::sub(ljxf.z, m_roll.z)};

  alignas(32) double o[13][W];
  const V outs[13] = {force.x, force.y, force.z, ti.x, ti.y, ti.z, tj.x, tj.y, tj.z, f_elastic, h_new.x, h_new.y, h_new.z};
  for (int k = 0; k < 13; ++k) S::store(o[k], outs[k]);
  const int slide_bits = S::movemask(sliding);
  for (int l = 0; l < W; ++l) {
    GeneralPairForces &r = out[l];
    for (int k = 0; k < 3; ++k) {
      r.force_i[k] = o[k][l];
      r.torque_i[k] = o[3 + k][l];
      r.torque_j[k] = o[6 + k][l];
      r.history[k] = o[10 + k][l];
    }
    r.normal_elastic = o[9][l];
    r.sliding = (slide_bits >> l & 1) != 0;
  }
}
