// Unit tests of the fast paths of core/contact against the general code they shortcut:
//  * the sphere-sphere path of pair fluidbed/hertz/ellipsoid (closed-form geometry sphere_contact
//    + the inline force kernel with per-type-pair constants) against the general search (Newton
//    on the support-function overlap, closed forms switched off) + HertzMindlinModel::evaluate
//    with the coefficients, for random sphere pairs, kinematics and tangential histories, both
//    tangential laws and both lever conventions: forces, torques and the advanced history to
//    round-off (2e-12, plus the round-off of the radii relative to the overlap: the two paths
//    compute delta_n with different formulas);
//  * the fused sphere-pair kernel (evaluate_sphere_pair: geometry and model in one) against the
//    closed-form geometry + the general kernel it replaces, to round-off;
//  * the precomputed constants and the shared square roots of the kernel against a reference
//    written here from the per-contact sub-models (hertz_normal_force, langston_*, ...);
//  * the cheap classifications certainly_apart / certainly_touching against the full detector
//    for random spheroid pairs (never a wrong verdict), and the motion bound of the conservative
//    advancement of pairs apart against the exact overlap after random rigid motions.
#include "contact/ellipsoid_contact.h"
#include "contact/general_pair_avx2.h"
#include "contact/hertz_mindlin.h"
#include "contact_formula_reference.h"
#include "contact/sphere_pair.h"
#include "contact/sphere_pair_avx2.h"
#include "contact/sphere_pair_sse2.h"

#include <gtest/gtest.h>

#include "random_geometry.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace ct = fluidbed::contact;
namespace ref = fluidbed_test::contact_ref;
using fluidbed_test::random_quat;
using fluidbed_test::random_unit;

namespace {

constexpr double kPi = 3.14159265358979323846;

double norm3(const ct::Vec3 &v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// largest |a - b| over the components, relative to the largest |b| (or an absolute floor)
double rel_diff(const ct::Vec3 &a, const ct::Vec3 &b, double floor) {
  double d = 0.0, s = floor;
  for (int k = 0; k < 3; ++k) {
    d = std::max(d, std::fabs(a[k] - b[k]));
    s = std::max(s, std::fabs(b[k]));
  }
  return d / s;
}

struct Case {
  ct::Vec3 ca, cb;
  double ra, rb;
  ct::ContactKinematics kin;
  double history[3];
  ct::InteractionCoefficients coeff;
};

Case random_sphere_case(std::mt19937 &rng) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  Case c;
  c.ra = 0.3e-3 + 0.7e-3 * uni(rng);
  c.rb = 0.3e-3 + 0.7e-3 * uni(rng);
  const ct::Vec3 u = random_unit(rng);
  const double overlap = (1e-4 + 0.05 * uni(rng)) * std::min(c.ra, c.rb);
  const double dist = c.ra + c.rb - overlap;
  c.ca = {1e-2 * uni(rng), 1e-2 * uni(rng), 1e-2 * uni(rng)};
  c.cb = {c.ca[0] + dist * u[0], c.ca[1] + dist * u[1], c.ca[2] + dist * u[2]};
  c.kin.x_i = c.ca;
  c.kin.x_j = c.cb;
  for (int k = 0; k < 3; ++k) {
    c.kin.v_i[k] = 0.1 * (uni(rng) - 0.5);
    c.kin.v_j[k] = 0.1 * (uni(rng) - 0.5);
    c.kin.omega_i[k] = 200.0 * (uni(rng) - 0.5);
    c.kin.omega_j[k] = 200.0 * (uni(rng) - 0.5);
  }
  c.kin.meff = 1e-6 * (0.2 + uni(rng));
  // a tangential history from small (sticking) to beyond delta_t,max (sliding)
  const double mag = overlap * 0.3 * std::pow(10.0, -3.0 + 3.5 * uni(rng));
  const ct::Vec3 t = random_unit(rng);
  for (int k = 0; k < 3; ++k) c.history[k] = mag * t[k];
  c.coeff.youngs_modulus = 1e6 * (1.0 + 50.0 * uni(rng));
  c.coeff.poisson_ratio = 0.45 * uni(rng);
  c.coeff.friction = uni(rng) < 0.1 ? 0.0 : 0.6 * uni(rng);
  c.coeff.normal_damping = uni(rng);
  c.coeff.tangential_damping = uni(rng);
  c.coeff.rolling_friction = uni(rng) < 0.3 ? 0.0 : 1e-4 * uni(rng);
  return c;
}

ct::EllipsoidPose sphere_pose(const ct::Vec3 &c, double r) {
  ct::EllipsoidPose p;
  p.centre = c;
  p.semi = {r, r, r};
  return p;
}

// forces relative to |F|, torques relative to the lever scale |F| r_max (a frictionless sphere
// contact has a torque that is round-off of that scale), history relative to its length
void expect_same_forces(const ct::ContactForces &fast, const double *h_fast,
                        const ct::ContactForces &general, const double *h_general, double r_max,
                        double tol, int trial) {
  const double fscale = norm3(general.force_i) + 1e-300;
  EXPECT_LE(rel_diff(fast.force_i, general.force_i, fscale), tol) << "trial " << trial;
  const double tscale = fscale * r_max;
  EXPECT_LE(rel_diff(fast.torque_i, general.torque_i, tscale), tol) << "trial " << trial;
  EXPECT_LE(rel_diff(fast.torque_j, general.torque_j, tscale), tol) << "trial " << trial;
  EXPECT_NEAR(fast.normal_elastic, general.normal_elastic, tol * std::fabs(general.normal_elastic))
      << "trial " << trial;
  EXPECT_EQ(fast.sliding, general.sliding) << "trial " << trial;
  const ct::Vec3 hf{h_fast[0], h_fast[1], h_fast[2]}, hg{h_general[0], h_general[1], h_general[2]};
  EXPECT_LE(rel_diff(hf, hg, norm3(hg) + 1e-300), tol) << "trial " << trial;
}

// both tangential laws, both lever conventions and both damping prefactors in turn
ct::ModelOptions options_of_trial(int trial) {
  ct::ModelOptions options;
  options.tangential = trial % 2 ? ct::TangentialModel::Mindlin : ct::TangentialModel::Langston;
  options.lever = (trial / 2) % 2 ? ct::LeverConvention::LammpsGranular : ct::LeverConvention::ContactPoint;
  options.normal_damping_prefactor = (trial / 4) % 2 ? 6.0 : 8.0;
  return options;
}

}  // namespace

