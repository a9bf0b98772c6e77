// Unit tests of core/contact/ellipsoid_contact against references written here independently of
// the code under test:
//  * penetration depth by brute force: the minimum over a dense Fibonacci grid of directions,
//    refined by a pattern search, of h_A(n) + h_B(-n) - n.d, with the support functions built
//    from axis-angle rotation matrices (not the quaternion code of the core);
//  * surface points checked on the implicit equations of both ellipsoids, normals checked as the
//    gradients of those implicit functions;
//  * R* from the gap between the two surfaces measured by ray intersections at small tangential
//    offsets (gap = 1/2 xi^T (K_A + K_B) xi), and for a plane from Gauss' curvature of the
//    ellipsoid, 1 / (a^2 b^2 c^2 (x^2/a^4 + y^2/b^4 + z^2/c^4)^2).
#include "contact/ellipsoid_contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace ct = fluidbed::contact;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct V {
  double x, y, z;
};
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V operator*(double s, V a) { return {s * a.x, s * a.y, s * a.z}; }
double dotp(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double len(V a) { return std::sqrt(dotp(a, a)); }
V unit(V a) { return (1.0 / len(a)) * a; }
V cross(V a, V b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// Reference ellipsoid: centre, semi-axes, rotation R (columns = body axes in the lab) from an
// axis-angle pair by Rodrigues' formula.
struct RefEllipsoid {
  V c;
  double a[3];
  V axis[3];  // lab directions of the body axes

  V to_body(V p) const { return {dotp(p, axis[0]), dotp(p, axis[1]), dotp(p, axis[2])}; }
  V to_lab(V b) const { return b.x * axis[0] + b.y * axis[1] + b.z * axis[2]; }
  // support function and support point
  double support(V n) const {
    const V nb = to_body(n);
    const V s{a[0] * nb.x, a[1] * nb.y, a[2] * nb.z};
    return dotp(n, c) + len(s);
  }
  V support_point(V n) const {
    const V nb = to_body(n);
    const V s = unit(V{a[0] * nb.x, a[1] * nb.y, a[2] * nb.z});
    return c + to_lab(V{a[0] * s.x, a[1] * s.y, a[2] * s.z});
  }
  double implicit(V p) const {  // (x/a)^2 + ... at the lab point p
    const V b = to_body(p - c);
    return b.x * b.x / (a[0] * a[0]) + b.y * b.y / (a[1] * a[1]) + b.z * b.z / (a[2] * a[2]);
  }
  V outward_normal(V p) const {
    const V b = to_body(p - c);
    return unit(to_lab(V{b.x / (a[0] * a[0]), b.y / (a[1] * a[1]), b.z / (a[2] * a[2])}));
  }
  // largest t with p + t dir on the surface (where a ray from inside or before the body exits)
  double ray_exit(V p, V dir) const {
    const V pb = to_body(p - c), db = to_body(dir);
    const double qa = db.x * db.x / (a[0] * a[0]) + db.y * db.y / (a[1] * a[1]) +
                      db.z * db.z / (a[2] * a[2]);
    const double qb = 2.0 * (pb.x * db.x / (a[0] * a[0]) + pb.y * db.y / (a[1] * a[1]) +
                             pb.z * db.z / (a[2] * a[2]));
    const double qc = pb.x * pb.x / (a[0] * a[0]) + pb.y * pb.y / (a[1] * a[1]) +
                      pb.z * pb.z / (a[2] * a[2]) - 1.0;
    return (-qb + std::sqrt(qb * qb - 4.0 * qa * qc)) / (2.0 * qa);
  }
};

RefEllipsoid make_ref(V c, double a0, double a1, double a2, V rot_axis, double angle) {
  RefEllipsoid e;
  e.c = c;
  e.a[0] = a0;
  e.a[1] = a1;
  e.a[2] = a2;
  const V k = unit(rot_axis);
  const V basis[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < 3; ++i) {  // Rodrigues: v cos + (k x v) sin + k (k.v)(1 - cos)
    const V v = basis[i];
    e.axis[i] = std::cos(angle) * v + std::sin(angle) * cross(k, v) +
                (dotp(k, v) * (1.0 - std::cos(angle))) * k;
  }
  return e;
}

ct::EllipsoidPose pose_of(const RefEllipsoid &e, V rot_axis, double angle) {
  ct::EllipsoidPose p;
  p.centre = {e.c.x, e.c.y, e.c.z};
  p.semi = {e.a[0], e.a[1], e.a[2]};
  const V k = unit(rot_axis);
  p.quat = {std::cos(angle / 2), std::sin(angle / 2) * k.x, std::sin(angle / 2) * k.y,
            std::sin(angle / 2) * k.z};
  return p;
}

// Brute-force penetration depth: min over unit n of support_A(n) + support_B(-n), by a Fibonacci grid and a shrinking pattern search in angles.
struct RefResult {
  double depth;
  V normal;
};
RefResult brute_force_depth(const RefEllipsoid &A, const RefEllipsoid &B) {
  auto f = [&](V n) { return A.support(n) + B.support(-1.0 * n); };
  const int ngrid = 20000;
  std::vector<std::pair<double, V>> best;
  for (int i = 0; i < ngrid; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / ngrid;
    const double r = std::sqrt(1.0 - z * z);
    const double ph = i * kPi * (3.0 - std::sqrt(5.0));
    const V n{r * std::cos(ph), r * std::sin(ph), z};
    best.push_back({f(n), n});
  }
  std::partial_sort(best.begin(), best.begin() + 8, best.end(),
                    [](const auto &p, const auto &q) { return p.first < q.first; });
  RefResult out{1e300, {0, 0, 1}};
  for (int s = 0; s < 8; ++s) {
    // pattern search in a rotated frame where the start is at the equator (no pole problems)
    const V n0 = best[s].second;
    const V e1 = unit(cross(n0, std::fabs(n0.x) < 0.7 ? V{1, 0, 0} : V{0, 1, 0}));
    const V e2 = cross(n0, e1);
    auto g = [&](double u, double v) { return f(unit(n0 + u * e1 + v * e2)); };
    double u = 0, v = 0, fu = g(0, 0), step = 0.05;
    while (step > 1e-11) {
      bool moved = false;
      const double du[4] = {step, -step, 0, 0}, dv[4] = {0, 0, step, -step};
      for (int k = 0; k < 4; ++k) {
        const double ft = g(u + du[k], v + dv[k]);
        if (ft < fu) {
          fu = ft;
          u += du[k];
          v += dv[k];
          moved = true;
        }
      }
      if (!moved) step *= 0.5;
    }
    if (fu < out.depth) out = {fu, unit(n0 + u * e1 + v * e2)};
  }
  return out;
}

V as_v(const ct::Vec3 &a) { return {a[0], a[1], a[2]}; }

// The random spheroid pair of one trial: aspect ratios ars[trial % 6] and ars[(trial / 6) % 6],
// equivalent radii 0.5-1, random orientations (axis-angle), and B placed along a random unit u at
// the fraction frac_lo + frac_span * U(0, 1) of the centre distance at which the support
// functions along u meet (< 1: overlapping along u; >= 1: apart along u).
struct RandomPair {
  RefEllipsoid A, B;
  V ka, kb;
  double ta, tb;
  double reach;  // that centre distance along u
  ct::EllipsoidPose pose_a() const { return pose_of(A, ka, ta); }
  ct::EllipsoidPose pose_b() const { return pose_of(B, kb, tb); }
};
RandomPair random_spheroid_pair(std::mt19937 &rng, const double *ars, int trial, double frac_lo,
                                double frac_span) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double ar_a = ars[trial % 6], ar_b = ars[(trial / 6) % 6];
  const double ra = 0.5 + 0.5 * uni(rng), rb = 0.5 + 0.5 * uni(rng);
  auto rand_axis = [&]() { return V{uni(rng) - 0.5, uni(rng) - 0.5, uni(rng) - 0.5}; };
  RandomPair p;
  p.ka = rand_axis();
  p.kb = rand_axis();
  p.ta = 2 * kPi * uni(rng);
  p.tb = 2 * kPi * uni(rng);
  const V u = unit(rand_axis());
  p.A = make_ref({0.1, -0.2, 0.3}, ra, ra, ar_a * ra, p.ka, p.ta);
  p.B = make_ref({0, 0, 0}, rb, rb, ar_b * rb, p.kb, p.tb);
  p.reach = p.A.support(u) - dotp(u, p.A.c) + p.B.support(-1.0 * u);
  const double frac = frac_lo + frac_span * uni(rng);
  p.B.c = p.A.c + (frac * p.reach) * u;
  return p;
}

}  // namespace

