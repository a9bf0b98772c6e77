// Unit tests of core/contact/hertz_mindlin: hand values of the thesis Table 4-1 formulas, the
// consistency of Langston's tangential law with Mindlin's initial stiffness (an independent result
// of contact mechanics), restitution from an independent RK4 integration of the normal equation of
// motion, energy conservation without damping, and the normal-force torque of a tilted ellipsoid
// against the closed-form lateral offset of its lowest point.
#include "contact/ellipsoid_contact.h"
#include "contact/hertz_mindlin.h"
#include "contact_formula_reference.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ct = fluidbed::contact;
namespace ref = fluidbed_test::contact_ref;

namespace {

ct::InteractionCoefficients glass(double c_n = 0.0, double mu_s = 0.0) {
  ct::InteractionCoefficients c;
  c.youngs_modulus = 1.0e7;
  c.poisson_ratio = 0.3;
  c.friction = mu_s;
  c.normal_damping = c_n;
  return c;
}

// Step cap of the collision loops below: the longest collision here (RK4, dt = 1e-9 s, Hertz contact
// time ~2.4e-4 s) takes ~2.4e5 steps; 40 times that means the pair never separates.
constexpr long kMaxCollisionSteps = 10000000;

// Head-on collision of two equal spheres (radius r, mass m) integrated with the full model
// (detector + HertzMindlinModel), velocity Verlet; returns the restitution coefficient.
double collide_with_model(const ct::HertzMindlinModel &model, const ct::InteractionCoefficients &c,
                          double r, double m, double v0, double dt) {
  ct::EllipsoidContactDetector det;
  ct::EllipsoidPose a, b;
  a.semi = b.semi = {r, r, r};
  double xa = -r - 1e-9, xb = r + 1e-9, va = v0 / 2, vb = -v0 / 2;
  double history[3] = {0, 0, 0};
  auto force_on_a = [&]() {
    a.centre = {xa, 0, 0};
    b.centre = {xb, 0, 0};
    const ct::ContactGeometry g = det.detect(a, b);
    if (!g.touching) return 0.0;
    ct::ContactKinematics k;
    k.x_i = a.centre;
    k.x_j = b.centre;
    k.v_i = {va, 0, 0};
    k.v_j = {vb, 0, 0};
    k.meff = m / 2;
    return model.evaluate(g, k, c, dt, history, true).force_i[0];
  };
  double f = force_on_a();
  for (long step = 0;; ++step) {
    if (step == kMaxCollisionSteps) {  // a regression that never separates fails instead of hanging
      ADD_FAILURE() << "collide_with_model: no separation after " << kMaxCollisionSteps << " steps";
      return std::nan("");
    }
    va += 0.5 * dt * f / m;
    vb -= 0.5 * dt * f / m;
    xa += dt * va;
    xb += dt * vb;
    f = force_on_a();
    va += 0.5 * dt * f / m;
    vb -= 0.5 * dt * f / m;
    if (xb - xa > 2 * r && vb - va > 0) break;
  }
  return (vb - va) / v0;
}

// The same collision as a scalar ODE for the overlap, m_eff delta'' = -F_cn - eta_n delta',
// integrated by classical RK4 written here (independent of the model code).
double collide_rk4(double estar, double rstar, double meff, double c_n, double prefactor, double v0,
                   double dt) {
  auto acc = [&](double d, double dd) {
    if (d <= 0) return 0.0;
    const double fe = 4.0 / 3.0 * estar * std::sqrt(rstar) * std::pow(d, 1.5);
    const double eta = c_n * std::sqrt(prefactor * meff * estar * std::sqrt(rstar * d));
    return (-fe - eta * dd) / meff;
  };
  double d = 0.0, dd = v0;
  for (long step = 0;; ++step) {
    if (step == kMaxCollisionSteps) {  // a regression that never separates fails instead of hanging
      ADD_FAILURE() << "collide_rk4: no separation after " << kMaxCollisionSteps << " steps";
      return std::nan("");
    }
    const double k1x = dd, k1v = acc(d, dd);
    const double k2x = dd + 0.5 * dt * k1v, k2v = acc(d + 0.5 * dt * k1x, dd + 0.5 * dt * k1v);
    const double k3x = dd + 0.5 * dt * k2v, k3v = acc(d + 0.5 * dt * k2x, dd + 0.5 * dt * k2v);
    const double k4x = dd + dt * k3v, k4v = acc(d + dt * k3x, dd + dt * k3v);
    d += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    dd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (d < 0 && dd < 0) break;
  }
  return -dd / v0;
}

}  // namespace