// The sphere path of the pair style against the general detector (Newton search on spheres) and
// the general model entry point, warm-started at the centre line as the pair's history would be.
TEST(ContactFastPaths, SpherePathMatchesGeneralSearchAndModel) {
  std::mt19937 rng(20261213);
  ct::DetectionSettings general_settings;
  general_settings.sphere_closed_form = false;
  ct::EllipsoidContactDetector general(general_settings);
  int sliding = 0, sticking = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Case c = random_sphere_case(rng);
    const ct::ModelOptions options = options_of_trial(trial);
    const bool update = (trial / 8) % 4 != 0;
    const ct::HertzMindlinModel model(options);

    // fast path (as compute_pairs for two spheres)
    ct::ContactGeometry gf;
    ASSERT_TRUE(ct::sphere_contact(c.ca, c.ra, c.cb, c.rb, gf)) << "trial " << trial;
    double hf[3] = {c.history[0], c.history[1], c.history[2]};
    const ct::ContactForces ff =
        ct::evaluate_contact(gf, c.kin, ct::model_constants(c.coeff), options, 2e-6, hf, update);

    // general path: support-function search from the centre line (computed independently)
    const ct::Vec3 d{c.cb[0] - c.ca[0], c.cb[1] - c.ca[1], c.cb[2] - c.ca[2]};
    const double dist = norm3(d);
    const ct::Vec3 warm{d[0] / dist, d[1] / dist, d[2] / dist};
    const ct::ContactGeometry gg = general.detect(sphere_pose(c.ca, c.ra), sphere_pose(c.cb, c.rb), &warm);
    ASSERT_TRUE(gg.touching) << "trial " << trial;
    // delta = r_a + r_b - |d| (closed form) and h_A(n) + h_B(-n) - n.d (search) agree to the
    // round-off of the radii; the forces (~ delta^3/2) to that relative to delta
    const double round_off = 1e-15 * (c.ra + c.rb);
    const double tol = 2e-12 + 2.0 * round_off / gg.overlap;
    EXPECT_NEAR(gf.overlap, gg.overlap, round_off) << "trial " << trial;
    EXPECT_NEAR(gf.contact_radius, gg.contact_radius, 1e-12 * gg.contact_radius) << "trial " << trial;
    EXPECT_LE(rel_diff(gf.normal, gg.normal, 1.0), 1e-13) << "trial " << trial;
    EXPECT_LE(rel_diff(gf.point, gg.point, 1e-3), 1e-12) << "trial " << trial;
    double hg[3] = {c.history[0], c.history[1], c.history[2]};
    const ct::ContactForces fg = model.evaluate(gg, c.kin, c.coeff, 2e-6, hg, update);
    expect_same_forces(ff, hf, fg, hg, std::max(c.ra, c.rb), tol, trial);
    (fg.sliding ? sliding : sticking)++;
  }
  EXPECT_GT(sliding, 400);
  EXPECT_GT(sticking, 400);
  EXPECT_EQ(general.counters().failures, 0);
}