// Random oblate and prolate spheroids (AR 0.25 - 5), random orientations, centre distances from
// deep to no overlap: depth, normal and contact point against the brute-force reference.
TEST(ContactDetection, RandomSpheroidPairsMatchBruteForce)
{
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  ct::EllipsoidContactDetector detector;
  int touching = 0, separated = 0;
  const double ars[] = {0.25, 0.5, 2.0, 5.0, 0.4, 3.0};
  for (int trial = 0; trial < 48; ++trial) {
    // along u the support distances add up to reach; B at 0.70-1.01 of it
    const RandomPair pair = random_spheroid_pair(rng, ars, trial, 0.70, 0.31);
    const RefEllipsoid &A = pair.A, &B = pair.B;

    const RefResult ref = brute_force_depth(A, B);
    const ct::ContactGeometry g = detector.detect(pair.pose_a(), pair.pose_b());
    const double amin = std::min({A.a[0], A.a[1], A.a[2], B.a[0], B.a[1], B.a[2]});
    if (ref.depth <= 0.0) {
      EXPECT_FALSE(g.touching) << "trial " << trial << " ref depth " << ref.depth;
      ++separated;
      continue;
    }
    ASSERT_TRUE(g.touching) << "trial " << trial << " ref depth " << ref.depth;
    ++touching;
    EXPECT_NEAR(g.overlap, ref.depth, 1e-6 * amin) << "trial " << trial;
    const V n = as_v(g.normal);
    EXPECT_NEAR(len(n - ref.normal), 0.0, 1e-6) << "trial " << trial;
    const V pa = A.support_point(ref.normal), pb = B.support_point(-1.0 * ref.normal);
    const V p_ref = 0.5 * (pa + pb);
    EXPECT_NEAR(len(as_v(g.point) - p_ref), 0.0, 1e-6 * amin) << "trial " << trial;
    // independent properties: surface points on the surfaces, normals along +-n, depth = gap
    EXPECT_NEAR(A.implicit(as_v(g.surface_a)), 1.0, 1e-10);
    EXPECT_NEAR(B.implicit(as_v(g.surface_b)), 1.0, 1e-10);
    EXPECT_NEAR(len(A.outward_normal(as_v(g.surface_a)) - n), 0.0, 1e-7);
    EXPECT_NEAR(len(B.outward_normal(as_v(g.surface_b)) + n), 0.0, 1e-7);
    EXPECT_NEAR(dotp(as_v(g.surface_a) - as_v(g.surface_b), n), g.overlap, 1e-12);
  }
  EXPECT_GT(touching, 25);
  EXPECT_GT(separated, 2);
  EXPECT_EQ(detector.counters().failures, 0);
}

