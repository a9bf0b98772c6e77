// Unit tests of core/geometry/ellipsoid: checked against closed forms, an independent numerical
// quadrature written here, and the reference table of doc/fluidbed_physics_reference.rst (Spheroid geometry)
// (values derived independently of this code).
#include "geometry/ellipsoid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace geo = fluidbed::geometry;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Surface area of an ellipsoid by direct quadrature of |dr/du x dr/dv| over the parametrisation
// r = (a cos u sin v, b sin u sin v, c cos v): independent of the closed forms under test.
double surface_by_quadrature(double a, double b, double c, int n = 800)
{
  double sum = 0.0;
  const double du = 2.0 * kPi / n, dv = kPi / n;
  for (int i = 0; i < n; i++) {
    const double u = (i + 0.5) * du;
    for (int j = 0; j < n; j++) {
      const double v = (j + 0.5) * dv;
      const double su = std::sin(u), cu = std::cos(u), sv = std::sin(v), cv = std::cos(v);
      // dr/du = (-a su sv, b cu sv, 0); dr/dv = (a cu cv, b su cv, -c sv)
      const double nx = -b * c * cu * sv * sv;
      const double ny = -a * c * su * sv * sv;
      const double nz = -a * b * sv * cv * (su * su + cu * cu);
      sum += std::sqrt(nx * nx + ny * ny + nz * nz);
    }
  }
  return sum * du * dv;
}

// Projected (shadow) area by rasterising the silhouette: a point p of the plane normal to n is in
// the shadow if the line p + t n meets the ellipsoid. Independent of the closed form under test.
double shadow_area_by_raster(const geo::Ellipsoid &e, const geo::Vec3 &n, int m = 1200)
{
  // orthonormal basis (t1, t2) of the plane normal to n
  geo::Vec3 h = std::fabs(n[0]) < 0.9 ? geo::Vec3{1, 0, 0} : geo::Vec3{0, 1, 0};
  geo::Vec3 t1{n[1] * h[2] - n[2] * h[1], n[2] * h[0] - n[0] * h[2], n[0] * h[1] - n[1] * h[0]};
  double l = std::sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
  for (double &x : t1) x /= l;
  geo::Vec3 t2{n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0]};
  const double R = std::max({e.semi[0], e.semi[1], e.semi[2]});
  const double h2 = 2.0 * R / m;
  int inside = 0;
  for (int i = 0; i < m; i++)
    for (int j = 0; j < m; j++) {
      const double s1 = -R + (i + 0.5) * h2, s2 = -R + (j + 0.5) * h2;
      double p[3], d[3];
      for (int k = 0; k < 3; k++) {
        p[k] = (s1 * t1[k] + s2 * t2[k]) / e.semi[k];
        d[k] = n[k] / e.semi[k];
      }
      // |p + t d|^2 = 1 has a real root?
      const double A = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      const double B = 2.0 * (p[0] * d[0] + p[1] * d[1] + p[2] * d[2]);
      const double C = p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - 1.0;
      if (B * B - 4.0 * A * C >= 0.0) inside++;
    }
  return inside * h2 * h2;
}
}  // namespace

TEST(EllipsoidGeometry, SphereLimits)
{
  geo::Ellipsoid s{{0.5, 0.5, 0.5}};
  EXPECT_NEAR(geo::volume(s), kPi / 6.0, 1e-14);
  EXPECT_NEAR(geo::equivalent_diameter(s), 1.0, 1e-14);
  EXPECT_NEAR(geo::surface_area(s), kPi, 1e-14);
  EXPECT_NEAR(geo::sphericity(s), 1.0, 1e-14);
  EXPECT_NEAR(geo::projected_area_body(s, {0.3, -0.4, 0.866}), kPi / 4.0, 1e-14);
  EXPECT_NEAR(geo::crosswise_sphericity_body(s, {1, 0, 0}), 1.0, 1e-14);
  EXPECT_TRUE(geo::is_sphere(s));
  EXPECT_DOUBLE_EQ(geo::aspect_ratio(s), 1.0);
}