TEST(ContactModel, HertzAndDampingHandValues)
{
  // E* = 1e7 / (2 * 0.91) = 5494505.4945...; F = 4/3 E* sqrt(R*) delta^1.5
  const double estar = ct::effective_modulus(1.0e7, 0.3);
  EXPECT_NEAR(estar, 5494505.494505494, 1e-6);
  const double f = ref::hertz_normal_force(estar, 5e-4, 1e-5);
  EXPECT_NEAR(f, 4.0 / 3.0 * 5494505.494505494 * std::sqrt(5e-4) * std::pow(1e-5, 1.5), 1e-12);
  // eta_n = c_n sqrt(8 m E* sqrt(R* delta)), m = 2e-6, c_n = 0.3
  const double eta = ref::normal_damping_coefficient(0.3, 8.0, 2e-6, estar, 5e-4, 1e-5);
  EXPECT_NEAR(eta, 0.3 * std::sqrt(8 * 2e-6 * 5494505.494505494 * std::sqrt(5e-9)), 1e-15);
  EXPECT_NEAR(ref::normal_damping_coefficient(0.3, 6.0, 2e-6, estar, 5e-4, 1e-5) / eta,
              std::sqrt(6.0 / 8.0), 1e-14);
  // delta_t,max = mu_s (2 - nu) / (2 (1 - nu)) delta_n = 0.4 * 1.7 / 1.4 * 1e-5
  EXPECT_NEAR(ref::langston_max_tangential_displacement(0.4, 0.3, 1e-5), 0.4 * 1.7 / 1.4 * 1e-5,
              1e-20);
}

// Langston's F_ct(delta_t) starts with Mindlin's stiffness 8 G* a (a = sqrt(R* delta_n)) and reaches
// the Coulomb limit mu_s F_cn at delta_t,max: two results of contact mechanics that the thesis
// formulas must honour.
TEST(ContactModel, LangstonTangentialConsistentWithMindlin)
{
  const double e = 2.0e8, nu = 0.25, mu = 0.35, rstar = 1e-3, delta = 2e-6;
  const double estar = ct::effective_modulus(e, nu);
  const double fcn = ref::hertz_normal_force(estar, rstar, delta);
  const double dtmax = ref::langston_max_tangential_displacement(mu, nu, delta);
  const double h = 1e-6 * dtmax;
  const double slope = ref::langston_tangential_elastic_force(mu, fcn, h, dtmax) / h;
  const double kt = ref::mindlin_tangential_stiffness(ct::effective_shear_modulus(e, nu), rstar, delta);
  EXPECT_NEAR(slope / kt, 1.0, 1e-5);
  EXPECT_NEAR(ref::langston_tangential_elastic_force(mu, fcn, dtmax, dtmax), mu * fcn, 1e-15 * fcn);
  EXPECT_NEAR(ref::langston_tangential_elastic_force(mu, fcn, 3 * dtmax, dtmax), mu * fcn,
              1e-15 * fcn);
  EXPECT_NEAR(ref::langston_tangential_damping_coefficient(0.2, mu, 1e-3, fcn, 0.0, dtmax),
              0.2 * std::sqrt(6 * mu * 1e-3 * fcn / dtmax), 1e-12);
}

// Restitution: the full model (detection + forces, velocity Verlet) against RK4 of the scalar
// equation; independent of the impact velocity (the delta^(1/4) damping of Table 4-1).
TEST(ContactModel, RestitutionFollowsFromNormalDamping)
{
  const double r = 1e-3, rho = 2500.0, m = rho * 4.0 / 3.0 * M_PI * r * r * r;
  for (double prefactor : {8.0, 6.0}) {
    ct::ModelOptions opt;
    opt.normal_damping_prefactor = prefactor;
    const ct::HertzMindlinModel model(opt);
    const ct::InteractionCoefficients c = glass(0.2);
    const double estar = ct::effective_modulus(c.youngs_modulus, c.poisson_ratio);
    const double e_ref = collide_rk4(estar, r / 2, m / 2, 0.2, prefactor, 0.5, 1e-9);
    const double e1 = collide_with_model(model, c, r, m, 0.5, 2e-8);
    const double e2 = collide_with_model(model, c, r, m, 0.05, 5e-8);
    EXPECT_NEAR(e1, e_ref, 2e-4) << "P=" << prefactor;
    EXPECT_NEAR(e2, e1, 2e-4) << "P=" << prefactor;  // velocity independent
    EXPECT_LT(e1, 0.9);
    EXPECT_GT(e1, 0.3);
  }
}

TEST(ContactModel, NoDampingConservesEnergy)
{
  const double r = 1e-3, m = 2500.0 * 4.0 / 3.0 * M_PI * r * r * r;
  const ct::HertzMindlinModel model;
  const double e = collide_with_model(model, glass(0.0), r, m, 0.3, 2e-8);
  EXPECT_NEAR(e * e, 1.0, 1e-6);  // kinetic energy ratio
}