// A pair apart: the returned direction separates with the returned gap (a lower bound of the
// distance, the largest gap over all directions, by brute force), and the search's refinement of
// the gap gets it close to that distance (the margin of the pair style's skipping).
TEST(ContactDetection, SeparatedPairsReturnNearlyTheLargestGap)
{
  std::mt19937 rng(77031);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  ct::EllipsoidContactDetector detector;
  const double ars[] = {0.25, 0.5, 2.0, 5.0, 1.0, 3.0};
  std::vector<double> ratios;
  for (int trial = 0; trial < 60; ++trial) {
    const RandomPair pair = random_spheroid_pair(rng, ars, trial, 1.0, 0.2);  // apart along u at least
    const RefEllipsoid &A = pair.A, &B = pair.B;
    const double reach = pair.reach;
    const ct::EllipsoidPose pa = pair.pose_a(), pb = pair.pose_b();
    const double bound = *std::max_element(A.a, A.a + 3) + *std::max_element(B.a, B.a + 3);
    if (len(B.c - A.c) >= bound) continue;  // the bounding-sphere test alone decides
    const ct::ContactGeometry g = detector.detect(pa, pb);
    ASSERT_FALSE(g.touching) << "trial " << trial;
    ASSERT_GT(g.separation, 0.0) << "trial " << trial;
    const V n = as_v(g.normal);
    EXPECT_NEAR(len(n), 1.0, 1e-12);
    // the gap along n from the reference support functions
    const double gap = -(A.support(n) + B.support(-1.0 * n));
    EXPECT_NEAR(g.separation, gap, 1e-12 * reach) << "trial " << trial;
    const double distance = -brute_force_depth(A, B).depth;
    EXPECT_LE(g.separation, distance * (1.0 + 1e-9)) << "trial " << trial;
    ratios.push_back(g.separation / distance);
  }
  ASSERT_GT(ratios.size(), 20u);
  std::sort(ratios.begin(), ratios.end());
  EXPECT_GT(ratios[ratios.size() / 2], 0.999);  // median
  EXPECT_GT(ratios[ratios.size() / 10], 0.9);   // 10th percentile
}