// An exact sphere of any size has sphericity 1, never 1 + round-off (the drag laws refuse > 1: a bed of
// 7 mm spheres once stopped multi-nonspherical on its first step with 1 + 4e-16).
TEST(EllipsoidGeometry, SphereSphericityNeverExceedsOne)
{
  for (double r = 1e-4; r < 2e-2; r *= 1.0137) {
    const double phi = geo::sphericity(geo::Ellipsoid{{r, r, r}});
    EXPECT_LE(phi, 1.0) << "r=" << r;
    EXPECT_NEAR(phi, 1.0, 1e-14) << "r=" << r;
  }
  EXPECT_LE(geo::sphericity(geo::Ellipsoid{{3.5e-3, 3.5e-3, 3.5e-3}}), 1.0);
  EXPECT_LE(geo::spheroid::sphericity(1.0), 1.0);
  EXPECT_NEAR(geo::spheroid::sphericity(1.0), 1.0, 1e-14);
}

TEST(EllipsoidGeometry, SpheroidSurfaceMatchesQuadrature)
{
  for (double gamma : {0.25, 0.5, 0.75, 1.5, 2.0, 3.5, 5.33}) {
    const double r = 1.0, a = gamma;
    const double quad = surface_by_quadrature(r, r, a);
    EXPECT_NEAR(geo::spheroid::surface_area(r, a) / quad, 1.0, 2e-5) << "gamma=" << gamma;
    // the general (sorted, dispatching) function agrees for either orientation of the axis
    EXPECT_NEAR(geo::surface_area(geo::Ellipsoid{{a, r, r}}) / quad, 1.0, 2e-5) << "gamma=" << gamma;
  }
}

TEST(EllipsoidGeometry, TriaxialSurfaceMatchesQuadrature)
{
  for (auto s : {geo::Vec3{3.0, 2.0, 1.0}, geo::Vec3{1.0, 1.3, 0.4}, geo::Vec3{0.2, 1.0, 0.7}}) {
    const double quad = surface_by_quadrature(s[0], s[1], s[2]);
    EXPECT_NEAR(geo::surface_area(geo::Ellipsoid{s}) / quad, 1.0, 2e-5);
  }
}

// doc/fluidbed_physics_reference.rst spheroid reference table: AR -> (Phi, Phi_perp(0 deg), Phi_perp(90 deg)).
TEST(EllipsoidGeometry, SphericityReferenceTable)
{
  struct Row { double ar, phi, p0, p90; };
  const Row rows[] = {{0.25, 0.7004, 0.397, 1.587}, {0.28, 0.7386, 0.428, 1.529}, {0.5, 0.9129, 0.630, 1.260},
                      {0.75, 0.9848, 0.826, 1.101}, {1.0, 1.0, 1.0, 1.0},         {1.5, 0.9733, 1.310, 0.874},
                      {2.0, 0.9287, 1.587, 0.794},  {2.5, 0.8851, 1.842, 0.737},  {3.5, 0.8119, 2.305, 0.659},
                      {5.33, 0.7180, 3.051, 0.573}};
  for (const Row &row : rows) {
    EXPECT_NEAR(geo::spheroid::sphericity(row.ar), row.phi, 6e-5) << "AR=" << row.ar;
    EXPECT_NEAR(geo::spheroid::crosswise_sphericity(row.ar, 0.0), row.p0, 6e-4) << "AR=" << row.ar;
    EXPECT_NEAR(geo::spheroid::crosswise_sphericity(row.ar, 0.5 * kPi), row.p90, 6e-4) << "AR=" << row.ar;
    // the general ellipsoid functions agree with the spheroid closed forms
    geo::Ellipsoid e{{1.0, 1.0, row.ar}};
    EXPECT_NEAR(geo::sphericity(e), geo::spheroid::sphericity(row.ar), 1e-12);
    EXPECT_NEAR(geo::crosswise_sphericity_body(e, {0, 0, 1}), geo::spheroid::crosswise_sphericity(row.ar, 0.0), 1e-12);
    EXPECT_NEAR(geo::crosswise_sphericity_body(e, {1, 0, 0}),
                geo::spheroid::crosswise_sphericity(row.ar, 0.5 * kPi), 1e-12);
  }
}

