// Two spheres in contact: the closed-form geometry of sphere_contact (ellipsoid_contact.h) and the
// Hertz-Mindlin model of evaluate_contact (hertz_mindlin.h) fused into one kernel, for the pair
// loop of pair fluidbed/hertz/ellipsoid on sphere pairs (atom_style sphere, and spheres among
// ellipsoids). The physics is that of the two functions it replaces, written for the sphere
// geometry (tests/unit/test_contact_fastpaths.cpp compares both to round-off):
//   n = d / |d| (d = x_j - x_i), delta = r_i + r_j - |d|, R* = r_i r_j / (r_i + r_j);
//   the contact point (midpoint of the surface points x_i + r_i n and x_j - r_j n) lies at
//   a_i n from x_i and -a_j n from x_j with a = r - delta / 2, so that the relative velocity is
//   u = v_i - v_j + (b_i w_i + b_j w_j) x n (b = a for the thesis' contact-point levers, b = r
//   for lever lammps) and the torques are a_i n x F + M_r on i and a_j n x F - M_r on j.
// The structs of the general path (ContactGeometry, ContactKinematics, ContactForces) are not
// built, and the normal torque n x (-f_n n), which is round-off, is not computed.
#pragma once

#include "contact/hertz_mindlin.h"

namespace fluidbed {
namespace contact {

struct SpherePairForces {
  Vec3 force_i;   // on i; j receives -force_i
  Vec3 torque_i;
  Vec3 torque_j;
  double normal_elastic;  // F_cn
  bool sliding;
};

// d = x_j - x_i and rsq = |d|^2 (the pair loop has both). Returns false (out untouched, history
// not read) when the spheres do not overlap; else the forces, with the history advanced as by
// evaluate_contact. Tangential: the tangential sub-model (LangstonTangential, MindlinTangential).
template <class Tangential>
FLUIDBED_ALWAYS_INLINE bool evaluate_sphere_pair(const Vec3 &d, double rsq, double r_i, double r_j,
                                                 const double *v_i, const double *v_j,
                                                 const double *w_i, const double *w_j, double meff,
                                                 const ModelConstants &mc,
                                                 const ModelOptions &options, double dt, double *h,
                                                 bool update_history, SpherePairForces &out) {
  using namespace detail;
  const double dist = std::sqrt(rsq);
  const double delta = r_i + r_j - dist;
  if (!(delta > 0.0)) return false;
  Vec3 n{0.0, 0.0, 1.0};
  if (dist > 0.0) {
    const double inv = 1.0 / dist;
    n = Vec3{d[0] * inv, d[1] * inv, d[2] * inv};
  }
  const double rstar = r_i * r_j / (r_i + r_j);
  const double a_i = r_i - 0.5 * delta, a_j = r_j - 0.5 * delta;  // contact-point levers
  const bool lammps = options.lever == LeverConvention::LammpsGranular;
  const double b_i = lammps ? r_i : a_i, b_j = lammps ? r_j : a_j;  // velocity levers

  const Vec3 w{b_i * w_i[0] + b_j * w_j[0], b_i * w_i[1] + b_j * w_j[1], b_i * w_i[2] + b_j * w_j[2]};
  const Vec3 wxn = cross(w, n);
  const Vec3 u{v_i[0] - v_j[0] + wxn[0], v_i[1] - v_j[1] + wxn[1], v_i[2] - v_j[2] + wxn[2]};
  const double u_normal = dot(u, n);  // > 0: approaching
  const Vec3 u_t = sub(u, scale(u_normal, n));

  const NormalForce nf = normal_force(rstar, delta, u_normal, meff, mc, options);
  out.normal_elastic = nf.f_elastic;

  Vec3 f_t;
  out.sliding = Tangential::force(n, u_t, nf.f_elastic, nf.f_normal, nf.eta_n, nf.sqrt_rd, delta, meff, mc, dt, h,
                                  update_history, f_t);
  for (int k = 0; k < 3; ++k) out.force_i[k] = f_t[k] - nf.f_normal * n[k];

  const Vec3 nxf = cross(n, f_t);
  const Vec3 w_rel{w_i[0] - w_j[0], w_i[1] - w_j[1], w_i[2] - w_j[2]};
  const Vec3 m_roll = rolling_torque(mc.coeff, nf.f_elastic, w_rel);
  for (int k = 0; k < 3; ++k) {
    out.torque_i[k] = a_i * nxf[k] + m_roll[k];
    out.torque_j[k] = a_j * nxf[k] - m_roll[k];
  }
  return true;
}

// The same with the tangential law chosen at run time from options.tangential.
FLUIDBED_ALWAYS_INLINE bool evaluate_sphere_pair(const Vec3 &d, double rsq, double r_i, double r_j,
                                                 const double *v_i, const double *v_j, const double *w_i,
                                                 const double *w_j, double meff, const ModelConstants &mc,
                                                 const ModelOptions &options, double dt, double *h,
                                                 bool update_history, SpherePairForces &out) {
  if (options.tangential == TangentialModel::Mindlin)
    return evaluate_sphere_pair<MindlinTangential>(d, rsq, r_i, r_j, v_i, v_j, w_i, w_j, meff, mc, options, dt, h,
                                                   update_history, out);
  return evaluate_sphere_pair<LangstonTangential>(d, rsq, r_i, r_j, v_i, v_j, w_i, w_j, meff, mc, options, dt, h,
                                                  update_history, out);
}

}  // namespace contact
}  // namespace fluidbed
