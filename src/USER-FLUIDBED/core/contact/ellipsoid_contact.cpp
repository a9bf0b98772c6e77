// Ellipsoid-ellipsoid and ellipsoid-plane contact detection; see ellipsoid_contact.h for the
// formulation (penetration depth as the minimum over directions of the support-function overlap).
#include "contact/ellipsoid_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fluidbed {
namespace contact {

namespace {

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

// Rotation matrix (body -> lab, row-major) of the unit quaternion (w, x, y, z).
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

// Orthonormal basis (e1, e2) of the plane normal to the unit vector n.
inline void tangent_basis(const Vec3 &n, Vec3 &e1, Vec3 &e2) {
  const int k = std::fabs(n[0]) < 0.6 ? 0 : std::fabs(n[1]) < 0.6 ? 1 : 2;  // helper axis e_k
  Vec3 t{-n[k] * n[0], -n[k] * n[1], -n[k] * n[2]};  // e_k - (e_k.n) n
  t[k] += 1.0;
  e1 = normalized(t);
  e2 = cross3(n, e1);
}

// f(n) = sqrt(n M_A n) + sqrt(n M_B n) - n.d at one direction, with the quantities its gradient
// g = M_A n / sqrt(n M_A n) + M_B n / sqrt(n M_B n) - d, its Hessian, the support points and
// the curvatures reuse.
struct Evaluation {
  Vec3 n;
  Vec3 man, mbn;  // M_A n, M_B n
  double sa, sb;  // sqrt(n M_A n), sqrt(n M_B n)
  double f;
  Vec3 g;
  Vec3 e1, e2;    // tangent basis at n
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
    const double ia = 1.0 / e.sa, ib = 1.0 / e.sb;
    for (int k = 0; k < 3; ++k) e.g[k] = e.man[k] * ia + e.mbn[k] * ib - d[k];
  }
  // reduced Hessian E^T H E - f I of F(u, v) = f(normalize(n + u e1 + v e2)) at u = v = 0, with
  // H = M_A / s_A - (M_A n)(M_A n)^T / s_A^3 + (same for B); packed (11, 12, 22)
  void reduced_hessian(const Evaluation &e, double &h11, double &h12, double &h22) const {
    const Vec3 ae1 = sym_mul(ma, e.e1), ae2 = sym_mul(ma, e.e2);
    const Vec3 be1 = sym_mul(mb, e.e1), be2 = sym_mul(mb, e.e2);
    const double ia = 1.0 / e.sa, ib = 1.0 / e.sb;
    const double ia3 = ia * ia * ia, ib3 = ib * ib * ib;
    const double p1 = dot3(e.e1, e.man), p2 = dot3(e.e2, e.man);
    const double q1 = dot3(e.e1, e.mbn), q2 = dot3(e.e2, e.mbn);
    h11 = dot3(e.e1, ae1) * ia - p1 * p1 * ia3 + dot3(e.e1, be1) * ib - q1 * q1 * ib3 - e.f;
    h12 = dot3(e.e1, ae2) * ia - p1 * p2 * ia3 + dot3(e.e1, be2) * ib - q1 * q2 * ib3;
    h22 = dot3(e.e2, ae2) * ia - p2 * p2 * ia3 + dot3(e.e2, be2) * ib - q2 * q2 * ib3 - e.f;
  }
};

struct SearchResult {
  Evaluation at;       // the last evaluation (valid if evaluated)
  bool evaluated = false;
  double overlap = std::numeric_limits<double>::infinity();
  Vec3 normal{0.0, 0.0, 0.0};
  bool converged = false;
  bool separated = false;
  int iterations = 0;
};

// Newton's method for min f(n) on the unit sphere, in the tangent plane at the current iterate:
// F(u, v) = f(normalize(n + u e1 + v e2)) has gradient (e1.g, e2.g) and Hessian
// E^T H E - f(n) I at u = v = 0 (f is positively homogeneous of degree 1).
SearchResult newton_on_sphere(const OverlapFunction &fn, const Vec3 &start, double scale,
                              const DetectionSettings &settings) {
  SearchResult r;
  Vec3 n = normalized(start);
  const double tol = settings.gradient_tolerance * scale;
  Evaluation &e = r.at;
  for (int it = 0; it < settings.max_iterations; ++it) {
    fn.evaluate(n, e);
    r.evaluated = true;
    r.iterations = it + 1;
    if (e.f < 0.0) {  // a separating direction: no contact
      r.separated = true;
      r.normal = n;
      r.overlap = e.f;
      return r;
    }
    tangent_basis(n, e.e1, e.e2);
    const double gt0 = dot3(e.e1, e.g), gt1 = dot3(e.e2, e.g);
    const double gnorm = std::sqrt(gt0 * gt0 + gt1 * gt1);
    if (gnorm <= tol) {
      r.converged = true;
      break;
    }
    double h11, h12, h22;
    fn.reduced_hessian(e, h11, h12, h22);
    const double det = h11 * h22 - h12 * h12;
    const bool newton_step = det > 0.0 && h11 + h22 > 0.0;
    double s0, s1;
    if (newton_step) {  // -H^-1 g
      s0 = -(h22 * gt0 - h12 * gt1) / det;
      s1 = -(h11 * gt1 - h12 * gt0) / det;
    } else {  // gradient step, ~ one radian per unit of the scale
      s0 = -gt0 / scale;
      s1 = -gt1 / scale;
    }
    const double max_step = 0.5;  // radians
    double snorm = std::sqrt(s0 * s0 + s1 * s1);
    if (snorm > max_step) {
      s0 *= max_step / snorm;
      s1 *= max_step / snorm;
      snorm = max_step;
    }
    // close to the minimum the decrease of f falls below its round-off before the gradient
    // reaches the tolerance: take small Newton steps without the line search (quadratic
    // convergence of the gradient)
    if (newton_step && snorm < 1e-2) {
      n = normalized(Vec3{n[0] + s0 * e.e1[0] + s1 * e.e2[0], n[1] + s0 * e.e1[1] + s1 * e.e2[1],
                          n[2] + s0 * e.e1[2] + s1 * e.e2[2]});
      r.evaluated = false;
      continue;
    }
    // backtracking (Armijo) line search
    const double slope = gt0 * s0 + gt1 * s1;
    bool accepted = false;
    for (double t = 1.0; t > 1e-12; t *= 0.5) {
      const Vec3 trial = normalized(Vec3{n[0] + t * (s0 * e.e1[0] + s1 * e.e2[0]),
                                         n[1] + t * (s0 * e.e1[1] + s1 * e.e2[1]),
                                         n[2] + t * (s0 * e.e1[2] + s1 * e.e2[2])});
      const double ftrial = fn.value(trial);
      if (ftrial <= e.f + 1e-4 * t * slope) {
        n = trial;
        accepted = true;
        break;
      }
    }
    r.evaluated = false;
    if (!accepted) {
      // no decrease representable in floating point: converged if the gradient is tiny
      r.converged = gnorm <= 1e-8 * scale;
      r.evaluated = true;  // e is still the evaluation at n
      break;
    }
  }
  r.normal = n;
  if (!r.evaluated) {  // iteration limit reached after a step: evaluate the last iterate
    fn.evaluate(n, e);
    tangent_basis(n, e.e1, e.e2);
    r.evaluated = true;
  }
  r.overlap = e.f;
  if (r.overlap < 0.0) r.separated = true;
  return r;
}

// The curvature tensor K = sqrt(n^T M n) E^T Q E (packed 11, 12, 22) at the support point of
// direction n, with s = sqrt(n^T M n) and the tangent basis (e1, e2) at n.
inline void curvature(const double *inverse, double s, const Vec3 &e1, const Vec3 &e2, double &k11,
                      double &k12, double &k22) {
  const Vec3 qe1 = sym_mul(inverse, e1), qe2 = sym_mul(inverse, e2);
  k11 = s * dot3(e1, qe1);
  k12 = s * dot3(e1, qe2);
  k22 = s * dot3(e2, qe2);
}

}  // namespace

