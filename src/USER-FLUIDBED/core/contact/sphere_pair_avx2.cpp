// Four contacts at once with AVX2: sphere pairs (sphere_pair_avx2.h) and touching contacts of any
// geometry (general_pair_avx2.h). Everything between the target pragmas is compiled for AVX2 (the
// standard headers are included before, so that none of their inline functions is compiled for AVX2
// here).
#include "contact/general_pair_avx2.h"
#include "contact/sphere_pair_avx2.h"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(FLUIDBED_NO_SIMD)
#include <immintrin.h>

#pragma GCC push_options
#pragma GCC target("avx2")

namespace fluidbed {
namespace contact {
namespace avx2 {
// the instruction-set policy of sphere_pair_simd_body.h
struct Policy {
  using V = __m256d;
  struct V3 {
    V x, y, z;
  };
  static constexpr int width = 4;
  static V set1(double v) { return _mm256_set1_pd(v); }
  static V load(const double *p) { return _mm256_load_pd(p); }
  static void store(double *p, V v) { _mm256_store_pd(p, v); }
  static V add(V a, V b) { return _mm256_add_pd(a, b); }
  static V sub(V a, V b) { return _mm256_sub_pd(a, b); }
  static V mul(V a, V b) { return _mm256_mul_pd(a, b); }
  static V div(V a, V b) { return _mm256_div_pd(a, b); }
  static V sqrt(V a) { return _mm256_sqrt_pd(a); }
  static V neg(V a) { return _mm256_xor_pd(a, _mm256_set1_pd(-0.0)); }  // exact, as -x
  static V gt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OS); }
  static V ge(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GE_OS); }
  static V neq(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_NEQ_UQ); }
  static V band(V a, V b) { return _mm256_and_pd(a, b); }
  static V select(V mask, V yes, V no) { return _mm256_blendv_pd(no, yes, mask); }
  static int movemask(V mask) { return _mm256_movemask_pd(mask); }
  static V div_or_zero(V mask, V a, V b) { return select(mask, div(a, select(mask, b, set1(1.0))), set1(0.0)); }
};
#include "contact/sphere_pair_simd_body.h"
#include "contact/general_pair_simd_body.h"
}  // namespace avx2

void evaluate_sphere_pairs_avx2(const SpherePairBatch4 &b, const ModelOptions &options, double dt,
                                SpherePairForces out[4]) {
  avx2::sphere_pairs_lanes<avx2::Policy>(b, options, dt, out);
}

void evaluate_general_pairs_avx2(const GeneralPairBatch4 &b, const ModelOptions &options, double dt,
                                 GeneralPairForces out[4]) {
  avx2::general_pairs_lanes<avx2::Policy>(b, options, dt, out);
}

}  // namespace contact
}  // namespace fluidbed

#pragma GCC pop_options

namespace fluidbed {
namespace contact {
bool sphere_pairs_avx2_supported() {
  static const bool supported = __builtin_cpu_supports("avx2");
  return supported;
}
bool general_pairs_avx2_supported() { return sphere_pairs_avx2_supported(); }
}  // namespace contact
}  // namespace fluidbed

#else  // no AVX2 kernel in this build

namespace fluidbed {
namespace contact {
bool sphere_pairs_avx2_supported() { return false; }
void evaluate_sphere_pairs_avx2(const SpherePairBatch4 &, const ModelOptions &, double, SpherePairForces *) {}
bool general_pairs_avx2_supported() { return false; }
void evaluate_general_pairs_avx2(const GeneralPairBatch4 &, const ModelOptions &, double, GeneralPairForces *) {}
}  // namespace contact
}  // namespace fluidbed

#endif