// A tilted prolate spheroid pressed on a plane: the normal force acts at the lowest point, which
// is offset laterally by (c^2 - a^2) sin t cos t / sqrt(a^2 sin^2 t + c^2 cos^2 t) from the centre,
// and so exerts a torque offset * F about the centre; none at t = 0 or 90 degrees or for a sphere.
TEST(ContactModel, TiltedEllipsoidOnPlaneFeelsNormalForceTorque)
{
  const double a = 0.5e-3, c = 1.0e-3;
  const ct::HertzMindlinModel model;
  ct::EllipsoidContactDetector det;
  for (double tilt : {0.0, 0.3, 0.7, M_PI / 2}) {
    ct::EllipsoidPose p;
    p.semi = {a, a, c};
    p.quat = {std::cos(tilt / 2), 0.0, std::sin(tilt / 2), 0.0};  // about y: axis -> (sin t, 0, cos t)
    const double reach = std::sqrt(a * a * std::sin(tilt) * std::sin(tilt) +
                                   c * c * std::cos(tilt) * std::cos(tilt));
    p.centre = {0, 0, reach - 1e-6};  // overlap 1 micron with the plane z = 0
    const ct::ContactGeometry g = det.detect_plane(p, {0, 0, 0}, {0, 0, 1});
    ASSERT_TRUE(g.touching);
    ct::ContactKinematics k;
    k.x_i = p.centre;
    k.meff = 1e-6;
    k.wall = true;
    double h[3] = {0, 0, 0};
    const ct::ContactForces f = model.evaluate(g, k, glass(), 1e-6, h, true);
    const double offset = (c * c - a * a) * std::sin(tilt) * std::cos(tilt) / reach;
    // lowest point at x = -offset; force +z there: torque_y = z x ... = (-offset) * Fz * (-1)
    EXPECT_NEAR(g.surface_a[0], -offset, 1e-15);
    EXPECT_GT(f.force_i[2], 0.0);
    EXPECT_NEAR(f.torque_i[1], offset * f.force_i[2], 1e-12 * std::fabs(f.force_i[2]) * c);
    EXPECT_NEAR(f.torque_i[0], 0.0, 1e-20);
  }
}

// Sliding: a constant tangential velocity drives delta_t to delta_t,max and the force to the
// Coulomb limit mu_s F_cn, opposing the motion; rolling friction opposes the relative rotation.
TEST(ContactModel, CoulombLimitAndRollingFriction)
{
  ct::EllipsoidContactDetector det;
  ct::EllipsoidPose a, b;
  a.semi = b.semi = {1e-3, 1e-3, 1e-3};
  a.centre = {0, 0, 0};
  b.centre = {2e-3 - 2e-6, 0, 0};
  const ct::ContactGeometry g = det.detect(a, b);
  ASSERT_TRUE(g.touching);
  ct::InteractionCoefficients c = glass(0.0, 0.4);
  c.rolling_friction = 1e-5;
  c.tangential_damping = 0.1;
  const ct::HertzMindlinModel model;
  ct::ContactKinematics k;
  k.x_i = a.centre;
  k.x_j = b.centre;
  k.v_i = {0, 1e-3, 0};
  k.omega_i = {0, 0, 2.0};
  k.meff = 1e-5;
  double h[3] = {0, 0, 0};
  ct::ContactForces f;
  int steps_sticking = 0;
  for (int s = 0; s < 2000; ++s) {
    f = model.evaluate(g, k, c, 1e-6, h, true);
    if (!f.sliding) {
      ++steps_sticking;
      EXPECT_LT(f.force_i[1], 0.0);  // against the motion
    }
  }
  // sticking lasts until delta_t = u dt n_steps reaches delta_t,max
  const double dtmax = ref::langston_max_tangential_displacement(0.4, 0.3, 2e-6);
  const double u_t = 1e-3 + 2.0 * (1e-3 - 1e-6);
  EXPECT_NEAR(steps_sticking, std::ceil(dtmax / (u_t * 1e-6)) - 1, 1.0);
  const double estar = ct::effective_modulus(c.youngs_modulus, c.poisson_ratio);
  const double fcn = ref::hertz_normal_force(estar, 0.5e-3, 2e-6);
  EXPECT_TRUE(f.sliding);
  EXPECT_NEAR(f.force_i[1], -0.4 * fcn, 1e-12 * fcn);
  // rolling friction: -mu_r F_cn along omega_i - omega_j (here +z), plus R_c x f_t
  const double lever = 1e-3 - 1e-6;
  const double tz_tangential = lever * f.force_i[1];  // (lever, 0, 0) x (0, fy, 0)
  EXPECT_NEAR(f.torque_i[2], tz_tangential - 1e-5 * fcn, 1e-12 * fcn * 1e-3);
  EXPECT_NEAR(f.torque_j[2], tz_tangential + 1e-5 * fcn, 1e-12 * fcn * 1e-3);
}

TEST(ContactModel, InvalidCoefficientsAreNamed)
{
  ct::InteractionCoefficients c = glass(0.1, 0.3);
  EXPECT_EQ(ct::invalid_coefficient(c), nullptr);
  c.youngs_modulus = -1;
  EXPECT_STREQ(ct::invalid_coefficient(c), "E");
  c = glass();
  c.poisson_ratio = 0.5;
  EXPECT_STREQ(ct::invalid_coefficient(c), "nu");
  c = glass();
  c.rolling_friction = -1e-3;
  EXPECT_STREQ(ct::invalid_coefficient(c), "mu_r");
}