TEST(EllipsoidGeometry, ProjectedAreaAgreesWithSpheroidFormulaAndRaster)
{
  const double r = 0.7, a = 1.9;
  geo::Ellipsoid e{{r, r, a}};
  for (double theta_deg : {0.0, 20.0, 45.0, 70.0, 90.0}) {
    const double t = theta_deg * kPi / 180.0;
    const geo::Vec3 n{std::sin(t), 0.0, std::cos(t)};
    const double closed = geo::spheroid::projected_area(r, a, t);
    EXPECT_NEAR(geo::projected_area_body(e, n), closed, 1e-12 * closed) << "theta=" << theta_deg;
  }
  // triaxial: silhouette rasterisation (1200^2 pixels -> ~0.3% accuracy)
  geo::Ellipsoid t{{1.0, 0.6, 0.3}};
  for (auto n : {geo::Vec3{1, 0, 0}, geo::Vec3{0.48, 0.6, 0.64}, geo::Vec3{0, 0.8, 0.6}}) {
    const double exact = geo::projected_area_body(t, n);
    EXPECT_NEAR(shadow_area_by_raster(t, n) / exact, 1.0, 5e-3);
  }
}

TEST(EllipsoidGeometry, SymmetryAxisAndAspectRatio)
{
  EXPECT_EQ(geo::symmetry_axis_index(geo::Ellipsoid{{1, 1, 3}}), 2);
  EXPECT_EQ(geo::symmetry_axis_index(geo::Ellipsoid{{3, 1, 1}}), 0);
  EXPECT_EQ(geo::symmetry_axis_index(geo::Ellipsoid{{1, 0.2, 1}}), 1);
  EXPECT_NEAR(geo::aspect_ratio(geo::Ellipsoid{{1, 1, 3}}), 3.0, 1e-14);
  EXPECT_NEAR(geo::aspect_ratio(geo::Ellipsoid{{1, 0.25, 1}}), 0.25, 1e-14);  // oblate < 1
  EXPECT_NEAR(geo::aspect_ratio(geo::Ellipsoid{{3, 2, 1}}), 3.0, 1e-14);     // triaxial: max/min
  EXPECT_TRUE(geo::is_spheroid(geo::Ellipsoid{{2, 1, 1}}));
  EXPECT_FALSE(geo::is_spheroid(geo::Ellipsoid{{3, 2, 1}}));
}

TEST(EllipsoidGeometry, QuaternionRotationAndOrientationAngle)
{
  // rotation by angle phi about y: q = (cos phi/2, 0, sin phi/2, 0); body z -> (sin phi, 0, cos phi)
  const double phi = 0.6;
  const geo::Quat q{std::cos(phi / 2), 0.0, std::sin(phi / 2), 0.0};
  const geo::Vec3 z = geo::body_to_lab(q, {0, 0, 1});
  EXPECT_NEAR(z[0], std::sin(phi), 1e-14);
  EXPECT_NEAR(z[1], 0.0, 1e-14);
  EXPECT_NEAR(z[2], std::cos(phi), 1e-14);
  const geo::Vec3 back = geo::lab_to_body(q, z);
  EXPECT_NEAR(back[2], 1.0, 1e-14);

  geo::Ellipsoid prolate{{1, 1, 3}};
  EXPECT_NEAR(geo::orientation_angle(prolate, q, {0, 0, 1}), phi, 1e-12);
  EXPECT_NEAR(geo::orientation_angle(prolate, q, {0, 0, -2}), phi, 1e-12);  // folded, unnormalised dir
  EXPECT_NEAR(geo::orientation_angle(prolate, q, {1, 0, 0}), 0.5 * kPi - phi, 1e-12);
  // an oblate particle's symmetry axis is its short one
  geo::Ellipsoid oblate{{1, 0.3, 1}};  // symmetry axis = body y, unchanged by a rotation about y
  EXPECT_NEAR(geo::orientation_angle(oblate, q, {0, 1, 0}), 0.0, 1e-7);
}

