// Unit tests of the four-lane warm-started detection (core/contact/ellipsoid_contact_batch.h)
// against the scalar detector it shortcuts (EllipsoidContactDetector::detect_into), on random
// spheroid and triaxial pairs pressed to overlaps of 1e-6 - 1e-2 of the radius, with warm starts
// turned from the true normal by 1e-9 - 1e-2 rad (most follow the one-step path, the largest need
// more iterations), warm starts that point the wrong way, pairs apart along their warm start and
// pairs whose bounding spheres are apart, mixed within each batch:
//  * every lane the batch reports done has the bits of the scalar geometry (all fields), and the
//    counters advance as the scalar detector's would;
//  * every lane it takes is one where the scalar search takes the one-step path (one run, one
//    evaluation, touching), and the disqualifying cases (apart, reversed warm start, far warm
//    start, two spheres) are each left to the caller's scalar fallback;
//  * the batch takes a real share of the contacts (the common settled-bed case), so that the test
//    fails if the path is never taken.
#include "contact/ellipsoid_contact.h"
#include "contact/ellipsoid_contact_batch.h"

#include <gtest/gtest.h>

#include "random_geometry.h"

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace ct = fluidbed::contact;
using fluidbed_test::random_quat;
using fluidbed_test::random_unit;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }
bool same_bits(const ct::Vec3 &a, const ct::Vec3 &b) {
  return same_bits(a[0], b[0]) && same_bits(a[1], b[1]) && same_bits(a[2], b[2]);
}

struct Case {
  ct::PreparedEllipsoid a, b;
  ct::Vec3 warm;
};

// a pair touching along a random direction (bisection on the scalar detector), pressed by a
// random overlap or pulled apart, and a warm start turned from its normal by a random angle
Case random_case(std::mt19937 &rng, ct::EllipsoidContactDetector &detector) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  ct::EllipsoidPose pa, pb;
  const int kind = static_cast<int>(4 * uni(rng));
  const double r = 0.5e-3;
  if (kind == 0) {
    pa.semi = {r, r, 2.0 * r};  // prolate AR 2
    pb.semi = {r, r, 0.5 * r};  // oblate AR 0.5
  } else if (kind == 1) {
    pa.semi = pb.semi = {r, r, 2.0 * r};
  } else if (kind == 2) {
    pa.semi = {r, 0.7 * r, 1.6 * r};  // triaxial
    pb.semi = {r, r, r};              // a sphere meeting an ellipsoid
  } else {
    pa.semi = pb.semi = {r, r, 0.5 * r};
  }
  pa.quat = random_quat(rng);
  pb.quat = random_quat(rng);
  pa.centre = {1e-2 * uni(rng), 1e-2 * uni(rng), 1e-2 * uni(rng)};
  const ct::Vec3 u = random_unit(rng);
  double lo = 0.0, hi = 6.0 * r;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    pb.centre = {pa.centre[0] + mid * u[0], pa.centre[1] + mid * u[1], pa.centre[2] + mid * u[2]};
    (detector.detect(pa, pb).touching ? lo : hi) = mid;
  }
  const double roll = uni(rng);
  double shift;
  if (roll < 0.75)
    shift = -r * std::pow(10.0, -6.0 + 4.0 * uni(rng));  // pressed
  else if (roll < 0.9)
    shift = r * std::pow(10.0, -6.0 + 4.0 * uni(rng));   // just apart
  else
    shift = 5.0 * r;                                      // bounding spheres apart
  const double dist = lo + shift;
  pb.centre = {pa.centre[0] + dist * u[0], pa.centre[1] + dist * u[1], pa.centre[2] + dist * u[2]};
  Case c;
  c.a = ct::prepare(pa);
  c.b = ct::prepare(pb);
  // the normal of the just-touching pair, turned by 1e-9 - 1e-2 rad; sometimes reversed or
  // slightly off unit length (normalised by the search)
  const ct::ContactGeometry g = detector.detect(c.a, c.b);
  ct::Vec3 n = g.touching ? g.normal : u;
  const ct::Vec3 t = random_unit(rng);
  const double angle = std::pow(10.0, -9.0 + 7.0 * uni(rng));
  for (int k = 0; k < 3; ++k) c.warm[k] = n[k] + angle * t[k];
  const double len = std::sqrt(c.warm[0] * c.warm[0] + c.warm[1] * c.warm[1] + c.warm[2] * c.warm[2]);
  const double stretch = uni(rng) < 0.2 ? 1.0 + 1e-9 : 1.0;
  for (double &w : c.warm) w *= stretch / len;
  if (uni(rng) < 0.05)
    for (double &w : c.warm) w = -w;
  return c;
}

}  // namespace