// The last Newton step applied by Taylor expansion (DetectionSettings::final_step) against the
// same search that evaluates again and tests the gradient (final_step = 0), from warm starts
// 1e-9 - 1e-6 rad off the common normal (a contact followed from the last time step).
TEST(ContactDetection, LinearizedFinalStepMatchesFullEvaluation)
{
  std::mt19937 rng(5150);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  ct::DetectionSettings exact_settings;
  exact_settings.final_step = 0.0;
  ct::EllipsoidContactDetector fast, exact(exact_settings);
  const double ars[] = {0.25, 0.5, 2.0, 5.0, 1.0, 3.0};
  int tested = 0, one_step = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const RandomPair pair = random_spheroid_pair(rng, ars, trial, 0.9, 0.099);
    const RefEllipsoid &A = pair.A, &B = pair.B;
    const ct::PreparedEllipsoid pa = ct::prepare(pair.pose_a()), pb = ct::prepare(pair.pose_b());
    const ct::ContactGeometry cold = exact.detect(pa, pb);
    if (!cold.touching) continue;
    const V t = unit(cross(as_v(cold.normal), V{uni(rng) - 0.5, uni(rng) - 0.5, uni(rng) - 0.5}));
    const double angle = std::pow(10.0, -9.0 + 3.0 * uni(rng));
    const ct::Vec3 warm{cold.normal[0] + angle * t.x, cold.normal[1] + angle * t.y,
                        cold.normal[2] + angle * t.z};
    const ct::ContactGeometry gf = fast.detect(pa, pb, &warm), ge = exact.detect(pa, pb, &warm);
    ASSERT_TRUE(gf.touching && ge.touching) << "trial " << trial;
    ++tested;
    if (gf.iterations == 1) ++one_step;
    const double amin = std::min({A.a[0], A.a[1], A.a[2], B.a[0], B.a[1], B.a[2]});
    EXPECT_NEAR(gf.overlap, ge.overlap, 1e-12 * amin) << "trial " << trial;
    EXPECT_NEAR(len(as_v(gf.normal) - as_v(ge.normal)), 0.0, 1e-10) << "trial " << trial;
    EXPECT_NEAR(len(as_v(gf.normal)), 1.0, 1e-14) << "trial " << trial;
    EXPECT_NEAR(len(as_v(gf.point) - as_v(ge.point)), 0.0, 1e-10 * amin) << "trial " << trial;
    EXPECT_NEAR(len(as_v(gf.surface_a) - as_v(ge.surface_a)), 0.0, 1e-10 * amin) << "trial " << trial;
    EXPECT_NEAR(len(as_v(gf.surface_b) - as_v(ge.surface_b)), 0.0, 1e-10 * amin) << "trial " << trial;
    EXPECT_NEAR(gf.contact_radius, ge.contact_radius, 1e-9 * ge.contact_radius) << "trial " << trial;
    // and the independent properties of the surface points
    EXPECT_NEAR(A.implicit(as_v(gf.surface_a)), 1.0, 1e-10);
    EXPECT_NEAR(B.implicit(as_v(gf.surface_b)), 1.0, 1e-10);
  }
  EXPECT_GT(tested, 60);
  EXPECT_GT(one_step, tested / 2);  // the shortcut was taken
}