// The fused sphere-pair kernel of the pair loop against sphere_contact + evaluate_contact (the
// path compared with the general search above), for both laws, both lever conventions, both
// damping prefactors, with and without history update; spheres apart give no contact.
TEST(ContactFastPaths, FusedSphereKernelMatchesGeometryPlusModel) {
  std::mt19937 rng(4711);
  int sliding = 0, sticking = 0, rolling = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Case c = random_sphere_case(rng);
    const ct::ModelOptions options = options_of_trial(trial);
    const bool update = (trial / 8) % 4 != 0;
    const ct::ModelConstants mc = ct::model_constants(c.coeff);

    ct::ContactGeometry g;
    ASSERT_TRUE(ct::sphere_contact(c.ca, c.ra, c.cb, c.rb, g));
    double hg[3] = {c.history[0], c.history[1], c.history[2]};
    const ct::ContactForces ref = ct::evaluate_contact(g, c.kin, mc, options, 2e-6, hg, update);

    const ct::Vec3 d{c.cb[0] - c.ca[0], c.cb[1] - c.ca[1], c.cb[2] - c.ca[2]};
    double hf[3] = {c.history[0], c.history[1], c.history[2]};
    ct::SpherePairForces sf;
    ASSERT_TRUE(ct::evaluate_sphere_pair(d, d[0] * d[0] + d[1] * d[1] + d[2] * d[2], c.ra, c.rb,
                                         c.kin.v_i.data(), c.kin.v_j.data(), c.kin.omega_i.data(),
                                         c.kin.omega_j.data(), c.kin.meff, mc, options, 2e-6, hf,
                                         update, sf));
    ct::ContactForces fused;
    fused.force_i = sf.force_i;
    fused.torque_i = sf.torque_i;
    fused.torque_j = sf.torque_j;
    fused.normal_elastic = sf.normal_elastic;
    fused.sliding = sf.sliding;
    expect_same_forces(fused, hf, ref, hg, std::max(c.ra, c.rb), 1e-12, trial);
    (ref.sliding ? sliding : sticking)++;
    if (c.coeff.rolling_friction > 0.0) ++rolling;

    // the same spheres moved apart: no contact
    const double far = (c.ra + c.rb) / std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * 1.001;
    const ct::Vec3 d_apart{far * d[0], far * d[1], far * d[2]};
    EXPECT_FALSE(ct::evaluate_sphere_pair(
        d_apart, d_apart[0] * d_apart[0] + d_apart[1] * d_apart[1] + d_apart[2] * d_apart[2], c.ra,
        c.rb, c.kin.v_i.data(), c.kin.v_j.data(), c.kin.omega_i.data(), c.kin.omega_j.data(),
        c.kin.meff, mc, options, 2e-6, hf, update, sf));
  }
  EXPECT_GT(sliding, 400);
  EXPECT_GT(sticking, 400);
  EXPECT_GT(rolling, 1000);
}

// The SIMD kernels (SSE2: two contacts, AVX2: four; the one body of sphere_pair_simd_body.h)
// against the scalar kernel lane by lane: the same bits for forces, torques and the advanced
// history (== treats +0 and -0 alike), for sticking and sliding contacts, with and without rolling
// friction, different type pairs in the lanes; batches they do not cover are refused.
template <int W, class Kernel> void check_lanes_against_scalar(Kernel kernel, unsigned seed, int trials) {
  std::mt19937 rng(seed);
  ct::ModelOptions options;  // langston, contact-point levers
  int sliding = 0, sticking = 0, refused = 0, batches = 0;
  for (int trial = 0; trial < trials; ++trial) {
    options.normal_damping_prefactor = trial % 2 ? 6.0 : 8.0;
    Case c[W];
    for (int l = 0; l < W; ++l) c[l] = random_sphere_case(rng);
    ct::ModelConstants mc[W];
    ct::SpherePairLanes<W> b;
    double hb[W][3], hs[W][3];
    bool friction = true;
    for (int l = 0; l < W; ++l) {
      mc[l] = ct::model_constants(c[l].coeff);
      friction = friction && c[l].coeff.friction > 0.0;
      const ct::Vec3 d{c[l].cb[0] - c[l].ca[0], c[l].cb[1] - c[l].ca[1], c[l].cb[2] - c[l].ca[2]};
      b.dx[l] = d[0], b.dy[l] = d[1], b.dz[l] = d[2];
      b.rsq[l] = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      b.ri[l] = c[l].ra, b.rj[l] = c[l].rb;
      b.vix[l] = c[l].kin.v_i[0], b.viy[l] = c[l].kin.v_i[1], b.viz[l] = c[l].kin.v_i[2];
      b.vjx[l] = c[l].kin.v_j[0], b.vjy[l] = c[l].kin.v_j[1], b.vjz[l] = c[l].kin.v_j[2];
      b.wix[l] = c[l].kin.omega_i[0], b.wiy[l] = c[l].kin.omega_i[1], b.wiz[l] = c[l].kin.omega_i[2];
      b.wjx[l] = c[l].kin.omega_j[0], b.wjy[l] = c[l].kin.omega_j[1], b.wjz[l] = c[l].kin.omega_j[2];
      b.meff[l] = c[l].kin.meff;
      for (int k = 0; k < 3; ++k) hb[l][k] = hs[l][k] = c[l].history[k];
      b.h[l] = hb[l];
      b.mc[l] = &mc[l];
    }
    if (!ct::lanes_usable(b)) {  // a lane without friction
      EXPECT_FALSE(friction) << "trial " << trial;
      ++refused;
      continue;
    }
    ++batches;
    ct::SpherePairForces vec[W];
    kernel(b, options, 2e-6, vec);
    for (int l = 0; l < W; ++l) {
      const ct::Vec3 d{b.dx[l], b.dy[l], b.dz[l]};
      ct::SpherePairForces sc;
      ASSERT_TRUE(ct::evaluate_sphere_pair(d, b.rsq[l], b.ri[l], b.rj[l], c[l].kin.v_i.data(),
                                           c[l].kin.v_j.data(), c[l].kin.omega_i.data(),
                                           c[l].kin.omega_j.data(), b.meff[l], mc[l], options,
                                           2e-6, hs[l], true, sc));
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(vec[l].force_i[k], sc.force_i[k]) << "trial " << trial << " lane " << l;
        EXPECT_EQ(vec[l].torque_i[k], sc.torque_i[k]) << "trial " << trial << " lane " << l;
        EXPECT_EQ(vec[l].torque_j[k], sc.torque_j[k]) << "trial " << trial << " lane " << l;
        EXPECT_EQ(hb[l][k], hs[l][k]) << "trial " << trial << " lane " << l;
      }
      EXPECT_EQ(vec[l].normal_elastic, sc.normal_elastic);
      EXPECT_EQ(vec[l].sliding, sc.sliding) << "trial " << trial << " lane " << l;
      (sc.sliding ? sliding : sticking)++;
    }
  }
  EXPECT_GT(batches, trials / 2);
  EXPECT_GT(refused, trials / 40);
  EXPECT_GT(sliding, trials / 10);
  EXPECT_GT(sticking, trials / 10);
}

