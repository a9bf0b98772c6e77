// Four warm-started ellipsoid contacts at once with AVX2; see ellipsoid_contact_batch.h. Every
// expression below transcribes one of ellipsoid_contact.cpp (OverlapFunction::evaluate,
// iteration_step, final_newton_step, touching_geometry, contact_radius) with the same operation
// order; the comments name the scalar piece.
#include "contact/ellipsoid_contact_batch.h"

#include <cstddef>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(FLUIDBED_NO_SIMD)
#define FLUIDBED_WARM_BATCH_AVX2 1
#include <immintrin.h>
#endif

namespace fluidbed {
namespace contact {

#ifdef FLUIDBED_WARM_BATCH_AVX2

namespace {

// the pieces are compiled for AVX2 (no FMA: products and sums stay separately rounded, as in the
// scalar build) and inlined into the kernel
#define FB_AVX2 static inline __attribute__((target("avx2"), always_inline))

struct V3 {
  __m256d x, y, z;
};

FB_AVX2 __m256d vset(double v) { return _mm256_set1_pd(v); }
FB_AVX2 __m256d add(__m256d a, __m256d b) { return _mm256_add_pd(a, b); }
FB_AVX2 __m256d sub(__m256d a, __m256d b) { return _mm256_sub_pd(a, b); }
FB_AVX2 __m256d mul(__m256d a, __m256d b) { return _mm256_mul_pd(a, b); }
FB_AVX2 __m256d div(__m256d a, __m256d b) { return _mm256_div_pd(a, b); }
// a . b as (a0 b0 + a1 b1) + a2 b2 (dot3)
FB_AVX2 __m256d dot(const V3 &a, const V3 &b) {
  return add(add(mul(a.x, b.x), mul(a.y, b.y)), mul(a.z, b.z));
}
// packed symmetric m (xx, yy, zz, xy, xz, yz) times v (sym_mul)
FB_AVX2 V3 sym_mul(const __m256d *m, const V3 &v) {
  return {add(add(mul(m[0], v.x), mul(m[3], v.y)), mul(m[4], v.z)),
          add(add(mul(m[3], v.x), mul(m[1], v.y)), mul(m[5], v.z)),
          add(add(mul(m[4], v.x), mul(m[5], v.y)), mul(m[2], v.z))};
}
FB_AVX2 __m256d less(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
FB_AVX2 __m256d greater(__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
FB_AVX2 __m256d select(__m256d mask, __m256d yes, __m256d no) { return _mm256_blendv_pd(no, yes, mask); }

// columns of a 4 x 4 block: rows r[l] (lane l's four consecutive doubles) -> c[k] (element k of
// every lane)
FB_AVX2 void transpose(const double *r0, const double *r1, const double *r2, const double *r3,
                       __m256d *c) {
  const __m256d a0 = _mm256_loadu_pd(r0), a1 = _mm256_loadu_pd(r1), a2 = _mm256_loadu_pd(r2),
                a3 = _mm256_loadu_pd(r3);
  const __m256d t0 = _mm256_unpacklo_pd(a0, a1), t1 = _mm256_unpackhi_pd(a0, a1),
                t2 = _mm256_unpacklo_pd(a2, a3), t3 = _mm256_unpackhi_pd(a2, a3);
  c[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
  c[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
  c[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
  c[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}

// centre, bound, M and Q of four prepared ellipsoids: the first 16 doubles of the struct
struct Bodies {
  __m256d cx, cy, cz, bound;
  __m256d m[6], q[6];
};
FB_AVX2 void load_bodies(const PreparedEllipsoid *const *e, Bodies &out) {
  static_assert(offsetof(PreparedEllipsoid, centre) == 0 && offsetof(PreparedEllipsoid, bound) == 24 &&
                    offsetof(PreparedEllipsoid, shape) == 32 && offsetof(PreparedEllipsoid, inverse) == 80,
                "PreparedEllipsoid layout: centre, bound, shape, inverse as 16 consecutive doubles");
  const double *p[4];
  for (int l = 0; l < 4; ++l) p[l] = reinterpret_cast<const double *>(e[l]);
  __m256d c[4];
  transpose(p[0], p[1], p[2], p[3], c);
  out.cx = c[0], out.cy = c[1], out.cz = c[2], out.bound = c[3];
  transpose(p[0] + 4, p[1] + 4, p[2] + 4, p[3] + 4, c);
  out.m[0] = c[0], out.m[1] = c[1], out.m[2] = c[2], out.m[3] = c[3];
  transpose(p[0] + 8, p[1] + 8, p[2] + 8, p[3] + 8, c);
  out.m[4] = c[0], out.m[5] = c[1], out.q[0] = c[2], out.q[1] = c[3];
  transpose(p[0] + 12, p[1] + 12, p[2] + 12, p[3] + 12, c);
  out.q[2] = c[0], out.q[3] = c[1], out.q[4] = c[2], out.q[5] = c[3];
}

struct Lanes {
  alignas(32) double v[4];
};
FB_AVX2 void store(__m256d x, Lanes &out) { _mm256_store_pd(out.v, x); }

__attribute__((target("avx2"))) unsigned kernel(const WarmDetectionBatch &batch,
                                                const DetectionSettings &settings,
                                                ContactGeometry *out, unsigned candidates) {
  Bodies A, B;
  load_bodies(batch.a, A);
  load_bodies(batch.b, B);
  const __m256d one = vset(1.0), zero = vset(0.0), half = vset(0.5);

  // detect_into: d = c_B - c_A, bounding spheres
  const V3 d{sub(B.cx, A.cx), sub(B.cy, A.cy), sub(B.cz, A.cz)};
  const __m256d dist2 = dot(d, d);
  const __m256d rsum = add(A.bound, B.bound);
  __m256d ok = less(dist2, mul(rsum, rsum));
  const __m256d scale = select(less(A.bound, B.bound), B.bound, A.bound);  // std::max(ra, rb)

  // start_direction: the warm normal as it is when unit to 1e-14, else normalised
  V3 n{_mm256_set_pd(batch.warm[3][0], batch.warm[2][0], batch.warm[1][0], batch.warm[0][0]),
       _mm256_set_pd(batch.warm[3][1], batch.warm[2][1], batch.warm[1][1], batch.warm[0][1]),
       _mm256_set_pd(batch.warm[3][2], batch.warm[2][2], batch.warm[1][2], batch.warm[0][2])};
  {
    const __m256d start2 = dot(n, n);
    const __m256d off = _mm256_andnot_pd(vset(-0.0), sub(start2, one));  // fabs(start2 - 1)
    const __m256d unit = less(off, vset(1e-14));
    const __m256d inv = div(one, _mm256_sqrt_pd(start2));
    n = V3{select(unit, n.x, mul(n.x, inv)), select(unit, n.y, mul(n.y, inv)),
           select(unit, n.z, mul(n.z, inv))};
  }
  const __m256d tol = mul(vset(settings.gradient_tolerance), scale);
  const __m256d tol2 = mul(tol, tol);

  // OverlapFunction::evaluate
  const V3 man = sym_mul(A.m, n), mbn = sym_mul(B.m, n);
  const __m256d sa = _mm256_sqrt_pd(dot(n, man)), sb = _mm256_sqrt_pd(dot(n, mbn));
  const __m256d f = sub(add(sa, sb), dot(n, d));
  const __m256d inv_ab = div(one, mul(sa, sb));
  const __m256d ia = mul(sb, inv_ab), ib = mul(sa, inv_ab);
  const V3 p{mul(man.x, ia), mul(man.y, ia), mul(man.z, ia)};
  const V3 q{mul(mbn.x, ib), mul(mbn.y, ib), mul(mbn.z, ib)};
  const V3 g{sub(add(p.x, q.x), d.x), sub(add(p.y, q.y), d.y), sub(add(p.z, q.z), d.z)};
  ok = _mm256_and_pd(ok, _mm256_cmp_pd(f, zero, _CMP_GE_OQ));  // not separated (f < 0)

  // iteration_step: tangential gradient, not converged
  const __m256d gn = dot(g, n);
  const V3 gt{sub(g.x, mul(gn, n.x)), sub(g.y, mul(gn, n.y)), sub(g.z, mul(gn, n.z))};
  ok = _mm256_and_pd(ok, greater(dot(gt, gt), tol2));
  // Hessian (OverlapFunction::hessian), then A = H - f I + (f + L) n n^T
  __m256d a[6];
  a[0] = add(mul(sub(A.m[0], mul(p.x, p.x)), ia), mul(sub(B.m[0], mul(q.x, q.x)), ib));
  a[1] = add(mul(sub(A.m[1], mul(p.y, p.y)), ia), mul(sub(B.m[1], mul(q.y, q.y)), ib));
  a[2] = add(mul(sub(A.m[2], mul(p.z, p.z)), ia), mul(sub(B.m[2], mul(q.z, q.z)), ib));
  a[3] = add(mul(sub(A.m[3], mul(p.x, p.y)), ia), mul(sub(B.m[3], mul(q.x, q.y)), ib));
  a[4] = add(mul(sub(A.m[4], mul(p.x, p.z)), ia), mul(sub(B.m[4], mul(q.x, q.z)), ib));
  a[5] = add(mul(sub(A.m[5], mul(p.y, p.z)), ia), mul(sub(B.m[5], mul(q.y, q.z)), ib));
  const __m256d c = add(f, scale);
  a[0] = add(a[0], sub(mul(mul(c, n.x), n.x), f));
  a[1] = add(a[1], sub(mul(mul(c, n.y), n.y), f));
  a[2] = add(a[2], sub(mul(mul(c, n.z), n.z), f));
  a[3] = add(a[3], mul(mul(c, n.x), n.y));
  a[4] = add(a[4], mul(mul(c, n.x), n.z));
  a[5] = add(a[5], mul(mul(c, n.y), n.z));
  const __m256d c00 = sub(mul(a[1], a[2]), mul(a[5], a[5])), c11 = sub(mul(a[0], a[2]), mul(a[4], a[4])),
                c22 = sub(mul(a[0], a[1]), mul(a[3], a[3])), c01 = sub(mul(a[4], a[5]), mul(a[3], a[2])),
                c02 = sub(mul(a[3], a[5]), mul(a[4], a[1])), c12 = sub(mul(a[3], a[4]), mul(a[0], a[5]));
  const __m256d det = add(add(mul(a[0], c00), mul(a[3], c01)), mul(a[4], c02));
  ok = _mm256_and_pd(ok, greater(det, zero));
  ok = _mm256_and_pd(ok, greater(sub(add(add(a[0], a[1]), a[2]), scale), zero));  // Newton step
  const __m256d inv_det = div(vset(-1.0), det);
  const V3 s{mul(inv_det, add(add(mul(c00, gt.x), mul(c01, gt.y)), mul(c02, gt.z))),
             mul(inv_det, add(add(mul(c01, gt.x), mul(c11, gt.y)), mul(c12, gt.z))),
             mul(inv_det, add(add(mul(c02, gt.x), mul(c12, gt.y)), mul(c22, gt.z)))};
  const __m256d step2 = dot(s, s);
  // the last step (below final_step; final_step <= 0.5 rad, so the 0.5 rad limit never applies)
  ok = _mm256_and_pd(ok, less(step2, vset(settings.final_step * settings.final_step)));

  // final_newton_step
  const V3 mas = sym_mul(A.m, s), mbs = sym_mul(B.m, s);
  const __m256d ps = dot(p, s), qs = dot(q, s);
  const __m256d shrink = sub(one, mul(half, step2));
  const __m256d f1 = add(f, mul(half, dot(gt, s)));
  const V3 n1{mul(add(n.x, s.x), shrink), mul(add(n.y, s.y), shrink), mul(add(n.z, s.z), shrink)};
  const V3 p1{add(p.x, mul(sub(mas.x, mul(p.x, ps)), ia)), add(p.y, mul(sub(mas.y, mul(p.y, ps)), ia)),
              add(p.z, mul(sub(mas.z, mul(p.z, ps)), ia))};
  const V3 q1{add(q.x, mul(sub(mbs.x, mul(q.x, qs)), ib)), add(q.y, mul(sub(mbs.y, mul(q.y, qs)), ib)),
              add(q.z, mul(sub(mbs.z, mul(q.z, qs)), ib))};
  const __m256d sa1 = dot(p1, n1), sb1 = dot(q1, n1);
  ok = _mm256_and_pd(ok, greater(f1, zero));  // detect_into: overlap > 0

  // touching_geometry: surface points, contact point, R* = 1 / sqrt(n^T adj(W) n)
  const V3 xa{add(A.cx, p1.x), add(A.cy, p1.y), add(A.cz, p1.z)};
  const V3 xb{sub(B.cx, q1.x), sub(B.cy, q1.y), sub(B.cz, q1.z)};
  const V3 xc{mul(half, add(xa.x, xb.x)), mul(half, add(xa.y, xb.y)), mul(half, add(xa.z, xb.z))};
  __m256d w[6];
  for (int k = 0; k < 6; ++k) w[k] = add(mul(sa1, A.q[k]), mul(sb1, B.q[k]));
  const __m256d w00 = sub(mul(w[1], w[2]), mul(w[5], w[5])), w11 = sub(mul(w[0], w[2]), mul(w[4], w[4])),
                w22 = sub(mul(w[0], w[1]), mul(w[3], w[3])), w01 = sub(mul(w[4], w[5]), mul(w[3], w[2])),
                w02 = sub(mul(w[3], w[5]), mul(w[4], w[1])), w12 = sub(mul(w[3], w[4]), mul(w[0], w[5]));
  const __m256d wdet =
      add(add(add(mul(mul(w00, n1.x), n1.x), mul(mul(w11, n1.y), n1.y)), mul(mul(w22, n1.z), n1.z)),
          mul(vset(2.0), add(add(mul(mul(w01, n1.x), n1.y), mul(mul(w02, n1.x), n1.z)),
                             mul(mul(w12, n1.y), n1.z))));
  const __m256d rstar = div(one, _mm256_sqrt_pd(wdet));
  // finite results only (a NaN or infinity anywhere leaves the lane to the scalar search)
  const __m256d big = vset(1.7976931348623157e308);
  ok = _mm256_and_pd(ok, _mm256_cmp_pd(_mm256_andnot_pd(vset(-0.0), rstar), big, _CMP_LE_OQ));

  const unsigned done = static_cast<unsigned>(_mm256_movemask_pd(ok)) & candidates;
  if (!done) return 0;
  Lanes o_f, o_nx, o_ny, o_nz, o_ax, o_ay, o_az, o_bx, o_by, o_bz, o_cx, o_cy, o_cz, o_r;
  store(f1, o_f), store(n1.x, o_nx), store(n1.y, o_ny), store(n1.z, o_nz);
  store(xa.x, o_ax), store(xa.y, o_ay), store(xa.z, o_az);
  store(xb.x, o_bx), store(xb.y, o_by), store(xb.z, o_bz);
  store(xc.x, o_cx), store(xc.y, o_cy), store(xc.z, o_cz);
  store(rstar, o_r);
  for (int l = 0; l < 4; ++l) {
    if (!(done & (1u << l))) continue;
    ContactGeometry &g = out[l];
    g.touching = true;
    g.overlap = o_f.v[l];
    g.normal = Vec3{o_nx.v[l], o_ny.v[l], o_nz.v[l]};
    g.separation = 0.0;
    g.surface_a = Vec3{o_ax.v[l], o_ay.v[l], o_az.v[l]};
    g.surface_b = Vec3{o_bx.v[l], o_by.v[l], o_bz.v[l]};
    g.point = Vec3{o_cx.v[l], o_cy.v[l], o_cz.v[l]};
    g.contact_radius = o_r.v[l];
    g.iterations = 1;
  }
  return done;
}

}  // namespace

bool warm_batch_supported() {
  static const bool supported = __builtin_cpu_supports("avx2");
  return supported;
}

unsigned detect_warm_batch(const WarmDetectionBatch &batch, int count,
                           const DetectionSettings &settings, DetectionCounters &counters,
                           ContactGeometry *out) {
  // the path exists for the default search: closed forms for spheres, at least one iteration, a
  // final step within the 0.5 rad step limit
  if (count <= 0 || !settings.sphere_closed_form || settings.max_iterations < 1 ||
      !(settings.final_step <= 0.5))
    return 0;
  if (count > 4) count = 4;
  unsigned candidates = 0;
  WarmDetectionBatch full = batch;
  for (int l = 0; l < 4; ++l) {
    if (l >= count) {  // unused lanes repeat lane 0
      full.a[l] = batch.a[0];
      full.b[l] = batch.b[0];
      full.warm[l] = batch.warm[0];
      continue;
    }
    const Vec3 &w = batch.warm[l];
    if (!(batch.a[l]->sphere && batch.b[l]->sphere) && w[0] * w[0] + w[1] * w[1] + w[2] * w[2] > 0.25)
      candidates |= 1u << l;
  }
  if (!candidates) return 0;
  const unsigned done = kernel(full, settings, out, candidates);
  for (int l = 0; l < count; ++l)
    if (done & (1u << l)) {
      ++counters.calls;
      ++counters.newton_runs;
      ++counters.iterations;
    }
  return done;
}

#else  // no AVX2 kernel in this build: the scalar detector does every lane

bool warm_batch_supported() { return false; }

unsigned detect_warm_batch(const WarmDetectionBatch &, int, const DetectionSettings &,
                           DetectionCounters &, ContactGeometry *) {
  return 0;
}

#endif

}  // namespace contact
}  // namespace fluidbed
