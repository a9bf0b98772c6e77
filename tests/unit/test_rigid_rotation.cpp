// Unit tests of core/models/rigid_rotation (the drift of fix fluidbed/nve/spheroid): the exact free
// rotation of a symmetric top against independent references written here -- an RK4 integration of
// dq/dt = 1/2 (0, omega) (x) q with omega = R diag(1/I) R^T L from the full rotation matrix, at 20000
// substeps per step; the closed-form rotation of a sphere; the conserved quantities of torque-free motion
// (kinetic energy, the angle between L and the symmetry axis) over many steps; the moments and axes of
// solid ellipsoids.
#include "models/rigid_rotation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace m = fluidbed::models;

namespace {

void rotmat(const double q[4], double R[3][3])
{
  double n[3];
  for (int k = 0; k < 3; k++) {
    // column k from the textbook formula, written out here independently of body_axis
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    const double cols[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)},
                               {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)},
                               {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)}};
    for (int d = 0; d < 3; d++) n[d] = cols[k][d];
    for (int d = 0; d < 3; d++) R[d][k] = n[d];
  }
}

// omega = R diag(1/I) R^T L
void omega_full(const double q[4], const double inertia[3], const double L[3], double w[3])
{
  double R[3][3], lb[3];
  rotmat(q, R);
  for (int k = 0; k < 3; k++) lb[k] = (R[0][k] * L[0] + R[1][k] * L[1] + R[2][k] * L[2]) / inertia[k];
  for (int d = 0; d < 3; d++) w[d] = R[d][0] * lb[0] + R[d][1] * lb[1] + R[d][2] * lb[2];
}

void qdot(const double q[4], const double inertia[3], const double L[3], double dq[4])
{
  double w[3];
  omega_full(q, inertia, L, w);
  // 1/2 (0, w) (x) q
  dq[0] = 0.5 * (-w[0] * q[1] - w[1] * q[2] - w[2] * q[3]);
  dq[1] = 0.5 * (w[0] * q[0] + w[1] * q[3] - w[2] * q[2]);
  dq[2] = 0.5 * (-w[0] * q[3] + w[1] * q[0] + w[2] * q[1]);
  dq[3] = 0.5 * (w[0] * q[2] - w[1] * q[1] + w[2] * q[0]);
}

void rk4(double q[4], const double inertia[3], const double L[3], double dt, int n)
{
  const double h = dt / n;
  for (int s = 0; s < n; s++) {
    double k1[4], k2[4], k3[4], k4[4], t[4];
    qdot(q, inertia, L, k1);
    for (int d = 0; d < 4; d++) t[d] = q[d] + 0.5 * h * k1[d];
    qdot(t, inertia, L, k2);
    for (int d = 0; d < 4; d++) t[d] = q[d] + 0.5 * h * k2[d];
    qdot(t, inertia, L, k3);
    for (int d = 0; d < 4; d++) t[d] = q[d] + h * k3[d];
    qdot(t, inertia, L, k4);
    for (int d = 0; d < 4; d++) q[d] += h / 6.0 * (k1[d] + 2 * k2[d] + 2 * k3[d] + k4[d]);
    const double nrm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int d = 0; d < 4; d++) q[d] /= nrm;
  }
}

// q and -q are the same rotation
double qdist(const double a[4], const double b[4])
{
  double dp = 0, dm = 0;
  for (int d = 0; d < 4; d++) {
    dp = std::fmax(dp, std::fabs(a[d] - b[d]));
    dm = std::fmax(dm, std::fabs(a[d] + b[d]));
  }
  return std::fmin(dp, dm);
}

void unit(double q[4])
{
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int d = 0; d < 4; d++) q[d] /= n;
}

}  // namespace

TEST(RigidRotation, MomentsAndAxisOfSolidEllipsoids)
{
  const double m_ = 2.5;
  const double prolate[3] = {1.0, 1.0, 3.0}, oblate_x[3] = {0.5, 2.0, 2.0}, mid[3] = {2.0, 0.7, 2.0};
  auto t = m::symmetric_top(prolate, m_);
  EXPECT_TRUE(t.axisymmetric);
  EXPECT_EQ(t.axis, 2);
  EXPECT_DOUBLE_EQ(t.i_eq, 0.2 * m_ * (1.0 + 9.0));
  EXPECT_DOUBLE_EQ(t.i_axis, 0.2 * m_ * 2.0);
  t = m::symmetric_top(oblate_x, m_);
  EXPECT_TRUE(t.axisymmetric);
  EXPECT_EQ(t.axis, 0);
  EXPECT_DOUBLE_EQ(t.i_eq, 0.2 * m_ * (4.0 + 0.25));
  EXPECT_DOUBLE_EQ(t.i_axis, 0.2 * m_ * 8.0);
  t = m::symmetric_top(mid, m_);
  EXPECT_TRUE(t.axisymmetric);
  EXPECT_EQ(t.axis, 1);
  const double tri[3] = {1.0, 2.0, 3.0};
  EXPECT_FALSE(m::symmetric_top(tri, m_).axisymmetric);
  const double sphere[3] = {1.5, 1.5, 1.5};
  t = m::symmetric_top(sphere, m_);
  EXPECT_TRUE(t.axisymmetric);
  EXPECT_DOUBLE_EQ(t.i_eq, t.i_axis);
}