#ifdef FLUIDBED_SPHERE_PAIR_SSE2
TEST(ContactFastPaths, SSE2KernelGivesTheBitsOfTheScalarKernel) {
  check_lanes_against_scalar<2>(
      [](const ct::SpherePairBatch &b, const ct::ModelOptions &o, double dt, ct::SpherePairForces *out) {
        ct::evaluate_sphere_pairs_sse2(b, o, dt, out);
      },
      31337, 4000);
}
#endif

// The AVX2 general-contact kernel (general_pair_simd_body.h, the spheroid contacts of the pair style)
// against evaluate_contact<LangstonTangential> lane by lane: random spheroid pairs (AR 0.25-4) pushed
// into overlap and detected, random kinematics, histories from sticking to sliding, rolling friction
// on and off, different type pairs in the lanes; the same bits for forces, torques, F_cn, the sliding
// flag and the advanced history (== treats +0 and -0 alike). The kernel is only used on lanes that
// general_lane_usable accepts and with the options general_lanes_options accepts (checked too).
TEST(ContactFastPaths, AVX2GeneralKernelGivesTheBitsOfTheScalarKernel) {
  EXPECT_TRUE(ct::general_lanes_options(ct::ModelOptions(), true));
  EXPECT_FALSE(ct::general_lanes_options(ct::ModelOptions(), false));
  ct::ModelOptions other;
  other.tangential = ct::TangentialModel::Mindlin;
  EXPECT_FALSE(ct::general_lanes_options(other, true));
  other = ct::ModelOptions();
  other.lever = ct::LeverConvention::LammpsGranular;
  EXPECT_FALSE(ct::general_lanes_options(other, true));
  if (!ct::general_pairs_avx2_supported()) GTEST_SKIP() << "no AVX2 kernel in this build or CPU";

  std::mt19937 rng(9001);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  ct::EllipsoidContactDetector detector;
  ct::ModelOptions options;
  int lanes_run = 0, sliding = 0, sticking = 0, rolling = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    options.normal_damping_prefactor = trial % 2 ? 6.0 : 8.0;
    ct::GeneralPairBatch4 b;
    ct::ContactGeometry g[4];
    ct::ContactKinematics k[4];
    ct::ModelConstants mc[4];
    double h[4][3];
    for (int l = 0; l < 4; ++l) {
      // a touching spheroid pair: B moved towards A along a random direction until the detector finds
      // an overlap of up to ~5 % of the smaller semi-axis
      ct::EllipsoidPose a, bb;
      const double ar_a = 0.25 + 3.75 * uni(rng), ar_b = 0.25 + 3.75 * uni(rng);
      const double ra = 0.5e-3 + 0.5e-3 * uni(rng), rb = 0.5e-3 + 0.5e-3 * uni(rng);
      a.semi = {ra, ra, ra * ar_a};
      bb.semi = {rb, rb, rb * ar_b};
      a.quat = random_quat(rng);
      bb.quat = random_quat(rng);
      a.centre = {1e-2 * uni(rng), 1e-2 * uni(rng), 1e-2 * uni(rng)};
      const ct::Vec3 u = random_unit(rng);
      const double reach = std::max({ra, ra * ar_a}) + std::max({rb, rb * ar_b});
      double dist = reach;
      ct::ContactGeometry geo;
      for (int it = 0; it < 400 && !(geo.touching && geo.overlap > 1e-3 * std::min(ra, rb)); ++it) {
        dist *= 0.995;
        for (int q = 0; q < 3; ++q) bb.centre[q] = a.centre[q] + dist * u[q];
        geo = detector.detect(a, bb);
      }
      ASSERT_TRUE(geo.touching) << "trial " << trial;
      g[l] = geo;
      k[l].x_i = a.centre;
      k[l].x_j = bb.centre;
      for (int q = 0; q < 3; ++q) {
        k[l].v_i[q] = 0.1 * (uni(rng) - 0.5);
        k[l].v_j[q] = 0.1 * (uni(rng) - 0.5);
        k[l].omega_i[q] = 200.0 * (uni(rng) - 0.5);
        k[l].omega_j[q] = 200.0 * (uni(rng) - 0.5);
      }
      k[l].meff = 1e-6 * (0.2 + uni(rng));
      const double mag = geo.overlap * 0.3 * std::pow(10.0, -3.0 + 3.5 * uni(rng));
      const ct::Vec3 t = random_unit(rng);
      for (int q = 0; q < 3; ++q) h[l][q] = mag * t[q];
      ct::InteractionCoefficients c;
      c.youngs_modulus = 1e6 * (1.0 + 50.0 * uni(rng));
      c.poisson_ratio = 0.45 * uni(rng);
      c.friction = 0.05 + 0.55 * uni(rng);
      c.normal_damping = uni(rng);
      c.tangential_damping = uni(rng);
      c.rolling_friction = uni(rng) < 0.3 ? 0.0 : 1e-4 * uni(rng);
      rolling += c.rolling_friction > 0.0;
      mc[l] = ct::model_constants(c);
      ASSERT_TRUE(ct::general_lane_usable(g[l], mc[l]));
      b.set(l, g[l], k[l], h[l], &mc[l]);
    }
    ct::GeneralPairForces vec[4];
    ct::evaluate_general_pairs_avx2(b, options, 2e-6, vec);
    for (int l = 0; l < 4; ++l) {
      double hs[3] = {h[l][0], h[l][1], h[l][2]};
      const ct::ContactForces sc =
          ct::evaluate_contact<ct::LangstonTangential>(g[l], k[l], mc[l], options, 2e-6, hs, true);
      for (int q = 0; q < 3; ++q) {
        EXPECT_EQ(vec[l].force_i[q], sc.force_i[q]) << "trial " << trial << " lane " << l;
        EXPECT_EQ(vec[l].torque_i[q], sc.torque_i[q]) << "trial " << trial << " lane " << l;
        EXPECT_EQ(vec[l].torque_j[q], sc.torque_j[q]) << "trial " << trial << " lane " << l;
        EXPECT_EQ(vec[l].history[q], hs[q]) << "trial " << trial << " lane " << l;
      }
      EXPECT_EQ(vec[l].normal_elastic, sc.normal_elastic);
      EXPECT_EQ(vec[l].sliding, sc.sliding) << "trial " << trial << " lane " << l;
      (sc.sliding ? sliding : sticking)++;
      ++lanes_run;
    }
  }
  EXPECT_EQ(lanes_run, 12000);
  EXPECT_GT(sliding, 1000);
  EXPECT_GT(sticking, 1000);
  EXPECT_GT(rolling, 6000);
}