// Warm start from a perturbed stored normal converges to the same contact.
TEST(ContactDetection, WarmStartGivesSameContact)
{
  const V ka{0.3, 1.0, -0.2}, kb{-1.0, 0.4, 0.7};
  RefEllipsoid A = make_ref({0, 0, 0}, 0.5, 0.5, 1.5, ka, 0.9);
  RefEllipsoid B = make_ref({1.1, 0.5, 0.2}, 0.8, 0.8, 0.3, kb, 2.1);
  ct::EllipsoidContactDetector det;
  const ct::ContactGeometry cold = det.detect(pose_of(A, ka, 0.9), pose_of(B, kb, 2.1));
  ASSERT_TRUE(cold.touching);
  const V warm_v = unit(as_v(cold.normal) + V{0.02, -0.03, 0.01});
  const ct::Vec3 warm{warm_v.x, warm_v.y, warm_v.z};
  const long long runs_before = det.counters().newton_runs;
  const ct::ContactGeometry hot = det.detect(pose_of(A, ka, 0.9), pose_of(B, kb, 2.1), &warm);
  ASSERT_TRUE(hot.touching);
  EXPECT_EQ(det.counters().newton_runs - runs_before, 1);  // one search, no multi-start
  EXPECT_NEAR(hot.overlap, cold.overlap, 1e-13);
  EXPECT_NEAR(len(as_v(hot.normal) - as_v(cold.normal)), 0.0, 1e-9);
  EXPECT_LE(hot.iterations, 8);
}

// Spheres: closed form, R* = R1 R2 / (R1 + R2) exactly; a sphere on a plane: R* = R.
TEST(ContactDetection, SpheresReduceToStandardHertzGeometry)
{
  ct::EllipsoidContactDetector det;
  ct::EllipsoidPose a, b;
  a.semi = {0.7, 0.7, 0.7};
  b.semi = {0.4, 0.4, 0.4};
  a.centre = {0.1, 0.2, 0.3};
  b.centre = {0.1 + 0.6, 0.2 + 0.8, 0.3};  // distance 1.0, overlap 0.1
  const ct::ContactGeometry g = det.detect(a, b);
  ASSERT_TRUE(g.touching);
  EXPECT_DOUBLE_EQ(g.contact_radius, 0.7 * 0.4 / 1.1);
  EXPECT_NEAR(g.overlap, 0.1, 1e-15);
  EXPECT_NEAR(g.normal[0], 0.6, 1e-15);
  EXPECT_NEAR(g.normal[1], 0.8, 1e-15);
  // contact point at R1 - delta/2 from centre 1 (LAMMPS pair granular's lever arm)
  EXPECT_NEAR(g.point[0], 0.1 + 0.6 * 0.65, 1e-15);
  EXPECT_NEAR(g.point[1], 0.2 + 0.8 * 0.65, 1e-15);

  const ct::ContactGeometry w = det.detect_plane(a, {0, 0, -0.3}, {0, 0, 1});
  ASSERT_TRUE(w.touching);
  EXPECT_DOUBLE_EQ(w.contact_radius, 0.7);
  EXPECT_NEAR(w.overlap, 0.1, 1e-15);
  EXPECT_NEAR(w.normal[2], -1.0, 0.0);

  // an ellipsoid treated numerically with all axes equal but one perturbed by 1e-9 approaches
  // the sphere result continuously
  ct::EllipsoidPose an = a;
  an.semi[2] = 0.7 * (1 + 1e-9);
  const ct::ContactGeometry gn = det.detect(an, b);
  ASSERT_TRUE(gn.touching);
  EXPECT_NEAR(gn.overlap, 0.1, 1e-8);
  EXPECT_NEAR(gn.contact_radius, 0.7 * 0.4 / 1.1, 1e-8);

  // separated spheres inside the bounding test are not touching
  b.centre = {0.1 + 1.2, 0.2, 0.3};
  EXPECT_FALSE(det.detect(a, b).touching);
}

