// Contact detection between ellipsoids (spheres as a1 = a2 = a3) and between an ellipsoid and a
// plane, for the Hertz-Mindlin contact model of thesis Table 4-1 (forces on ellipsoids, Zhou et
// al. 2011 / Gan et al. 2016 approach: the sphere force laws applied along the common normal with
// the local contact radius R* = 1 / (2 sqrt(A'B')) from the surface curvatures).
//
// Geometry of the overlap (penetration depth along the common normal):
//   An ellipsoid with centre c and shape matrix M = R diag(a1^2, a2^2, a3^2) R^T has the support
//   function h(n) = n.c + sqrt(n^T M n) and support point x(n) = c + M n / sqrt(n^T M n).
//   For bodies A and B with d = c_B - c_A the overlap along a unit direction n (pointing A -> B) is
//     f(n) = sqrt(n^T M_A n) + sqrt(n^T M_B n) - n.d,
//   and the penetration depth (minimum translation distance, the distance from the origin to the
//   boundary of the Minkowski difference) is delta_n = min_{|n|=1} f(n). delta_n <= 0 means the
//   bodies are separated (n is then a separating axis). At the minimiser the support points
//   x_A(n) and x_B(-n) have anti-parallel outward normals +-n, i.e. n is the common normal, and
//   x_A - x_B = delta_n n.
//
// Algorithm: a bounding-sphere test; the closed form for two spheres; otherwise Newton's method on
// the unit sphere (tangent-plane Newton with a backtracking line search, gradient steps where the
// reduced Hessian is not positive definite; the tangent-plane step s = -A^-1 g_t is solved in 3-D
// with A = H - f I + (f + L) n n^T, equal to H - f I on the plane since H n = 0, so that no basis of
// the plane is built per iteration), warm-started from the normal stored with the
// contact history (or the separating direction of a pair that was apart), else started from the
// centre line. Any iterate with f < 0 ends the search: the pair is apart. f can have several local minima on the
// sphere (crossed elongated bodies), so a new contact (no warm start) that the first search finds
// overlapping is searched again from the body axes of both ellipsoids and the lowest minimum is kept
// (a "multi-start", counted). When Newton fails to converge from its start the same multi-start is
// used (a "fallback", counted); if no start converges the pair is counted as a failure and the best
// point found is used. Once a contact exists, the warm start tracks its minimum continuously.
//
// Curvature: the second fundamental form of the surface x^T Q x = 1 (Q = M^-1, body-centred) at
// the support point of direction n is K = sqrt(n^T M n) E^T Q E, with E a 2x3 basis of the tangent
// plane. The relative curvature K_A + K_B has eigenvalues 2A', 2B' (Johnson, Contact Mechanics,
// Sec. 4.1), hence R* = 1 / (2 sqrt(A'B')) = 1 / sqrt(det(K_A + K_B)). K_A + K_B = E^T W E with
// W = s_A Q_A + s_B Q_B (s = sqrt(n^T M n)), and the determinant of a symmetric W restricted to
// the plane normal to n is the cofactor n^T adj(W) n, which is how it is computed. For two spheres
// this is R1 R2 / (R1 + R2); for a sphere on a plane, R.
#pragma once

#include <array>
#include <cmath>