TEST(ContactFastPaths, AVX2KernelGivesTheBitsOfTheScalarKernel) {
  if (!ct::sphere_pairs_avx2_supported()) GTEST_SKIP() << "no AVX2 kernel in this build or CPU";
  check_lanes_against_scalar<4>(
      [](const ct::SpherePairBatch4 &b, const ct::ModelOptions &o, double dt, ct::SpherePairForces *out) {
        ct::evaluate_sphere_pairs_avx2(b, o, dt, out);
      },
      4242, 4000);
}

// The rotation of the tangential history into the tangent plane (langston law: always, the length
// factor as one square root) against a reference written here: the projection h - (h.n) n
// rescaled to |h| with two square roots, for normal parts from 1e-7 to 0.9 of |h|.
TEST(ContactFastPaths, TangentPlaneRotationKeepsLengthAndDirection) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  int small = 0, large = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const ct::Vec3 n = random_unit(rng);
    ct::Vec3 t = random_unit(rng);
    const double tn = t[0] * n[0] + t[1] * n[1] + t[2] * n[2];
    for (int k = 0; k < 3; ++k) t[k] -= tn * n[k];  // tangent
    const double tl = norm3(t);
    for (int k = 0; k < 3; ++k) t[k] /= tl;
    const double frac = std::pow(10.0, -7.0 + 6.95 * uni(rng));  // normal part / |h|
    const double mag = 1e-6 * (0.1 + uni(rng));
    double h[3];
    for (int k = 0; k < 3; ++k)
      h[k] = mag * (std::sqrt(1.0 - frac * frac) * t[k] + frac * n[k]);
    const double r = frac * frac;
    (r < 1e-4 ? small : large)++;
    // reference
    const double along = h[0] * n[0] + h[1] * n[1] + h[2] * n[2];
    const double before = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    ct::Vec3 ref{h[0] - along * n[0], h[1] - along * n[1], h[2] - along * n[2]};
    const double after = norm3(ref);
    for (int k = 0; k < 3; ++k) ref[k] *= before / after;
    ct::detail::rotate_into_tangent_plane(h, n);
    const ct::Vec3 got{h[0], h[1], h[2]};
    EXPECT_LE(rel_diff(got, ref, 0.0), 1e-15) << "trial " << trial << " r " << r;
    EXPECT_NEAR(norm3(got), before, 1e-15 * before) << "trial " << trial;
  }
  EXPECT_GT(small, 5000);
  EXPECT_GT(large, 5000);
  // zero history stays zero
  double zero[3] = {0.0, 0.0, 0.0};
  ct::detail::rotate_into_tangent_plane(zero, ct::Vec3{0.0, 0.0, 1.0});
  EXPECT_EQ(zero[0] + zero[1] + zero[2], 0.0);
}

