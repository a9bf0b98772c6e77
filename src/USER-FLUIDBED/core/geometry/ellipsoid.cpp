// Geometry of ellipsoidal particles; see ellipsoid.h for conventions and sources.
#include "geometry/ellipsoid.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace fluidbed {
namespace geometry {

namespace {
constexpr double kPi = 3.14159265358979323846;

bool close(double x, double y, double rel_tol) { return std::fabs(x - y) <= rel_tol * std::max(x, y); }

Eigen::Quaterniond to_eigen(const Quat &q)
{
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}
}  // namespace

double volume(const Ellipsoid &e) { return 4.0 / 3.0 * kPi * e.semi[0] * e.semi[1] * e.semi[2]; }

double equivalent_diameter(const Ellipsoid &e) { return 2.0 * std::cbrt(e.semi[0] * e.semi[1] * e.semi[2]); }

double surface_area(const Ellipsoid &e)
{
  // Sort so that a >= b >= c.
  std::array<double, 3> s = e.semi;
  std::sort(s.begin(), s.end(), [](double x, double y) { return x > y; });
  const double a = s[0], b = s[1], c = s[2];
  if (close(a, c, 1e-12)) return 4.0 * kPi * a * a;  // sphere
  if (close(a, b, 1e-12)) return spheroid::surface_area(a, c);  // oblate: equatorial a, polar c
  if (close(b, c, 1e-12)) return spheroid::surface_area(b, a);  // prolate: equatorial b, polar a
  // Legendre (1825): S = 2 pi c^2 + 2 pi a b / sin(phi) [E(phi,k) sin^2(phi) + F(phi,k) cos^2(phi)]
  // with cos(phi) = c/a and k^2 = a^2 (b^2 - c^2) / (b^2 (a^2 - c^2)).
  const double phi = std::acos(c / a);
  const double k = std::sqrt(a * a * (b * b - c * c) / (b * b * (a * a - c * c)));
  const double sp = std::sin(phi), cp = std::cos(phi);
  return 2.0 * kPi * c * c +
      2.0 * kPi * a * b / sp * (std::ellint_2(k, phi) * sp * sp + std::ellint_1(k, phi) * cp * cp);
}

// The sphere has the largest sphericity, 1 (isoperimetric inequality); for an exact sphere the
// cube root in d_v and the surface formula can round to 1 + a few ulp, which the drag laws'
// range check (sphericity in (0, 1]) would refuse: clamp to 1.
double sphericity(const Ellipsoid &e)
{
  const double dv = equivalent_diameter(e);
  return std::min(1.0, kPi * dv * dv / surface_area(e));
}

double projected_area_body(const Ellipsoid &e, const Vec3 &n)
{
  const double a1 = e.semi[0], a2 = e.semi[1], a3 = e.semi[2];
  const double norm2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  const double t1 = a2 * a3 * n[0], t2 = a1 * a3 * n[1], t3 = a1 * a2 * n[2];
  return kPi * std::sqrt((t1 * t1 + t2 * t2 + t3 * t3) / norm2);
}

double crosswise_sphericity(double dv, double aperp) { return 0.25 * kPi * dv * dv / aperp; }

double crosswise_sphericity_body(const Ellipsoid &e, const Vec3 &n_body)
{
  return crosswise_sphericity(equivalent_diameter(e), projected_area_body(e, n_body));
}

bool is_sphere(const Ellipsoid &e, double rel_tol)
{
  return close(e.semi[0], e.semi[1], rel_tol) && close(e.semi[1], e.semi[2], rel_tol);
}

bool is_spheroid(const Ellipsoid &e, double rel_tol)
{
  return close(e.semi[0], e.semi[1], rel_tol) || close(e.semi[1], e.semi[2], rel_tol) ||
      close(e.semi[0], e.semi[2], rel_tol);
}

int symmetry_axis_index(const Ellipsoid &e, double rel_tol)
{
  if (is_sphere(e, rel_tol)) return 2;
  if (close(e.semi[0], e.semi[1], rel_tol)) return 2;
  if (close(e.semi[1], e.semi[2], rel_tol)) return 0;
  if (close(e.semi[0], e.semi[2], rel_tol)) return 1;
  return static_cast<int>(std::max_element(e.semi.begin(), e.semi.end()) - e.semi.begin());
}

double aspect_ratio(const Ellipsoid &e, double rel_tol)
{
  if (is_sphere(e, rel_tol)) return 1.0;
  if (is_spheroid(e, rel_tol)) {
    const int k = symmetry_axis_index(e, rel_tol);
    return e.semi[k] / e.semi[(k + 1) % 3];
  }
  const auto mm = std::minmax_element(e.semi.begin(), e.semi.end());
  return *mm.second / *mm.first;
}

ShapeInvariants shape_invariants(const Ellipsoid &e)
{
  ShapeInvariants s;
  s.equivalent_diameter = equivalent_diameter(e);
  s.aspect_ratio = aspect_ratio(e);
  s.sphericity = sphericity(e);
  s.volume = volume(e);
  s.symmetry_axis = symmetry_axis_index(e);
  s.sphere = is_sphere(e);
  return s;
}

const ShapeInvariants &ShapeInvariantsCache::get(const Ellipsoid &e)
{
  if (last_ >= 0 && keys_[last_] == e.semi) return values_[last_];
  for (int i = 0; i < n_; i++)
    if (keys_[i] == e.semi) return values_[last_ = i];
  const int slot = next_;
  next_ = (next_ + 1) % kCapacity;
  if (n_ < kCapacity) n_++;
  keys_[slot] = e.semi;
  values_[slot] = shape_invariants(e);
  return values_[last_ = slot];
}

double angle_to_body_axis(const Vec3 &n_body, int axis)
{
  const double nn = std::sqrt(n_body[0] * n_body[0] + n_body[1] * n_body[1] + n_body[2] * n_body[2]);
  return std::acos(std::min(1.0, std::fabs(n_body[axis]) / nn));
}

Vec3 body_to_lab(const Quat &q, const Vec3 &v)
{
  const Eigen::Vector3d r = to_eigen(q) * Eigen::Vector3d(v[0], v[1], v[2]);
  return {r.x(), r.y(), r.z()};
}

Vec3 lab_to_body(const Quat &q, const Vec3 &v)
{
  const Eigen::Vector3d r = to_eigen(q).conjugate() * Eigen::Vector3d(v[0], v[1], v[2]);
  return {r.x(), r.y(), r.z()};
}

double orientation_angle(const Ellipsoid &e, const Quat &q, const Vec3 &dir)
{
  return angle_to_body_axis(lab_to_body(q, dir), symmetry_axis_index(e));
}

namespace spheroid {

double surface_area(double r, double a)
{
  const double gamma = a / r;
  if (std::fabs(gamma - 1.0) < 1e-12) return 4.0 * kPi * r * r;
  double corr;
  if (gamma < 1.0) {  // oblate
    const double ecc = std::sqrt(1.0 - gamma * gamma);
    corr = 0.5 * (1.0 + (1.0 - ecc * ecc) / ecc * std::atanh(ecc));
  } else {  // prolate
    const double ecc = std::sqrt(1.0 - 1.0 / (gamma * gamma));
    corr = 0.5 * (1.0 + gamma / ecc * std::asin(ecc));
  }
  return 4.0 * kPi * r * r * corr;
}

double sphericity(double gamma)
{
  // d_v = 2 r gamma^(1/3); Phi = pi d_v^2 / S = gamma^(2/3) / S_corr.
  return std::min(1.0, 4.0 * kPi * std::cbrt(gamma * gamma) / surface_area(1.0, gamma));  // <= 1, see above
}

double projected_area(double r, double a, double theta)
{
  const double c = std::cos(theta), s = std::sin(theta);
  return kPi * r * std::sqrt(r * r * c * c + a * a * s * s);
}

double crosswise_sphericity(double gamma, double theta)
{
  const double c = std::cos(theta), s = std::sin(theta);
  return std::cbrt(gamma * gamma) / std::sqrt(c * c + gamma * gamma * s * s);
}

}  // namespace spheroid
}  // namespace geometry
}  // namespace fluidbed