namespace fluidbed {
namespace contact {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // (w, x, y, z), unit, body -> lab (LAMMPS order)

struct EllipsoidPose {
  Vec3 centre{0.0, 0.0, 0.0};
  Vec3 semi{1.0, 1.0, 1.0};       // semi-axes along body x, y, z
  Quat quat{1.0, 0.0, 0.0, 0.0};  // body -> lab
};

// Result of a detection. normal points from body A (i) to body B (j, or into the wall).
struct ContactGeometry {
  bool touching = false;
  double overlap = 0.0;            // delta_n (> 0 when touching)
  // touching: the common normal, A -> B. Not touching: a separating direction found by the
  // search (f(n) < 0; the warm start of the next step), or zero when none was needed.
  Vec3 normal{0.0, 0.0, 0.0};
  // not touching along a separating direction: the gap -f(normal) > 0 of the support functions
  // along it (a lower bound of the distance between the bodies); else 0
  double separation = 0.0;
  Vec3 point{0.0, 0.0, 0.0};       // contact point: midpoint of the two surface points
  Vec3 surface_a{0.0, 0.0, 0.0};   // deepest point of A's surface, x_A(n)
  Vec3 surface_b{0.0, 0.0, 0.0};   // deepest point of B's surface, x_B(-n) (wall: on the plane)
  double contact_radius = 0.0;     // R*, effective radius for Hertz
  int iterations = 0;              // Newton iterations used (0 for closed forms)
};

// An ellipsoid with the matrices the detection needs, computed once per particle and step
// (a particle takes part in several contacts): M = R diag(a^2) R^T and Q = M^-1, both symmetric
// and stored packed as (xx, yy, zz, xy, xz, yz). Cache layout: a search reads centre, bound and M
// (and Q for a touching pair), the first 128 bytes = two cache lines of the 64-byte aligned
// struct; the orientation (only the multi-start of a new contact reads the body axes) follows.
struct alignas(64) PreparedEllipsoid {
  Vec3 centre{0.0, 0.0, 0.0};
  double bound = 0.0;   // largest semi-axis (radius of the circumscribed sphere)
  double shape[6];      // M, packed symmetric
  double inverse[6];    // Q = M^-1, packed symmetric
  Quat quat{1.0, 0.0, 0.0, 0.0};  // body -> lab
  double inner = 0.0;   // smallest semi-axis (radius of the inscribed sphere)
  bool sphere = false;  // all semi-axes equal: closed forms
};
PreparedEllipsoid prepare(const EllipsoidPose &pose);
// The same with the rotation matrix of pose.quat given (rotation_matrix; unused for a sphere).
PreparedEllipsoid prepare(const EllipsoidPose &pose, const double *rotation);
// Rotation matrix (body -> lab, row-major r[3 i + j]) of the unit quaternion (w, x, y, z), with
// the expressions of LAMMPS' MathExtra::quat_to_mat (the same bits).
void rotation_matrix(const Quat &q, double *r);

// Closed form for two spheres (radii ra, rb): normal along the centre line, delta = ra + rb - |d|,
// surface points c_A + ra n and c_B - rb n, contact point their midpoint, R* = ra rb / (ra + rb).
// Not touching (delta <= 0): the empty geometry (zero normal). The detector uses it for sphere
// pairs, and pair fluidbed/hertz/ellipsoid calls it directly when both atoms are spheres.
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline bool sphere_contact(const Vec3 &ca, double ra, const Vec3 &cb, double rb,
                           ContactGeometry &out) {
  const double d0 = cb[0] - ca[0], d1 = cb[1] - ca[1], d2 = cb[2] - ca[2];
  const double dist = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
  const double delta = ra + rb - dist;
  if (!(delta > 0.0)) return false;
  Vec3 n{0.0, 0.0, 1.0};
  if (dist > 0.0) n = Vec3{d0 / dist, d1 / dist, d2 / dist};
  out.touching = true;
  out.overlap = delta;
  out.normal = n;
  for (int k = 0; k < 3; ++k) {
    out.surface_a[k] = ca[k] + ra * n[k];
    out.surface_b[k] = cb[k] - rb * n[k];
    out.point[k] = 0.5 * (out.surface_a[k] + out.surface_b[k]);
  }
  out.contact_radius = ra * rb / (ra + rb);
  out.iterations = 0;
  return true;
}

// Cheap classifications of a pair before the Newton search (exact tests, no tolerance):
//  * certainly apart: the circumscribed spheres are apart (|d| >= bound_A + bound_B), or the
//    centre line is a separating axis, f(d/|d|) = h_A(n) + h_B(-n) - |d| < 0 (the support-function
//    overlap along one direction; the penetration depth is the minimum over all directions);
//  * certainly touching: the inscribed spheres overlap (|d| < inner_A + inner_B).
// Neither is a substitute for the search on a touching pair (its geometry is still needed).
inline double support_overlap(const PreparedEllipsoid &a, const PreparedEllipsoid &b,
                              const Vec3 &n, const Vec3 &d) {
  auto quad = [&n](const double *m) {
    return m[0] * n[0] * n[0] + m[1] * n[1] * n[1] + m[2] * n[2] * n[2] +
           2.0 * (m[3] * n[0] * n[1] + m[4] * n[0] * n[2] + m[5] * n[1] * n[2]);
  };
  return std::sqrt(quad(a.shape)) + std::sqrt(quad(b.shape)) -
         (n[0] * d[0] + n[1] * d[1] + n[2] * d[2]);
}
inline bool certainly_apart(const PreparedEllipsoid &a, const PreparedEllipsoid &b) {
  const Vec3 d{b.centre[0] - a.centre[0], b.centre[1] - a.centre[1], b.centre[2] - a.centre[2]};
  const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (dist >= a.bound + b.bound) return true;
  if (!(dist > 0.0)) return false;
  const Vec3 n{d[0] / dist, d[1] / dist, d[2] / dist};
  return support_overlap(a, b, n, d) < 0.0;
}
inline bool certainly_touching(const PreparedEllipsoid &a, const PreparedEllipsoid &b) {
  const double d0 = b.centre[0] - a.centre[0], d1 = b.centre[1] - a.centre[1],
               d2 = b.centre[2] - a.centre[2];
  const double reach = a.inner + b.inner;
  return d0 * d0 + d1 * d1 + d2 * d2 < reach * reach;
}

// Conservative advancement of a pair apart (pair fluidbed/hertz/ellipsoid): along a fixed unit n
// the support function of a body, h(n) = n.c + h_body(R^T n), changes between two poses by at most
//   |c - c_ref| + a_max ||R - R_ref||,
// since h_body is Lipschitz with constant a_max (the largest semi-axis) and |R^T n - R_ref^T n| <=
// ||R - R_ref|| = 2 sin(theta/2) = 2 sqrt(1 - c^2), c = |q.q_ref| (theta the rotation angle between
// the poses). This is that bound from a reference pose (plus 1e-7 a_max for the round-off of
// 1 - c^2); spheres (orientation-free support function) pass sphere = true. By the triangle
// inequality the change between any two poses is at most the sum of their bounds from the same
// reference, so a direction n with overlap f(n) = -g < 0 at one pose still separates at a later one
// while mu_A(later) + mu_B(later) < g - mu_A(then) - mu_B(then).
inline double motion_bound(const Vec3 &dx, const Quat &q, const Quat &q_ref, double bound,
                           bool sphere) {
  double mu = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
  if (!sphere) {
    const double c = q[0] * q_ref[0] + q[1] * q_ref[1] + q[2] * q_ref[2] + q[3] * q_ref[3];
    const double s2 = 1.0 - c * c;
    mu += bound * (2.0 * std::sqrt(s2 > 0.0 ? s2 : 0.0) + 1e-7);
  }
  return mu;
}

struct DetectionCounters {
  long long calls = 0;          // pairs passing the bounding-sphere test
  long long newton_runs = 0;    // Newton searches started (all starts)
  long long iterations = 0;     // Newton iterations (function evaluations), all starts
  long long multistarts = 0;    // new contacts searched from all candidate starts
  long long fallbacks = 0;      // Newton did not converge from its first start: multi-start used
  long long failures = 0;       // no start converged: best point found used
  void reset() { *this = DetectionCounters(); }
};

struct DetectionSettings {
  // converged when |tangential gradient of f| < gradient_tolerance * (largest semi-axis of the pair)
  double gradient_tolerance = 1e-10;
  int max_iterations = 50;  // per start
  // a Newton step shorter than this (radians; positive definite reduced Hessian) is the last one:
  // applied by Taylor expansion of the last evaluation, accurate to O(step^2) like the step itself
  // (0: always evaluate again and test the gradient)
  double final_step = 1e-6;
  // a pair found apart: further Newton iterations towards the largest gap (at most
  // separation_iterations, until |g_t| <= separation_tolerance * L), so that the gap kept as the
  // margin of the pair style's conservative advancement lets it skip the pair for longer
  double separation_tolerance = 1e-3;
  int separation_iterations = 3;
  // closed forms for sphere pairs (off only in tests: the general search then runs on spheres)
  bool sphere_closed_form = true;
};

class EllipsoidContactDetector {
 public:
  explicit EllipsoidContactDetector(DetectionSettings settings = DetectionSettings())
      : settings_(settings) {}

