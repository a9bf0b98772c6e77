// Ellipsoid-ellipsoid and ellipsoid-plane contact detection; see ellipsoid_contact.h for the
// formulation (penetration depth as the minimum over directions of the support-function overlap).
#include "contact/ellipsoid_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fluidbed {
namespace contact {

namespace {

// the search's pieces inlined into detect_into (the compiler keeps them out of line otherwise,
// passing the evaluation structs through memory; they run once or twice per contact and step)
#if defined(__GNUC__)
#define DETECT_INLINE inline __attribute__((always_inline))
#else
#define DETECT_INLINE inline
#endif

// ---- small fixed-size algebra on plain arrays (the search runs per near pair and step) ----------
inline double dot3(const Vec3 &a, const Vec3 &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross3(const Vec3 &a, const Vec3 &b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline Vec3 normalized(const Vec3 &v) {
  const double inv = 1.0 / std::sqrt(dot3(v, v));
  return {v[0] * inv, v[1] * inv, v[2] * inv};
}
// m v for a packed symmetric matrix (xx, yy, zz, xy, xz, yz)
inline Vec3 sym_mul(const double *m, const Vec3 &v) {
  return {m[0] * v[0] + m[3] * v[1] + m[4] * v[2], m[3] * v[0] + m[1] * v[1] + m[5] * v[2],
          m[4] * v[0] + m[5] * v[1] + m[2] * v[2]};
}

// packed R diag(s) R^T
void rotate_diagonal(const double *r, const double *s, double *m) {
  auto entry = [&](int i, int j) {
    return r[3 * i] * s[0] * r[3 * j] + r[3 * i + 1] * s[1] * r[3 * j + 1] +
           r[3 * i + 2] * s[2] * r[3 * j + 2];
  };
  m[0] = entry(0, 0);
  m[1] = entry(1, 1);
  m[2] = entry(2, 2);
  m[3] = entry(0, 1);
  m[4] = entry(0, 2);
  m[5] = entry(1, 2);
}

bool semi_axes_equal(const Vec3 &s) { return s[0] == s[1] && s[1] == s[2]; }

// f(n) = sqrt(n M_A n) + sqrt(n M_B n) - n.d at one direction, with the quantities its gradient
// g = M_A n / s_A + M_B n / s_B - d (s = sqrt(n M n)), its Hessian, the support points and the
// curvatures reuse.
struct Evaluation {
  Vec3 n;
  Vec3 man, mbn;  // M_A n, M_B n
  Vec3 p, q;      // M_A n / s_A, M_B n / s_B: the support points relative to the centres
  double sa, sb;  // s_A, s_B
  double ia, ib;  // 1 / s_A, 1 / s_B
  double f;
  Vec3 g;
};

struct OverlapFunction {
  const double *ma, *mb;
  Vec3 d;

  double value(const Vec3 &n) const {
    return std::sqrt(dot3(n, sym_mul(ma, n))) + std::sqrt(dot3(n, sym_mul(mb, n))) - dot3(n, d);
  }
  void evaluate(const Vec3 &n, Evaluation &e) const {
    e.n = n;
    e.man = sym_mul(ma, n);
    e.mbn = sym_mul(mb, n);
    e.sa = std::sqrt(dot3(n, e.man));
    e.sb = std::sqrt(dot3(n, e.mbn));
    e.f = e.sa + e.sb - dot3(n, d);
    const double inv = 1.0 / (e.sa * e.sb);  // one division for 1/s_A and 1/s_B
    e.ia = e.sb * inv;
    e.ib = e.sa * inv;
    for (int k = 0; k < 3; ++k) {
      e.p[k] = e.man[k] * e.ia;
      e.q[k] = e.mbn[k] * e.ib;
      e.g[k] = e.p[k] + e.q[k] - d[k];
    }
  }
  // Hessian H = M_A / s_A - (M_A n)(M_A n)^T / s_A^3 + (same for B)
  //           = (M_A - p p^T) / s_A + (M_B - q q^T) / s_B, packed symmetric. H n = 0 (f is
  // positively homogeneous of degree 1).
  void hessian(const Evaluation &e, double *h) const {
    const Vec3 &p = e.p, &q = e.q;
    h[0] = (ma[0] - p[0] * p[0]) * e.ia + (mb[0] - q[0] * q[0]) * e.ib;
    h[1] = (ma[1] - p[1] * p[1]) * e.ia + (mb[1] - q[1] * q[1]) * e.ib;
    h[2] = (ma[2] - p[2] * p[2]) * e.ia + (mb[2] - q[2] * q[2]) * e.ib;
    h[3] = (ma[3] - p[0] * p[1]) * e.ia + (mb[3] - q[0] * q[1]) * e.ib;
    h[4] = (ma[4] - p[0] * p[2]) * e.ia + (mb[4] - q[0] * q[2]) * e.ib;
    h[5] = (ma[5] - p[1] * p[2]) * e.ia + (mb[5] - q[1] * q[2]) * e.ib;
  }
};

struct SearchResult {
  Evaluation at;       // the evaluation at normal
  double overlap = std::numeric_limits<double>::infinity();
  Vec3 normal{0.0, 0.0, 0.0};
  bool converged = false;
  bool separated = false;
  int iterations = 0;
};

// Newton's method for min f(n) on the unit sphere. In the tangent plane at the current iterate,
// F(u) = f(normalize(n + u)) (u tangent) has the gradient g_t = g - (g.n) n and the Hessian
// P (H - f I) P (P the projection onto the plane; f is positively homogeneous of degree 1). The
// tangent-plane Newton step solves (H - f I) s = -g_t for a tangent s; it is computed in 3-D (no
// tangent basis per iteration) as s = -A^-1 g_t with A = H - f I + (f + L) n n^T, which has n as
// an eigenvector (eigenvalue L, the length scale, since H n = 0) and agrees with H - f I on the
// plane: det A = L det2 and trace A = L + trace2 for the reduced 2x2 Hessian. The reduced
// Hessian positive definite (det2 > 0, trace2 > 0): Newton step, else a gradient step.
// One iteration after the evaluation e at the unit n (shared by the scalar search and the
// lockstep batch, so that both do the same arithmetic): the tangential gradient g_t, and unless
// converged (|g_t| <= tol) the step: the Newton step -A^-1 g_t when the reduced Hessian is
// positive definite, else a gradient step, limited to 0.5 rad.
struct StepResult {
  Vec3 gt, step;
  double gt2 = 0.0, step2 = 0.0;
  bool converged = false, newton_step = false;
};
DETECT_INLINE void iteration_step(const OverlapFunction &fn, const Evaluation &e, const Vec3 &n,
                           double scale, double tol2, StepResult &s) {
  const double gn = dot3(e.g, n);
  s.gt = Vec3{e.g[0] - gn * n[0], e.g[1] - gn * n[1], e.g[2] - gn * n[2]};
  s.gt2 = dot3(s.gt, s.gt);
  s.converged = s.gt2 <= tol2;
  if (s.converged) return;
  const Vec3 &gt = s.gt;
  double a[6];
  fn.hessian(e, a);
  const double c = e.f + scale;  // A = H - f I + (f + L) n n^T
  a[0] += c * n[0] * n[0] - e.f;
  a[1] += c * n[1] * n[1] - e.f;
  a[2] += c * n[2] * n[2] - e.f;
  a[3] += c * n[0] * n[1];
  a[4] += c * n[0] * n[2];
  a[5] += c * n[1] * n[2];
  // adjugate (cofactors) of the symmetric A
  const double c00 = a[1] * a[2] - a[5] * a[5], c11 = a[0] * a[2] - a[4] * a[4],
               c22 = a[0] * a[1] - a[3] * a[3], c01 = a[4] * a[5] - a[3] * a[2],
               c02 = a[3] * a[5] - a[4] * a[1], c12 = a[3] * a[4] - a[0] * a[5];
  const double det = a[0] * c00 + a[3] * c01 + a[4] * c02;
  s.newton_step = det > 0.0 && a[0] + a[1] + a[2] - scale > 0.0;
  if (s.newton_step) {  // -A^-1 g_t
    const double inv = -1.0 / det;
    s.step = {inv * (c00 * gt[0] + c01 * gt[1] + c02 * gt[2]),
              inv * (c01 * gt[0] + c11 * gt[1] + c12 * gt[2]),
              inv * (c02 * gt[0] + c12 * gt[1] + c22 * gt[2])};
  } else {  // gradient step, ~ one radian per unit of the scale
    const double inv = -1.0 / scale;
    s.step = {inv * gt[0], inv * gt[1], inv * gt[2]};
  }
  const double max_step = 0.5;  // radians
  s.step2 = dot3(s.step, s.step);
  if (s.step2 > max_step * max_step) {
    const double shrink = max_step / std::sqrt(s.step2);
    for (int k = 0; k < 3; ++k) s.step[k] *= shrink;
    s.step2 = max_step * max_step;
  }
}
// close to the minimum the decrease of f falls below its round-off before the gradient reaches
// the tolerance: small Newton steps are taken without the line search (quadratic convergence of
// the gradient)
inline bool small_newton_step(const StepResult &s) { return s.newton_step && s.step2 < 1e-4; }

// The last Newton step s (|s| below DetectionSettings::final_step, a Newton step of a positive
// definite reduced Hessian) applied to the evaluation e at n by Taylor expansion instead of a new
// evaluation: Newton's error after the step is O(|s|^2), which is also the error of the expansion:
//   n1 = (n + s)(1 - |s|^2/2)                      (|n + s|^2 = 1 + |s|^2, s tangent)
//   p1 = p + H_A s, H_A = (M_A - p p^T)/s_A       (dp/dn, H_A n = 0; the same for q and B)
//   s_A1 = p1.n1                                  (= s_A + p.s to first order)
//   f1 = f + g_t.s / 2                            (f + g_t.s + s^T (H - f I) s / 2, (H - f I) s = -g_t)
// The surface points, s_A, s_B (hence R*) and n are thus accurate to O(|s|^2 L) and f to
// O(|s|^3 L); g is not needed after the last step.
inline void final_newton_step(const OverlapFunction &fn, Evaluation &e, const Vec3 &n,
                              const StepResult &st) {
  const Vec3 &s = st.step;
  const Vec3 mas = sym_mul(fn.ma, s), mbs = sym_mul(fn.mb, s);
  const double ps = dot3(e.p, s), qs = dot3(e.q, s);
  const double shrink = 1.0 - 0.5 * st.step2;
  const double f1 = e.f + 0.5 * dot3(st.gt, s);
  for (int k = 0; k < 3; ++k) {
    e.n[k] = (n[k] + s[k]) * shrink;
    e.p[k] += (mas[k] - e.p[k] * ps) * e.ia;
    e.q[k] += (mbs[k] - e.q[k] * qs) * e.ib;
  }
  e.sa = dot3(e.p, e.n);
  e.sb = dot3(e.q, e.n);
  e.f = f1;
}

// a warm start is the unit normal of the last step: normalise only what is not unit already
inline Vec3 start_direction(const Vec3 &start) {
  const double start2 = dot3(start, start);
  return std::fabs(start2 - 1.0) < 1e-14 ? start : normalized(start);
}

// the evaluation at n, normalised first after a small Newton step (n + step)
inline void evaluate_iterate(const OverlapFunction &fn, Vec3 &n, bool &unit, Evaluation &e) {
  if (!unit) {
    n = normalized(n);
    unit = true;
  }
  fn.evaluate(n, e);
}

DETECT_INLINE SearchResult newton_on_sphere(const OverlapFunction &fn, const Vec3 &start, double scale,
                              const DetectionSettings &settings) {
  SearchResult r;
  Vec3 n = start_direction(start);
  const double tol = settings.gradient_tolerance * scale;
  const double tol2 = tol * tol;
  Evaluation &e = r.at;
  bool evaluated = false;
  bool unit = true;  // n normalised (else: the unnormalised sum of the last small Newton step)
  StepResult st;
  // separated: the search goes on towards the largest gap -f (the distance of the bodies) until
  // |g_t| <= separation_tolerance L or separation_iterations more evaluations; the best separating
  // direction is returned (its gap is the margin of the conservative advancement)
  const double sep_tol = settings.separation_tolerance * scale;
  const double sep_tol2 = sep_tol * sep_tol;
  int refine = -1;  // evaluations since the first separating direction
  for (int it = 0; it < settings.max_iterations; ++it) {
    evaluate_iterate(fn, n, unit, e);
    evaluated = true;
    r.iterations = it + 1;
    if (refine >= 0 || e.f < 0.0) {  // a separating direction (now or before): no contact
      if (!r.separated || e.f < r.overlap) {
        r.normal = n;
        r.overlap = e.f;
      }
      r.separated = true;
      if (++refine > settings.separation_iterations) return r;
      iteration_step(fn, e, n, scale, sep_tol2, st);
      if (st.converged) return r;
    } else {
      iteration_step(fn, e, n, scale, tol2, st);
    }
    if (st.converged) {
      r.converged = true;
      break;
    }
    const Vec3 &step = st.step;
    if (!r.separated && st.newton_step && st.step2 < settings.final_step * settings.final_step) {
      final_newton_step(fn, e, n, st);
      r.converged = true;
      r.normal = e.n;
      r.overlap = e.f;
      return r;
    }
    if (small_newton_step(st)) {
      n = Vec3{n[0] + step[0], n[1] + step[1], n[2] + step[2]};  // normalised before evaluating
      unit = false;
      evaluated = false;
      continue;
    }
    // backtracking (Armijo) line search
    const double slope = dot3(st.gt, step);
    bool accepted = false;
    for (double t = 1.0; t > 1e-12; t *= 0.5) {
      const Vec3 trial = normalized(Vec3{n[0] + t * step[0], n[1] + t * step[1], n[2] + t * step[2]});
      const double ftrial = fn.value(trial);
      if (ftrial <= e.f + 1e-4 * t * slope) {
        n = trial;
        accepted = true;
        break;
      }
    }
    evaluated = false;
    if (!accepted) {
      if (r.separated) return r;
      // no decrease representable in floating point: converged if the gradient is tiny
      r.converged = st.gt2 <= 1e-16 * scale * scale;  // |g_t| <= 1e-8 L
      evaluated = true;  // e is still the evaluation at n
      break;
    }
  }
  if (r.separated) return r;  // iteration limit while refining the gap
  if (!evaluated) evaluate_iterate(fn, n, unit, e);  // iteration limit reached after a step
  r.normal = n;
  r.overlap = e.f;
  if (r.overlap < 0.0) r.separated = true;
  return r;
}

// The geometry of a touching pair from the search's last evaluation e, at the minimiser: support
// points x_A(n) = c_A + M_A n / s_A, x_B(-n) = c_B - M_B n / s_B, and R* from the curvatures there.
inline void touching_geometry(const PreparedEllipsoid &pa, const PreparedEllipsoid &pb,
                              const Evaluation &e, int iterations, ContactGeometry &out);

// R* from the curvature tensors: K = s E^T Q E at the support point of direction n (s =
// sqrt(n^T M n), E = (e1, e2) a basis of the tangent plane), so K_A + K_B = E^T W E with
// W = s_A Q_A + s_B Q_B, and R* = 1/sqrt(det(K_A + K_B)) (Johnson, Sec. 4.1). The determinant of
// a symmetric W restricted to the plane normal to the unit n is the cofactor n^T adj(W) n
// (adj(R^T W R) = R^T adj(W) R in the basis (e1, e2, n)): no tangent basis is needed.
inline double contact_radius(const double *w, const Vec3 &n) {
  const double c00 = w[1] * w[2] - w[5] * w[5], c11 = w[0] * w[2] - w[4] * w[4],
               c22 = w[0] * w[1] - w[3] * w[3], c01 = w[4] * w[5] - w[3] * w[2],
               c02 = w[3] * w[5] - w[4] * w[1], c12 = w[3] * w[4] - w[0] * w[5];
  const double det = c00 * n[0] * n[0] + c11 * n[1] * n[1] + c22 * n[2] * n[2] +
                     2.0 * (c01 * n[0] * n[1] + c02 * n[0] * n[2] + c12 * n[1] * n[2]);
  return 1.0 / std::sqrt(det);
}

inline void touching_geometry(const PreparedEllipsoid &pa, const PreparedEllipsoid &pb,
                              const Evaluation &e, int iterations, ContactGeometry &out) {
  out.touching = true;
  out.overlap = e.f;
  out.normal = e.n;
  out.separation = 0.0;
  for (int k = 0; k < 3; ++k) {
    out.surface_a[k] = pa.centre[k] + e.p[k];
    out.surface_b[k] = pb.centre[k] - e.q[k];
    out.point[k] = 0.5 * (out.surface_a[k] + out.surface_b[k]);
  }
  double w[6];
  for (int k = 0; k < 6; ++k) w[k] = e.sa * pa.inverse[k] + e.sb * pb.inverse[k];
  out.contact_radius = contact_radius(w, e.n);
  out.iterations = iterations;
}

}  // namespace

void rotation_matrix(const Quat &q, double *r) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  r[0] = w * w + x * x - y * y - z * z;
  r[1] = 2.0 * (x * y - w * z);
  r[2] = 2.0 * (x * z + w * y);
  r[3] = 2.0 * (x * y + w * z);
  r[4] = w * w - x * x + y * y - z * z;
  r[5] = 2.0 * (y * z - w * x);
  r[6] = 2.0 * (x * z - w * y);
  r[7] = 2.0 * (y * z + w * x);
  r[8] = w * w - x * x - y * y + z * z;
}

PreparedEllipsoid prepare(const EllipsoidPose &p) {
  double rot[9];
  if (!semi_axes_equal(p.semi)) rotation_matrix(p.quat, rot);
  return prepare(p, rot);
}

PreparedEllipsoid prepare(const EllipsoidPose &p, const double *rot) {
  PreparedEllipsoid out;
  out.centre = p.centre;
  out.sphere = semi_axes_equal(p.semi);
  out.bound = std::max(p.semi[0], std::max(p.semi[1], p.semi[2]));
  out.inner = std::min(p.semi[0], std::min(p.semi[1], p.semi[2]));
  if (out.sphere) {  // orientation-free: M = a^2 I, Q = I / a^2 (R is not needed)
    const double a2 = p.semi[0] * p.semi[0];
    for (int k = 0; k < 3; ++k) {
      out.shape[k] = a2;
      out.inverse[k] = 1.0 / a2;
      out.shape[3 + k] = out.inverse[3 + k] = 0.0;
    }
    return out;
  }
  out.quat = p.quat;
  const double a2[3] = {p.semi[0] * p.semi[0], p.semi[1] * p.semi[1], p.semi[2] * p.semi[2]};
  const double inv_a2[3] = {1.0 / a2[0], 1.0 / a2[1], 1.0 / a2[2]};
  rotate_diagonal(rot, a2, out.shape);
  rotate_diagonal(rot, inv_a2, out.inverse);
  return out;
}

double bounding_radius(const EllipsoidPose &e) {
  return std::max(e.semi[0], std::max(e.semi[1], e.semi[2]));
}

ContactGeometry EllipsoidContactDetector::detect(const EllipsoidPose &pa, const EllipsoidPose &pb,
                                                 const Vec3 *warm_normal) {
  return detect(prepare(pa), prepare(pb), warm_normal);
}

ContactGeometry EllipsoidContactDetector::detect(const PreparedEllipsoid &pa,
                                                 const PreparedEllipsoid &pb,
                                                 const Vec3 *warm_normal) {
  ContactGeometry out;
  detect_into(pa, pb, warm_normal, out);
  return out;
}

void EllipsoidContactDetector::detect_into(const PreparedEllipsoid &pa, const PreparedEllipsoid &pb,
                                           const Vec3 *warm_normal, ContactGeometry &out) {
  out.touching = false;
  out.overlap = 0.0;
  out.normal = Vec3{0.0, 0.0, 0.0};
  out.separation = 0.0;
  const Vec3 d{pb.centre[0] - pa.centre[0], pb.centre[1] - pa.centre[1],
               pb.centre[2] - pa.centre[2]};
  const double dist2 = dot3(d, d);
  const double ra = pa.bound, rb = pb.bound;
  if (dist2 >= (ra + rb) * (ra + rb)) return;
  ++counters_.calls;

  if (pa.sphere && pb.sphere && settings_.sphere_closed_form) {
    sphere_contact(pa.centre, ra, pb.centre, rb, out);  // closed form, R* = R1 R2 / (R1 + R2)
    return;
  }

  const OverlapFunction fn{pa.shape, pb.shape, d};
  const double scale = std::max(ra, rb);
  // the centre line: the start without a warm one, and a multi-start candidate
  auto centre_line = [&]() {
    const double dist = std::sqrt(dist2);
    return dist > 0.0 ? Vec3{d[0] / dist, d[1] / dist, d[2] / dist} : Vec3{0.0, 0.0, 1.0};
  };

  const bool warm = warm_normal && dot3(*warm_normal, *warm_normal) > 0.25;
  const Vec3 start = warm ? *warm_normal : centre_line();
  ++counters_.newton_runs;
  SearchResult best = newton_on_sphere(fn, start, scale, settings_);
  counters_.iterations += best.iterations;
  if (best.separated) {
    out.normal = best.normal;
    out.separation = -best.overlap;
    return;
  }

  if (!warm || !best.converged) {
    if (!best.converged) ++counters_.fallbacks;
    if (!warm) ++counters_.multistarts;
    // candidate starts: the body axes of both bodies (towards the partner) and the surface normals
    // where the centre line leaves A and enters B
    Vec3 candidates[9];
    int nc = 0;
    double rot_a[9], rot_b[9];  // body axes: the columns of R
    rotation_matrix(pa.quat, rot_a);
    rotation_matrix(pb.quat, rot_b);
    for (int k = 0; k < 3; ++k) {
      for (const double *rot : {rot_a, rot_b}) {
        const Vec3 axis{rot[k], rot[3 + k], rot[6 + k]};
        candidates[nc++] = dot3(axis, d) >= 0.0 ? axis : Vec3{-axis[0], -axis[1], -axis[2]};
      }
    }
    const Vec3 line = centre_line();
    candidates[nc++] = normalized(sym_mul(pa.inverse, line));
    candidates[nc++] = normalized(sym_mul(pb.inverse, line));
    candidates[nc++] = line;
    if (!best.converged) best.overlap = std::numeric_limits<double>::infinity();
    SearchResult best_any = best;
    for (int c = 0; c < nc; ++c) {
      ++counters_.newton_runs;
      const SearchResult r = newton_on_sphere(fn, candidates[c], scale, settings_);
      counters_.iterations += r.iterations;
      if (r.separated) {
        out.normal = r.normal;
        out.separation = -r.overlap;
        return;
      }
      if (r.converged && (!best.converged || r.overlap < best.overlap)) best = r;
      if (!std::isfinite(best_any.overlap) || r.overlap < best_any.overlap) best_any = r;
    }
    if (!best.converged) {
      ++counters_.failures;
      best = best_any;
    }
  }

  if (!(best.overlap > 0.0)) return;
  touching_geometry(pa, pb, best.at, best.iterations, out);
}

ContactGeometry EllipsoidContactDetector::detect_plane(const EllipsoidPose &pa,
                                                       const Vec3 &plane_point,
                                                       const Vec3 &wall_normal) {
  ContactGeometry out;
  const Vec3 &m = wall_normal;
  const Vec3 &c = pa.centre;
  const Vec3 rel{c[0] - plane_point[0], c[1] - plane_point[1], c[2] - plane_point[2]};
  const double height = dot3(rel, m);  // centre above the plane
  const double rbound = bounding_radius(pa);
  if (height >= rbound) return out;
  ++counters_.calls;
  Vec3 sa;
  double reach, rstar;
  if (semi_axes_equal(pa.semi)) {
    reach = rbound;
    for (int k = 0; k < 3; ++k) sa[k] = c[k] - rbound * m[k];
    rstar = rbound;  // sphere on a plane: R* = R
  } else {
    const PreparedEllipsoid prepared = prepare(pa);
    const Vec3 mm = sym_mul(prepared.shape, m);
    reach = std::sqrt(dot3(m, mm));  // support distance of the ellipsoid along -m
    for (int k = 0; k < 3; ++k) sa[k] = c[k] - mm[k] / reach;
    // R* = 1/sqrt(det K) at the support point of direction -m (the plane has no curvature)
    double w[6];
    for (int k = 0; k < 6; ++k) w[k] = reach * prepared.inverse[k];
    rstar = contact_radius(w, m);
  }
  const double delta = reach - height;
  if (delta <= 0.0) return out;
  out.touching = true;
  out.overlap = delta;
  out.normal = Vec3{-m[0], -m[1], -m[2]};
  for (int k = 0; k < 3; ++k) {
    out.surface_a[k] = sa[k];
    out.surface_b[k] = sa[k] + delta * m[k];  // projection onto the plane
    out.point[k] = 0.5 * (out.surface_a[k] + out.surface_b[k]);
  }
  out.contact_radius = rstar;
  return out;
}

}  // namespace contact
}  // namespace fluidbed