namespace fluidbed {
namespace geometry {

double lengthwise_sphericity_body(const Ellipsoid &e, const Vec3 &n_body)
{
  // orthonormal pair (t1, t2) normal to n
  const double nn = std::sqrt(n_body[0] * n_body[0] + n_body[1] * n_body[1] + n_body[2] * n_body[2]);
  const Vec3 n{n_body[0] / nn, n_body[1] / nn, n_body[2] / nn};
  Vec3 a = std::fabs(n[0]) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
  const double an = a[0] * n[0] + a[1] * n[1] + a[2] * n[2];
  Vec3 t1{a[0] - an * n[0], a[1] - an * n[1], a[2] - an * n[2]};
  const double t1n = std::sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
  for (double &v : t1) v /= t1n;
  const Vec3 t2{n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0]};
  constexpr int kSamples = 8;
  double along = 0.0;
  for (int k = 0; k < kSamples; k++) {
    const double phi = 3.14159265358979323846 * k / kSamples;
    const Vec3 m{std::cos(phi) * t1[0] + std::sin(phi) * t2[0], std::cos(phi) * t1[1] + std::sin(phi) * t2[1],
                 std::cos(phi) * t1[2] + std::sin(phi) * t2[2]};
    along += projected_area_body(e, m);
  }
  along /= kSamples;
  const double dv = equivalent_diameter(e);
  return 0.25 * 3.14159265358979323846 * dv * dv / (0.5 * surface_area(e) - along);
}

}  // namespace geometry
}  // namespace fluidbed