TEST(ContactBatch, LanesDoneGiveTheBitsOfTheScalarDetector) {
  if (!ct::warm_batch_supported()) GTEST_SKIP() << "no AVX2 kernel in this build or CPU";
  std::mt19937 rng(1616);
  std::uniform_int_distribution<int> lanes(1, 4);
  ct::EllipsoidContactDetector setup, scalar, batched;
  const int nbatches = 3000;
  int done_total = 0, touching_total = 0, lanes_total = 0;
  for (int bt = 0; bt < nbatches; ++bt) {
    const int count = lanes(rng);
    Case cases[4];
    ct::WarmDetectionBatch batch;
    for (int l = 0; l < count; ++l) {
      cases[l] = random_case(rng, setup);
      batch.a[l] = &cases[l].a;
      batch.b[l] = &cases[l].b;
      batch.warm[l] = cases[l].warm;
    }
    ct::ContactGeometry out[4];
    const ct::DetectionCounters before = batched.counters();
    const unsigned done = ct::detect_warm_batch(batch, count, batched.settings(), batched.counters(), out);
    ASSERT_EQ(done >> count, 0u) << "lanes beyond the count";
    for (int l = 0; l < count; ++l) {
      ++lanes_total;
      ct::DetectionCounters c0 = scalar.counters();
      ct::ContactGeometry ref;
      scalar.detect_into(cases[l].a, cases[l].b, &cases[l].warm, ref);
      const ct::DetectionCounters &c1 = scalar.counters();
      const bool one_step = ref.touching && c1.newton_runs - c0.newton_runs == 1 &&
                            c1.iterations - c0.iterations == 1;
      if (ref.touching) ++touching_total;
      if (!(done & (1u << l))) continue;  // left to the scalar search (the caller's fallback)
      ++done_total;
      ASSERT_TRUE(one_step) << "batch " << bt << " lane " << l << ": done by the batch, but the scalar search "
                            << "took " << (c1.iterations - c0.iterations) << " evaluations, touching " << ref.touching;
      const ct::ContactGeometry &g = out[l];
      EXPECT_TRUE(g.touching);
      EXPECT_TRUE(same_bits(g.overlap, ref.overlap)) << g.overlap << " vs " << ref.overlap;
      EXPECT_TRUE(same_bits(g.normal, ref.normal));
      EXPECT_TRUE(same_bits(g.point, ref.point));
      EXPECT_TRUE(same_bits(g.surface_a, ref.surface_a));
      EXPECT_TRUE(same_bits(g.surface_b, ref.surface_b));
      EXPECT_TRUE(same_bits(g.contact_radius, ref.contact_radius)) << g.contact_radius << " vs " << ref.contact_radius;
      EXPECT_TRUE(same_bits(g.separation, ref.separation));
      EXPECT_EQ(g.iterations, ref.iterations);
    }
    // counters: one call, one run, one evaluation per lane done
    const int ndone = __builtin_popcount(done);
    EXPECT_EQ(batched.counters().calls - before.calls, ndone);
    EXPECT_EQ(batched.counters().newton_runs - before.newton_runs, ndone);
    EXPECT_EQ(batched.counters().iterations - before.iterations, ndone);
    EXPECT_EQ(batched.counters().multistarts, 0);
  }
  // the warm starts within 1e-6 rad of the normal (about 40 % of the touching lanes) take the path
  EXPECT_GT(done_total, touching_total / 5) << done_total << " of " << touching_total << " touching lanes";
  RecordProperty("lanes", lanes_total);
  RecordProperty("done", done_total);
}