// The same with the general search started off the centre line (1e-4 rad): the Newton search
// itself converges to the closed form (within its gradient tolerance, 1e-10 of the radius).
TEST(ContactFastPaths, SpherePathMatchesNewtonFromPerturbedStart) {
  std::mt19937 rng(77);
  ct::DetectionSettings general_settings;
  general_settings.sphere_closed_form = false;
  ct::EllipsoidContactDetector general(general_settings);
  for (int trial = 0; trial < 1000; ++trial) {
    const Case c = random_sphere_case(rng);
    ct::ContactGeometry gf;
    ASSERT_TRUE(ct::sphere_contact(c.ca, c.ra, c.cb, c.rb, gf));
    const ct::Vec3 t = random_unit(rng);
    ct::Vec3 warm{gf.normal[0] + 1e-4 * t[0], gf.normal[1] + 1e-4 * t[1], gf.normal[2] + 1e-4 * t[2]};
    const ct::ContactGeometry gg = general.detect(sphere_pose(c.ca, c.ra), sphere_pose(c.cb, c.rb), &warm);
    ASSERT_TRUE(gg.touching) << "trial " << trial;
    EXPECT_LE(rel_diff(gf.normal, gg.normal, 1.0), 1e-9) << "trial " << trial;
    EXPECT_NEAR(gf.overlap, gg.overlap, 1e-15 * (c.ra + c.rb)) << "trial " << trial;
    EXPECT_NEAR(gf.contact_radius, gg.contact_radius, 1e-9 * gg.contact_radius) << "trial " << trial;
    ct::ModelOptions options;
    const ct::HertzMindlinModel model(options);
    double hf[3] = {c.history[0], c.history[1], c.history[2]};
    double hg[3] = {c.history[0], c.history[1], c.history[2]};
    const ct::ContactForces ff =
        ct::evaluate_contact(gf, c.kin, ct::model_constants(c.coeff), options, 2e-6, hf, true);
    const ct::ContactForces fg = model.evaluate(gg, c.kin, c.coeff, 2e-6, hg, true);
    expect_same_forces(ff, hf, fg, hg, std::max(c.ra, c.rb), 1e-7, trial);
  }
}