  // Ellipsoid A against ellipsoid B. warm_normal (unit, A -> B) may be null: the last common
  // normal of a contact, or the last separating direction of a pair that was apart (the search
  // then continues from it, which keeps the contact on the branch it first touched on).
  ContactGeometry detect(const EllipsoidPose &a, const EllipsoidPose &b,
                         const Vec3 *warm_normal = nullptr);
  ContactGeometry detect(const PreparedEllipsoid &a, const PreparedEllipsoid &b,
                         const Vec3 *warm_normal = nullptr);
  // The same result written into out (the pair style's form, without copying the result). Not
  // touching: touching = false, overlap = 0, normal and separation as above; the other fields
  // are left as they were.
  void detect_into(const PreparedEllipsoid &a, const PreparedEllipsoid &b, const Vec3 *warm_normal,
                   ContactGeometry &out);

  // Ellipsoid A against the plane through plane_point with unit normal wall_normal pointing from
  // the wall into the domain (towards the particle's side). The returned normal points into the
  // wall (-wall_normal).
  ContactGeometry detect_plane(const EllipsoidPose &a, const Vec3 &plane_point,
                               const Vec3 &wall_normal);

  const DetectionSettings &settings() const { return settings_; }
  const DetectionCounters &counters() const { return counters_; }
  DetectionCounters &counters() { return counters_; }

 private:
  DetectionSettings settings_;
  DetectionCounters counters_;
};

// Largest semi-axis (bounding-sphere radius).
double bounding_radius(const EllipsoidPose &e);

}  // namespace contact
}  // namespace fluidbed
