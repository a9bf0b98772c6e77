// Inputs of W touching contacts of any geometry (spheroid pairs: the detector's common normal,
// overlap, R* and contact point) for the SIMD form of evaluate_contact<LangstonTangential>
// (hertz_mindlin.h) with the thesis' options (contact-point levers, history advanced):
// general_pair_simd_body.h, four lanes with AVX2 (general_pair_avx2.h). Per lane l: the geometry,
// the kinematics of ContactKinematics (no wall) as levers from the centres to the contact point,
// h[l] the tangential history (read; the advanced history is returned in GeneralPairForces, the
// caller stores it), mc[l] the type pair's constants.
#pragma once

#include "contact/hertz_mindlin.h"

namespace fluidbed {
namespace contact {

template <int W> struct GeneralPairLanes {
  static constexpr int width = W;
  alignas(32) double nx[W], ny[W], nz[W], delta[W], rstar[W];
  alignas(32) double lix[W], liy[W], liz[W], ljx[W], ljy[W], ljz[W];  // contact point - x_i, - x_j
  alignas(32) double vix[W], viy[W], viz[W], vjx[W], vjy[W], vjz[W];
  alignas(32) double wix[W], wiy[W], wiz[W], wjx[W], wjy[W], wjz[W];
  alignas(32) double meff[W];
  alignas(32) double hx[W], hy[W], hz[W];
  const ModelConstants *mc[W];

  // lane l from one contact (the levers as evaluate_contact forms them: point - x)
  void set(int l, const ContactGeometry &g, const ContactKinematics &k, const double *h,
           const ModelConstants *constants) {
    nx[l] = g.normal[0], ny[l] = g.normal[1], nz[l] = g.normal[2];
    delta[l] = g.overlap, rstar[l] = g.contact_radius;
    lix[l] = g.point[0] - k.x_i[0], liy[l] = g.point[1] - k.x_i[1], liz[l] = g.point[2] - k.x_i[2];
    ljx[l] = g.point[0] - k.x_j[0], ljy[l] = g.point[1] - k.x_j[1], ljz[l] = g.point[2] - k.x_j[2];
    vix[l] = k.v_i[0], viy[l] = k.v_i[1], viz[l] = k.v_i[2];
    vjx[l] = k.v_j[0], vjy[l] = k.v_j[1], vjz[l] = k.v_j[2];
    wix[l] = k.omega_i[0], wiy[l] = k.omega_i[1], wiz[l] = k.omega_i[2];
    wjx[l] = k.omega_j[0], wjy[l] = k.omega_j[1], wjz[l] = k.omega_j[2];
    meff[l] = k.meff;
    hx[l] = h[0], hy[l] = h[1], hz[l] = h[2];
    mc[l] = constants;
  }
};

struct GeneralPairForces {
  Vec3 force_i{0, 0, 0}, torque_i{0, 0, 0}, torque_j{0, 0, 0};
  Vec3 history{0, 0, 0};  // the advanced tangential history
  double normal_elastic = 0.0;
  bool sliding = false;
};

// The options and contact this form covers (else evaluate_contact): the langston law with the thesis'
// contact-point levers, the history advanced (not the setup step), a touching contact of two bodies
// with friction (the frictionless branch of LangstonTangential::force is left to the scalar kernel).
inline bool general_lanes_options(const ModelOptions &o, bool update_history) {
  return update_history && o.tangential == TangentialModel::Langston && o.lever == LeverConvention::ContactPoint;
}
inline bool general_lane_usable(const ContactGeometry &g, const ModelConstants &mc) {
  return g.touching && mc.coeff.friction > 0.0;
}

}  // namespace contact
}  // namespace fluidbed