// The kernel (precomputed constants, shared square roots) against the per-contact sub-models of
// thesis Table 4-1 assembled here: Langston tangential law, contact-point levers.
TEST(ContactFastPaths, KernelMatchesSubModels) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    Case c = random_sphere_case(rng);
    if (c.coeff.friction == 0.0) c.coeff.friction = 0.3;
    ct::ContactGeometry g;
    ASSERT_TRUE(ct::sphere_contact(c.ca, c.ra, c.cb, c.rb, g));
    const ct::ModelOptions options;  // Langston, contact point, P = 8
    double h[3] = {c.history[0], c.history[1], c.history[2]};
    const ct::ContactForces f =
        ct::evaluate_contact(g, c.kin, ct::model_constants(c.coeff), options, 0.0, h, false);

    // reference from the sub-models (history not advanced: dt = 0, no update)
    auto sub = [](const ct::Vec3 &a, const ct::Vec3 &b) { return ct::Vec3{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
    auto cross = [](const ct::Vec3 &a, const ct::Vec3 &b) {
      return ct::Vec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    };
    auto dot = [](const ct::Vec3 &a, const ct::Vec3 &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    const ct::Vec3 li = sub(g.point, c.kin.x_i), lj = sub(g.point, c.kin.x_j);
    const ct::Vec3 wi = cross(c.kin.omega_i, li), wj = cross(c.kin.omega_j, lj);
    ct::Vec3 u;
    for (int k = 0; k < 3; ++k) u[k] = c.kin.v_i[k] + wi[k] - c.kin.v_j[k] - wj[k];
    const double un = dot(u, g.normal);
    ct::Vec3 ut;
    for (int k = 0; k < 3; ++k) ut[k] = u[k] - un * g.normal[k];
    const double estar = ct::effective_modulus(c.coeff.youngs_modulus, c.coeff.poisson_ratio);
    const double fcn = ref::hertz_normal_force(estar, g.contact_radius, g.overlap);
    const double eta_n = ref::normal_damping_coefficient(c.coeff.normal_damping, 8.0, c.kin.meff,
                                                        estar, g.contact_radius, g.overlap);
    const double dtmax = ref::langston_max_tangential_displacement(c.coeff.friction,
                                                                  c.coeff.poisson_ratio, g.overlap);
    const double hm = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
    ct::Vec3 ft;
    if (hm >= dtmax) {
      for (int k = 0; k < 3; ++k) ft[k] = -c.coeff.friction * fcn * h[k] / hm;
    } else {
      const double fet = ref::langston_tangential_elastic_force(c.coeff.friction, fcn, hm, dtmax);
      const double eta_t = ref::langston_tangential_damping_coefficient(
          c.coeff.tangential_damping, c.coeff.friction, c.kin.meff, fcn, hm, dtmax);
      for (int k = 0; k < 3; ++k) ft[k] = -fet * h[k] / hm - eta_t * ut[k];
    }
    ct::Vec3 force;
    for (int k = 0; k < 3; ++k) force[k] = -(fcn + eta_n * un) * g.normal[k] + ft[k];
    const ct::Vec3 roll = ref::rolling_friction_torque(c.coeff.rolling_friction, fcn,
                                                      sub(c.kin.omega_i, c.kin.omega_j));
    const ct::Vec3 ti0 = cross(li, force);
    const ct::Vec3 tj0 = cross(lj, ct::Vec3{-force[0], -force[1], -force[2]});
    ct::Vec3 ti, tj;
    for (int k = 0; k < 3; ++k) {
      ti[k] = ti0[k] + roll[k];
      tj[k] = tj0[k] - roll[k];
    }
    EXPECT_LE(rel_diff(f.force_i, force, norm3(force)), 1e-13) << "trial " << trial;
    const double tscale = norm3(force) * std::max(c.ra, c.rb);
    EXPECT_LE(rel_diff(f.torque_i, ti, tscale), 1e-12) << "trial " << trial;
    EXPECT_LE(rel_diff(f.torque_j, tj, tscale), 1e-12) << "trial " << trial;
    EXPECT_EQ(f.normal_elastic, fcn) << "trial " << trial;
  }
}

// No wrong verdict of the cheap tests before the search: certainly_apart => the detector finds no
// contact, certainly_touching => it finds one; random spheroid pairs (AR 0.3 - 3, random
// orientations) from deep overlap to clear separation.
TEST(ContactFastPaths, RejectionTestsAgreeWithDetector) {
  std::mt19937 rng(31415);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  ct::EllipsoidContactDetector detector;
  int apart = 0, touching = 0, undecided = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    ct::EllipsoidPose a, b;
    const double ara = 0.3 + 2.7 * uni(rng), arb = 0.3 + 2.7 * uni(rng);
    a.semi = {1.0, 1.0, ara};
    b.semi = {0.7, 0.7, 0.7 * arb};
    if (trial % 5 == 0) b.semi = {0.8, 0.8, 0.8};  // sphere partners too
    a.quat = random_quat(rng);
    b.quat = random_quat(rng);
    const double reach = ct::bounding_radius(a) + ct::bounding_radius(b);
    const ct::Vec3 u = random_unit(rng);
    const double dist = reach * (0.2 + 0.9 * uni(rng));
    a.centre = {0.1, -0.2, 0.3};
    b.centre = {a.centre[0] + dist * u[0], a.centre[1] + dist * u[1], a.centre[2] + dist * u[2]};
    const ct::PreparedEllipsoid pa = ct::prepare(a), pb = ct::prepare(b);
    const ct::ContactGeometry g = detector.detect(pa, pb);  // no warm start: multi-start search
    const bool is_apart = ct::certainly_apart(pa, pb), is_touching = ct::certainly_touching(pa, pb);
    EXPECT_FALSE(is_apart && is_touching) << "trial " << trial;
    if (is_apart) {
      EXPECT_FALSE(g.touching) << "trial " << trial << " certainly apart but touching, depth " << g.overlap;
      ++apart;
    } else if (is_touching) {
      EXPECT_TRUE(g.touching) << "trial " << trial << " certainly touching but apart";
      ++touching;
    } else {
      ++undecided;
    }
  }
  EXPECT_GT(apart, 1000);
  EXPECT_GT(touching, 1000);
  EXPECT_GT(undecided, 1000);
  EXPECT_EQ(detector.counters().failures, 0);
}