// R* for two ellipsoids from the measured gap between the surfaces near the contact.
TEST(ContactDetection, ContactRadiusMatchesSurfaceGap)
{
  const V ka{0.2, 0.9, 0.4}, kb{0.8, -0.3, 0.5};
  RefEllipsoid A = make_ref({0, 0, 0}, 0.5, 0.5, 1.2, ka, 0.7);
  RefEllipsoid B = make_ref({0, 0, 0}, 0.9, 0.9, 0.35, kb, 1.9);
  const V u = unit(V{1.0, 0.3, -0.2});
  const double reach = A.support(u) + B.support(-1.0 * u);
  B.c = (0.9 * reach) * u;
  ct::EllipsoidContactDetector det;
  const ct::ContactGeometry g = det.detect(pose_of(A, ka, 0.7), pose_of(B, kb, 1.9));
  ASSERT_GT(brute_force_depth(A, B).depth, 0.0);
  ASSERT_TRUE(g.touching);
  const V n = as_v(g.normal), p = as_v(g.point);
  const V e1 = unit(cross(n, V{0.3, 1.0, 0.1})), e2 = cross(n, e1);
  // gap(xi) between the surfaces along n through p + xi; its Hessian is K_A + K_B
  auto gap = [&](double s1, double s2) {
    const V q = p + s1 * e1 + s2 * e2;
    // A's surface point in +n from q (exit of A), B's surface in -n from q (exit of B)
    const double ta = A.ray_exit(q - 10.0 * n, n) - 10.0;
    const double tb = B.ray_exit(q + 10.0 * n, -1.0 * n) - 10.0;
    return -(ta + tb);  // negative overlap: separation along n of the two surfaces
  };
  const double h = 1e-3 * 0.35;
  const double g0 = gap(0, 0);
  const double k11 = (gap(h, 0) - 2 * g0 + gap(-h, 0)) / (h * h);
  const double k22 = (gap(0, h) - 2 * g0 + gap(0, -h)) / (h * h);
  const double k12 = (gap(h, h) - gap(h, -h) - gap(-h, h) + gap(-h, -h)) / (4 * h * h);
  const double rstar_ref = 1.0 / std::sqrt(k11 * k22 - k12 * k12);
  EXPECT_NEAR(g.contact_radius, rstar_ref, 1e-4 * rstar_ref);
}

// Ellipsoid on a plane: depth from the support function, R* from Gauss' curvature.
TEST(ContactDetection, EllipsoidOnPlaneMatchesGaussCurvature)
{
  const V k{0.4, -0.7, 0.2};
  RefEllipsoid A = make_ref({0.3, 0.1, 0.2}, 0.3, 0.6, 1.1, k, 1.3);
  const V up{0, 0, 1};
  ct::EllipsoidContactDetector det;
  ct::EllipsoidPose pa = pose_of(A, k, 1.3);
  const ct::ContactGeometry g = det.detect_plane(pa, {0, 0, 0}, {0, 0, 1});
  const V low = A.support_point(-1.0 * up);
  ASSERT_TRUE(low.z < 0.0);
  ASSERT_TRUE(g.touching);
  EXPECT_NEAR(g.overlap, -low.z, 1e-13);
  EXPECT_NEAR(len(as_v(g.surface_a) - low), 0.0, 1e-13);
  EXPECT_NEAR(g.surface_b[2], 0.0, 1e-14);
  const V b = A.to_body(low - A.c);
  const double s = b.x * b.x / std::pow(A.a[0], 4) + b.y * b.y / std::pow(A.a[1], 4) +
                   b.z * b.z / std::pow(A.a[2], 4);
  const double gauss = 1.0 / (std::pow(A.a[0] * A.a[1] * A.a[2], 2) * s * s);
  EXPECT_NEAR(g.contact_radius, 1.0 / std::sqrt(gauss), 1e-10);
  // above the plane: no contact
  pa.centre[2] = 1.2;
  EXPECT_FALSE(det.detect_plane(pa, {0, 0, 0}, {0, 0, 1}).touching);
}
