// Exact torque-free rotation of an axisymmetric rigid body; see rigid_rotation.h for the formulas.
#include "models/rigid_rotation.h"

#include <algorithm>
#include <cmath>

namespace fluidbed::models {

namespace {

// cos(h) and sin(h) / h: the Taylor series for |h| < 0.01 (a rotation of 0.02 rad per step, the common
// case, where the first neglected terms h^12/12! and h^10/11! are below 1e-30), the library otherwise
inline void half_angle(double h, double &c, double &sinc)
{
  if (std::fabs(h) < 0.01) {
    const double h2 = h * h;
    c = 1.0 - 0.5 * h2 * (1.0 - h2 / 12.0 * (1.0 - h2 / 30.0 * (1.0 - h2 / 56.0 * (1.0 - h2 / 90.0))));
    sinc = 1.0 - h2 / 6.0 * (1.0 - h2 / 20.0 * (1.0 - h2 / 42.0 * (1.0 - h2 / 72.0)));
  } else {
    c = std::cos(h);
    sinc = std::sin(h) / h;
  }
}

// a (x) b, Hamilton product, quaternions as (w, x, y, z)
inline void quat_mul(const double a[4], const double b[4], double out[4])
{
  out[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  out[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  out[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  out[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

inline void axis_of(const double q[4], int axis, double n[3])
{
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  if (axis == 0) {
    n[0] = 1.0 - 2.0 * (y * y + z * z);
    n[1] = 2.0 * (x * y + w * z);
    n[2] = 2.0 * (x * z - w * y);
  } else if (axis == 1) {
    n[0] = 2.0 * (x * y - w * z);
    n[1] = 1.0 - 2.0 * (x * x + z * z);
    n[2] = 2.0 * (y * z + w * x);
  } else {
    n[0] = 2.0 * (x * z + w * y);
    n[1] = 2.0 * (y * z - w * x);
    n[2] = 1.0 - 2.0 * (x * x + y * y);
  }
}

}  // namespace

SymmetricTop symmetric_top(const double a[3], double mass, double rel_tol)
{
  SymmetricTop top;
  const double amax = std::max(a[0], std::max(a[1], a[2]));
  const double tol = rel_tol * amax;
  auto same = [&](int i, int j) { return std::fabs(a[i] - a[j]) <= tol; };
  // the axis whose two partners are equal
  if (same(0, 1)) top.axis = 2;
  else if (same(0, 2)) top.axis = 1;
  else if (same(1, 2)) top.axis = 0;
  else return top;  // triaxial
  top.axisymmetric = true;
  const int k = top.axis, e = (k + 1) % 3;        // e: an equatorial semi-axis
  const double r = a[e], c = a[k];
  top.i_eq = 0.2 * mass * (r * r + c * c);       // about an equatorial axis: m (r^2 + c^2) / 5
  top.i_axis = 0.2 * mass * (2.0 * r * r);       // about the symmetry axis:   m (2 r^2) / 5
  return top;
}

void body_axis(const double q[4], int axis, double n[3])
{
  axis_of(q, axis, n);
}

void symmetric_top_omega(const SymmetricTop &top, const double q[4], const double L[3], double omega[3])
{
  double n[3];
  body_axis(q, top.axis, n);
  const double ln = L[0] * n[0] + L[1] * n[1] + L[2] * n[2];
  const double spin = ln * (1.0 / top.i_axis - 1.0 / top.i_eq);
  for (int d = 0; d < 3; d++) omega[d] = L[d] / top.i_eq + spin * n[d];
}

void rotate_free_symmetric_top(const SymmetricTop &top, const double L[3], double dt, double q[4])
{
  const double lsq = L[0] * L[0] + L[1] * L[1] + L[2] * L[2];
  if (!(lsq > 0.0)) return;  // no angular momentum: no rotation
  const double inv_eq = 1.0 / top.i_eq;
  double n[3];
  axis_of(q, top.axis, n);
  const double ln = L[0] * n[0] + L[1] * n[1] + L[2] * n[2];
  // spin about the body's own axis: angle (L . n)(1/I_3 - 1/I_1) dt, body frame (right factor)
  double c3, sinc3;
  const double h3 = 0.5 * dt * ln * (1.0 / top.i_axis - inv_eq);
  half_angle(h3, c3, sinc3);
  double spin[4] = {c3, 0.0, 0.0, 0.0};
  spin[1 + top.axis] = sinc3 * h3;
  // rotation of the whole body about L: angle |L| dt / I_1, space frame (left factor); its vector part
  // is sin(h1) L / |L| = sinc(h1) (dt / (2 I_1)) L
  double c1, sinc1;
  const double half_dt_inv = 0.5 * dt * inv_eq;
  half_angle(half_dt_inv * std::sqrt(lsq), c1, sinc1);
  const double f = sinc1 * half_dt_inv;
  const double about_l[4] = {c1, f * L[0], f * L[1], f * L[2]};
  double qs[4], out[4];
  quat_mul(q, spin, qs);
  quat_mul(about_l, qs, out);
  const double norm = 1.0 / std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
  for (int d = 0; d < 4; d++) q[d] = out[d] * norm;
}

}  // namespace fluidbed::models