TEST(EllipsoidGeometry, ShapeInvariantsAndCache)
{
  geo::Ellipsoid pro{{1.0, 1.0, 3.5}}, obl{{1.0, 0.25, 1.0}}, sph{{0.5, 0.5, 0.5}};
  const geo::ShapeInvariants p = geo::shape_invariants(pro);
  EXPECT_NEAR(p.sphericity, 0.8119, 6e-5);  // reference table, AR 3.5
  EXPECT_NEAR(p.aspect_ratio, 3.5, 1e-14);
  EXPECT_NEAR(p.equivalent_diameter, 2.0 * std::cbrt(3.5), 1e-14);
  EXPECT_EQ(p.symmetry_axis, 2);
  EXPECT_FALSE(p.sphere);
  EXPECT_TRUE(geo::shape_invariants(sph).sphere);

  geo::ShapeInvariantsCache cache;
  EXPECT_NEAR(cache.get(obl).aspect_ratio, 0.25, 1e-14);
  EXPECT_NEAR(cache.get(pro).aspect_ratio, 3.5, 1e-14);
  EXPECT_NEAR(cache.get(obl).sphericity, 0.7004, 6e-5);
  EXPECT_EQ(cache.size(), 2);
  // more distinct shapes than the capacity: entries are recycled, values stay right
  for (int i = 0; i < 3 * geo::ShapeInvariantsCache::kCapacity; i++) {
    const double g = 1.0 + 0.1 * i;
    geo::Ellipsoid e{{1.0, 1.0, g}};
    EXPECT_NEAR(cache.get(e).aspect_ratio, g, 1e-12);
    EXPECT_NEAR(cache.get(e).sphericity, geo::spheroid::sphericity(g), 1e-12);
  }
  EXPECT_EQ(cache.size(), geo::ShapeInvariantsCache::kCapacity);
  EXPECT_NEAR(cache.get(pro).sphericity, 0.8119, 6e-5);

  // angle_to_body_axis is the orientation angle seen from the body frame
  const double phi = 0.4;
  const geo::Quat q{std::cos(phi / 2), std::sin(phi / 2), 0.0, 0.0};  // about x
  const geo::Vec3 nb = geo::lab_to_body(q, {0, 0, 1});
  EXPECT_NEAR(geo::angle_to_body_axis(nb, 2), geo::orientation_angle(pro, q, {0, 0, 1}), 1e-12);
  EXPECT_NEAR(geo::angle_to_body_axis(nb, 2), phi, 1e-12);
}

// Lengthwise sphericity: 1 for a sphere (half surface 2 pi r^2 minus the longitudinal projection pi r^2 is
// pi r^2); for a prolate spheroid with the flow along its axis, every longitudinal projection is the
// ellipse pi r a, so Phi_par = r_v^2 / (S/(2 pi) - r a) with the exact spheroid surface.
TEST(EllipsoidGeometry, LengthwiseSphericity)
{
  using namespace fluidbed::geometry;
  Ellipsoid s;
  s.semi = {0.3, 0.3, 0.3};
  EXPECT_NEAR(lengthwise_sphericity_body(s, {0.2, 0.5, 0.7}), 1.0, 1e-12);
  Ellipsoid p;
  const double r = 1.0, a = 2.5;
  p.semi = {r, r, a};
  const double rv2 = std::pow(r * r * a, 2.0 / 3.0);
  const double S = spheroid::surface_area(r, a);
  EXPECT_NEAR(lengthwise_sphericity_body(p, {0, 0, 1}), rv2 / (S / (2 * M_PI) - r * a), 1e-12);
}
