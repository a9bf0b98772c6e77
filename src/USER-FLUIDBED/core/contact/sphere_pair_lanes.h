// Inputs of W sphere contacts at once (lanes 0..W-1) for the SIMD forms of evaluate_sphere_pair
// (sphere_pair.h): d = x_j - x_i and the kinematics as for evaluate_sphere_pair, h[l] the history
// of lane l (read and advanced), mc[l] its type pair's constants. W = 2: SSE2
// (sphere_pair_sse2.h), W = 4: AVX2 (sphere_pair_avx2.h); both run the one body of
// sphere_pair_simd_body.h.
#pragma once

#include "contact/sphere_pair.h"

namespace fluidbed {
namespace contact {

template <int W> struct SpherePairLanes {
  static constexpr int width = W;
  alignas(32) double dx[W], dy[W], dz[W], rsq[W], ri[W], rj[W];
  alignas(32) double vix[W], viy[W], viz[W], vjx[W], vjy[W], vjz[W];
  alignas(32) double wix[W], wiy[W], wiz[W], wjx[W], wjy[W], wjz[W];
  alignas(32) double meff[W];
  double *h[W];
  const ModelConstants *mc[W];
};

// Every lane overlaps (delta > 0, |d| > 0) and has friction: the branches of the scalar kernel
// that the SIMD body's masks leave out. Otherwise the caller runs the lanes through the scalar
// kernel.
template <int W> inline bool lanes_usable(const SpherePairLanes<W> &b) {
  for (int l = 0; l < W; ++l) {
    const double dist = std::sqrt(b.rsq[l]);
    if (!(b.ri[l] + b.rj[l] - dist > 0.0) || !(dist > 0.0)) return false;
    if (!(b.mc[l]->coeff.friction > 0.0)) return false;
  }
  return true;
}

}  // namespace contact
}  // namespace fluidbed