TEST(RigidRotation, OmegaEqualsTheFullInertiaTensor)
{
  const double a[3] = {0.7, 0.7, 0.2};
  const auto t = m::symmetric_top(a, 1.3);
  const double inertia[3] = {t.i_eq, t.i_eq, t.i_axis};
  double q[4] = {0.3, -0.5, 0.7, 0.2};
  unit(q);
  const double L[3] = {0.11, -0.37, 0.25};
  double w1[3], w2[3];
  m::symmetric_top_omega(t, q, L, w1);
  omega_full(q, inertia, L, w2);
  for (int d = 0; d < 3; d++) EXPECT_NEAR(w1[d], w2[d], 1e-14 * std::fabs(w2[d]) + 1e-15);
}

TEST(RigidRotation, OneStepMatchesFineRK4ForEachAxisAndAngle)
{
  // steps of 0.002 rad (the Taylor half-angle branch) to 1.5 rad (the library branch); prolate and oblate
  // tops about each body axis
  const double shapes[4][3] = {{1.0, 1.0, 2.5}, {2.0, 0.6, 2.0}, {0.4, 1.0, 1.0}, {1.0, 1.0, 1.0}};
  for (const auto &a : shapes) {
    const auto t = m::symmetric_top(a, 0.8);
    ASSERT_TRUE(t.axisymmetric);
    double inertia[3] = {t.i_eq, t.i_eq, t.i_eq};
    inertia[t.axis] = t.i_axis;
    for (double angle : {0.002, 0.019, 0.021, 0.3, 1.5}) {
      double q[4] = {0.8, 0.1, -0.4, 0.3};
      unit(q);
      const double L[3] = {0.3, 0.5, -0.2};
      const double lmag = std::sqrt(0.38);
      const double dt = angle * t.i_eq / lmag;  // |L| dt / I_1 = angle
      double ref[4] = {q[0], q[1], q[2], q[3]};
      rk4(ref, inertia, L, dt, 20000);
      m::rotate_free_symmetric_top(t, L, dt, q);
      EXPECT_LT(qdist(q, ref), 1e-12) << "shape " << a[0] << " " << a[1] << " " << a[2] << " angle " << angle;
      EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-15);
    }
  }
}

TEST(RigidRotation, SphereRotatesAboutLAtItsRate)
{
  const double a[3] = {0.5, 0.5, 0.5};
  const auto t = m::symmetric_top(a, 2.0);
  const double L[3] = {0.0, 0.0, 0.7};
  const double dt = 0.9 * t.i_eq / 0.7;  // 0.9 rad about z
  double q[4] = {1.0, 0.0, 0.0, 0.0};
  m::rotate_free_symmetric_top(t, L, dt, q);
  EXPECT_NEAR(q[0], std::cos(0.45), 1e-15);
  EXPECT_NEAR(q[3], std::sin(0.45), 1e-15);
  EXPECT_NEAR(q[1], 0.0, 1e-16);
  EXPECT_NEAR(q[2], 0.0, 1e-16);
  const double zero[3] = {0.0, 0.0, 0.0};
  m::rotate_free_symmetric_top(t, zero, dt, q);  // no angular momentum: no rotation
  EXPECT_NEAR(q[0], std::cos(0.45), 1e-15);
}

TEST(RigidRotation, TorqueFreeInvariantsOverManySteps)
{
  // 100000 steps of 0.01 rad: the kinetic energy L . omega / 2 and the nutation angle (L . n) stay
  // constant to round-off, and the end state equals one step over the whole time (exactness, not order)
  const double a[3] = {1.2, 1.2, 0.3};
  const auto t = m::symmetric_top(a, 1.0);
  double q[4] = {0.5, 0.5, -0.1, 0.7};
  unit(q);
  double q1[4] = {q[0], q[1], q[2], q[3]};
  const double L[3] = {-0.2, 0.4, 0.9};
  const double dt = 0.01 * t.i_eq / std::sqrt(0.01 * (4 + 16 + 81));
  double w[3], n[3];
  m::symmetric_top_omega(t, q, L, w);
  const double ke0 = 0.5 * (L[0] * w[0] + L[1] * w[1] + L[2] * w[2]);
  m::body_axis(q, t.axis, n);
  const double ln0 = L[0] * n[0] + L[1] * n[1] + L[2] * n[2];
  const int steps = 100000;
  for (int s = 0; s < steps; s++) m::rotate_free_symmetric_top(t, L, dt, q);
  m::symmetric_top_omega(t, q, L, w);
  m::body_axis(q, t.axis, n);
  EXPECT_NEAR(0.5 * (L[0] * w[0] + L[1] * w[1] + L[2] * w[2]), ke0, 1e-12 * ke0);
  EXPECT_NEAR(L[0] * n[0] + L[1] * n[1] + L[2] * n[2], ln0, 1e-11);
  m::rotate_free_symmetric_top(t, L, steps * dt, q1);
  EXPECT_LT(qdist(q, q1), 1e-10);
}