// The motion bound of the conservative advancement: after random rigid motions of both bodies
// from a reference pose, the overlap along the old separating direction never exceeds
// f_ref(n) + mu_A(then) + mu_A(now) + mu_B(then) + mu_B(now) (two intermediate poses, as in the
// pair style: the margin is taken at one pose and used at a later one).
TEST(ContactFastPaths, MotionBoundHolds) {
  std::mt19937 rng(2718);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  ct::EllipsoidContactDetector detector;
  auto support_overlap = [](const ct::EllipsoidPose &a, const ct::EllipsoidPose &b, const ct::Vec3 &n) {
    const ct::PreparedEllipsoid pa = ct::prepare(a), pb = ct::prepare(b);
    const ct::Vec3 d{b.centre[0] - a.centre[0], b.centre[1] - a.centre[1], b.centre[2] - a.centre[2]};
    return ct::support_overlap(pa, pb, n, d);
  };
  auto moved = [&](const ct::EllipsoidPose &p, double step, double angle) {
    ct::EllipsoidPose m = p;
    const ct::Vec3 t = random_unit(rng), axis = random_unit(rng);
    for (int k = 0; k < 3; ++k) m.centre[k] += step * uni(rng) * t[k];
    const double th = angle * uni(rng);
    const ct::Quat r{std::cos(th / 2), std::sin(th / 2) * axis[0], std::sin(th / 2) * axis[1],
                     std::sin(th / 2) * axis[2]};
    const ct::Quat &q = p.quat;  // m.quat = r * q
    m.quat = {r[0] * q[0] - r[1] * q[1] - r[2] * q[2] - r[3] * q[3],
              r[0] * q[1] + r[1] * q[0] + r[2] * q[3] - r[3] * q[2],
              r[0] * q[2] - r[1] * q[3] + r[2] * q[0] + r[3] * q[1],
              r[0] * q[3] + r[1] * q[2] - r[2] * q[1] + r[3] * q[0]};
    return m;
  };
  auto mu = [](const ct::EllipsoidPose &now, const ct::EllipsoidPose &ref) {
    const bool sphere = now.semi[0] == now.semi[1] && now.semi[1] == now.semi[2];
    return ct::motion_bound({now.centre[0] - ref.centre[0], now.centre[1] - ref.centre[1],
                             now.centre[2] - ref.centre[2]},
                            now.quat, ref.quat, ct::bounding_radius(now), sphere);
  };
  int tested = 0, tight = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    ct::EllipsoidPose a, b;
    a.semi = {1.0, 1.0, 0.3 + 2.7 * uni(rng)};
    b.semi = trial % 4 == 0 ? ct::Vec3{0.9, 0.9, 0.9} : ct::Vec3{0.8, 0.8, 0.8 * (0.3 + 2.7 * uni(rng))};
    a.quat = random_quat(rng);
    b.quat = random_quat(rng);
    const ct::Vec3 u = random_unit(rng);
    const double dist = (ct::bounding_radius(a) + ct::bounding_radius(b)) * (0.6 + 0.4 * uni(rng));
    b.centre = {dist * u[0], dist * u[1], dist * u[2]};
    const ct::PreparedEllipsoid pa = ct::prepare(a), pb = ct::prepare(b);
    const ct::ContactGeometry g = detector.detect(pa, pb);
    if (g.touching || !(g.separation > 0.0)) continue;
    ++tested;
    // the scale of the motions: from tiny to far beyond the gap
    const double step = g.separation * std::pow(10.0, -3.0 + 4.0 * uni(rng));
    const double angle = std::min(kPi, std::pow(10.0, -6.0 + 6.0 * uni(rng)));
    const ct::EllipsoidPose a1 = moved(a, step, angle), b1 = moved(b, step, angle);  // margin taken
    const ct::EllipsoidPose a2 = moved(a1, step, angle), b2 = moved(b1, step, angle);  // used
    const double f1 = support_overlap(a1, b1, g.normal), f2 = support_overlap(a2, b2, g.normal);
    const double bound = f1 + mu(a1, a) + mu(b1, b) + mu(a2, a) + mu(b2, b);
    EXPECT_LE(f2, bound + 1e-14) << "trial " << trial;
    if (bound - f2 < 0.5 * (bound - f1)) ++tight;
  }
  EXPECT_GT(tested, 2000);
  EXPECT_GT(tight, 10);  // the bound is not vacuous
}