PreparedEllipsoid prepare(const EllipsoidPose &p) {
  PreparedEllipsoid out;
  out.centre = p.centre;
  out.sphere = semi_axes_equal(p.semi);
  out.bound = std::max(p.semi[0], std::max(p.semi[1], p.semi[2]));
  out.inner = std::min(p.semi[0], std::min(p.semi[1], p.semi[2]));
  if (out.sphere) {  // orientation-free: M = a^2 I, Q = I / a^2 (R is not needed)
    const double a2 = p.semi[0] * p.semi[0];
    for (int k = 0; k < 9; ++k) out.rot[k] = (k % 4 == 0) ? 1.0 : 0.0;
    for (int k = 0; k < 3; ++k) {
      out.shape[k] = a2;
      out.inverse[k] = 1.0 / a2;
      out.shape[3 + k] = out.inverse[3 + k] = 0.0;
    }
    return out;
  }
  rotation_matrix(p.quat, out.rot);
  const double a2[3] = {p.semi[0] * p.semi[0], p.semi[1] * p.semi[1], p.semi[2] * p.semi[2]};
  const double inv_a2[3] = {1.0 / a2[0], 1.0 / a2[1], 1.0 / a2[2]};
  rotate_diagonal(out.rot, a2, out.shape);
  rotate_diagonal(out.rot, inv_a2, out.inverse);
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
  const Vec3 d{pb.centre[0] - pa.centre[0], pb.centre[1] - pa.centre[1],
               pb.centre[2] - pa.centre[2]};
  const double dist = std::sqrt(dot3(d, d));
  const double ra = pa.bound, rb = pb.bound;
  if (dist >= ra + rb) return ContactGeometry();
  ++counters_.calls;

  ContactGeometry out;
  if (pa.sphere && pb.sphere && settings_.sphere_closed_form) {
    sphere_contact(pa.centre, ra, pb.centre, rb, out);  // closed form, R* = R1 R2 / (R1 + R2)
    return out;
  }

  const Vec3 centre_line = dist > 0.0 ? Vec3{d[0] / dist, d[1] / dist, d[2] / dist}
                                      : Vec3{0.0, 0.0, 1.0};
  const OverlapFunction fn{pa.shape, pb.shape, d};
  const double scale = std::max(ra, rb);

  bool warm = false;
  Vec3 start = centre_line;
  if (warm_normal && dot3(*warm_normal, *warm_normal) > 0.25) {
    start = *warm_normal;
    warm = true;
  }
  ++counters_.newton_runs;
  SearchResult best = newton_on_sphere(fn, start, scale, settings_);
  if (best.separated) {
    out.normal = best.normal;
    return out;
  }

  if (!warm || !best.converged) {
    if (!best.converged) ++counters_.fallbacks;
    if (!warm) ++counters_.multistarts;
    // candidate starts: the body axes of both bodies (towards the partner) and the surface normals
    // where the centre line leaves A and enters B
    Vec3 candidates[9];
    int nc = 0;
    for (int k = 0; k < 3; ++k) {
      for (const PreparedEllipsoid *body : {&pa, &pb}) {
        const Vec3 axis{body->rot[k], body->rot[3 + k], body->rot[6 + k]};
        candidates[nc++] = dot3(axis, d) >= 0.0 ? axis : Vec3{-axis[0], -axis[1], -axis[2]};
      }
    }
    candidates[nc++] = normalized(sym_mul(pa.inverse, centre_line));
    candidates[nc++] = normalized(sym_mul(pb.inverse, centre_line));
    candidates[nc++] = centre_line;
    if (!best.converged) best.overlap = std::numeric_limits<double>::infinity();
    SearchResult best_any = best;
    for (int c = 0; c < nc; ++c) {
      ++counters_.newton_runs;
      const SearchResult r = newton_on_sphere(fn, candidates[c], scale, settings_);
      if (r.separated) {
        out.normal = r.normal;
        return out;
      }
      if (r.converged && (!best.converged || r.overlap < best.overlap)) best = r;
      if (!std::isfinite(best_any.overlap) || r.overlap < best_any.overlap) best_any = r;
    }
    if (!best.converged) {
      ++counters_.failures;
      best = best_any;
    }
  }

  const double delta = best.overlap;
  if (!(delta > 0.0)) return out;
  // the search's last evaluation is at the minimiser: support points x_A(n) = c_A + M_A n / s_A,
  // x_B(-n) = c_B - M_B n / s_B, and the curvatures at them
  const Evaluation &e = best.at;
  out.touching = true;
  out.overlap = delta;
  out.normal = e.n;
  for (int k = 0; k < 3; ++k) {
    out.surface_a[k] = pa.centre[k] + e.man[k] / e.sa;
    out.surface_b[k] = pb.centre[k] - e.mbn[k] / e.sb;
    out.point[k] = 0.5 * (out.surface_a[k] + out.surface_b[k]);
  }
  // R* = 1/sqrt(det(K_A + K_B)) (Johnson, Sec. 4.1), both curvatures in the tangent basis at n
  double a11, a12, a22, b11, b12, b22;
  curvature(pa.inverse, e.sa, e.e1, e.e2, a11, a12, a22);
  curvature(pb.inverse, e.sb, e.e1, e.e2, b11, b12, b22);
  const double k11 = a11 + b11, k12 = a12 + b12, k22 = a22 + b22;
  out.contact_radius = 1.0 / std::sqrt(k11 * k22 - k12 * k12);
  out.iterations = best.iterations;
  return out;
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
    Vec3 e1, e2;
    tangent_basis(Vec3{-m[0], -m[1], -m[2]}, e1, e2);
    double k11, k12, k22;
    curvature(prepared.inverse, reach, e1, e2, k11, k12, k22);
    rstar = 1.0 / std::sqrt(k11 * k22 - k12 * k12);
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