// the lanes not done are exactly those the scalar detector handles otherwise: a batch of four
// identical one-step contacts is done in full, and each disqualifying change leaves its lane
TEST(ContactBatch, EachDisqualifiedLaneIsLeftToTheScalarSearch) {
  if (!ct::warm_batch_supported()) GTEST_SKIP() << "no AVX2 kernel in this build or CPU";
  ct::EllipsoidContactDetector detector;
  ct::EllipsoidPose pa, pb;
  const double r = 0.5e-3;
  pa.semi = pb.semi = {r, r, 2.0 * r};
  pa.quat = {1.0, 0.0, 0.0, 0.0};
  pb.quat = {std::cos(0.3), std::sin(0.3), 0.0, 0.0};
  pa.centre = {0.0, 0.0, 0.0};
  pb.centre = {0.0, 0.0, 3.0 * r};  // overlapping tip to side
  Case base;
  base.a = ct::prepare(pa);
  base.b = ct::prepare(pb);
  const ct::ContactGeometry g = detector.detect(base.a, base.b);
  ASSERT_TRUE(g.touching);
  // the converged normal turned by 1e-8 rad: one Newton step below final_step
  base.warm = {g.normal[0] + 1e-8, g.normal[1], g.normal[2]};

  Case cases[4] = {base, base, base, base};
  // lane 1: bounding spheres apart
  cases[1].b.centre[2] = 10.0 * r;
  // lane 2: the warm start reversed (a separating direction: f < 0)
  for (double &w : cases[2].warm) w = -w;
  // lane 3: a warm start 0.1 rad off (several Newton iterations)
  cases[3].warm = {std::sin(0.1), 0.0, std::cos(0.1)};
  ct::WarmDetectionBatch batch;
  for (int l = 0; l < 4; ++l) {
    batch.a[l] = &cases[l].a;
    batch.b[l] = &cases[l].b;
    batch.warm[l] = cases[l].warm;
  }
  ct::ContactGeometry out[4];
  const unsigned done = ct::detect_warm_batch(batch, 4, detector.settings(), detector.counters(), out);
  EXPECT_EQ(done, 1u);
  // two spheres: never (the closed form is the scalar path)
  ct::EllipsoidPose s1, s2;
  s1.semi = s2.semi = {r, r, r};
  s2.centre = {0.0, 0.0, 1.9 * r};
  Case spheres;
  spheres.a = ct::prepare(s1);
  spheres.b = ct::prepare(s2);
  spheres.warm = {0.0, 0.0, 1.0};
  batch.a[0] = &spheres.a;
  batch.b[0] = &spheres.b;
  batch.warm[0] = spheres.warm;
  EXPECT_EQ(ct::detect_warm_batch(batch, 1, detector.settings(), detector.counters(), out), 0u);
  // four copies of the base pair: all done, with the scalar bits
  for (int l = 0; l < 4; ++l) {
    batch.a[l] = &base.a;
    batch.b[l] = &base.b;
    batch.warm[l] = base.warm;
  }
  ct::ContactGeometry ref;
  detector.detect_into(base.a, base.b, &base.warm, ref);
  ASSERT_EQ(ref.iterations, 1);
  EXPECT_EQ(ct::detect_warm_batch(batch, 4, detector.settings(), detector.counters(), out), 15u);
  for (int l = 0; l < 4; ++l) EXPECT_TRUE(same_bits(out[l].overlap, ref.overlap));
}
