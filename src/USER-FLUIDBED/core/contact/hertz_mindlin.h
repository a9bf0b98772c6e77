// Hertz-Mindlin contact forces of thesis Table 4-1 (with Tables 2-3 / 3-1 for the tangential
// elastic force, whose "1 - (1 - ...)" is lost in the OCR of Table 4-1), as small sub-models
// combined once, in evaluate_contact (ellipsoids and walls; through HertzMindlinModel for fix
// fluidbed/wall/ellipsoid) and its sphere specialisation evaluate_sphere_pair (sphere_pair.h). A
// wall is the same model with infinite radius and mass. The sub-models: normal Hertz force and
// damping (normal_force below), the tangential laws as compile-time policies
// (tangential_langston.h, tangential_mindlin.h: each declares its name, coefficients and history
// size; the kernels are templates over it and a style picks one per force computation), rolling
// friction (rolling_torque). Their formulas are written once in contact_formulas_body.h, which the
// SIMD sphere kernels share.
//
// Symbols (thesis): E* = E / (2 (1 - nu^2)) (identical materials), R* from the contact geometry,
// m_ij = m_i m_j / (m_i + m_j) (m_i for a wall), delta_n overlap, n common normal (i -> j).
//   normal elastic     F_cn = 4/3 E* sqrt(R*) delta_n^(3/2)
//   normal damping     eta_n = c_n sqrt(P m_ij E* sqrt(R* delta_n)),  f_dn = -eta_n v_n
//                      P = 8 (Table 4-1, default) or 6 (Tables 2-3 and 3-1): option
//   tangential (langston, thesis; Langston et al. 1995):
//     delta_t,max = mu_s (2 - nu) / (2 (1 - nu)) delta_n
//     F_ct = mu_s F_cn [1 - (1 - min(|delta_t|, delta_t,max) / delta_t,max)^(3/2)], along -delta_t
//     eta_t = c_t sqrt(6 mu_s m_ij F_cn sqrt(1 - |delta_t|/delta_t,max) / delta_t,max)
//     |delta_t| >= delta_t,max: sliding, f_t = -mu_s F_cn delta_t/|delta_t| (|delta_t| is then
//     held at delta_t,max, so that a reversal unloads from the Coulomb limit)
//   tangential (mindlin): LAMMPS pair granular "tangential mindlin" for cross-validation with
//     LAMMPS: linear spring k_t = 8 G* sqrt(R* delta_n), G* = G / (2 (2 - nu)), G = E/(2(1+nu)),
//     damping eta_t = c_t eta_n, Coulomb limit mu_s |F_cn + F_dn|.
//   rolling friction   M_r = -mu_r F_cn w / |w|, w = omega_i - omega_j (omega_i for a wall)
//   torques            M_t + M_n = R_c x (f_n + f_t) with R_c from the centre to the contact point
//                      (thesis Table 4-1: the normal force of an ellipsoid does not pass through
//                      the centre).
// Relative velocity at the contact (thesis Table 4-1, v_ij with the contact-point lever arms R_c):
//   u = (v_i + omega_i x R_c,i) - (v_j + omega_j x R_c,j),  u_n = (u.n) n,  u_t = u - u_n.
// Lever convention option "lammps" reproduces LAMMPS' GRANULAR package for spheres instead: the
// relative velocity uses the lever to each body's own surface point (radius), the pair torque the
// contact point (radius - delta/2) and the wall torque the surface point (radius).
#pragma once

#include "contact/contact_model_types.h"
#include "contact/tangential_langston.h"
#include "contact/tangential_mindlin.h"

namespace fluidbed {
namespace contact {

// History per contact: the tangential displacement delta_t (lab frame, i relative to j), as the
// tangential sub-models declare it.
constexpr int kTangentialHistorySize = LangstonTangential::history_size;
static_assert(MindlinTangential::history_size == kTangentialHistorySize,
              "the styles store one history layout for every tangential law");

// The normal force of a touching contact (thesis Table 4-1): F_cn = 4/3 E* sqrt(R* delta) delta and
// eta_n = c_n sqrt(P m E* sqrt(R* delta)), with sqrt(R* delta) shared; the normal force on i is
// -(F_cn + eta_n u_n) n (u_n > 0: approaching). Shared by evaluate_contact and evaluate_sphere_pair.
using NormalForce = formulas::NormalTerms<ScalarOps>;
FLUIDBED_ALWAYS_INLINE NormalForce normal_force(double rstar, double delta, double u_normal, double meff,
                                                const ModelConstants &mc, const ModelOptions &options) {
  return formulas::normal_terms<ScalarOps>(rstar, delta, u_normal, meff, mc.hertz_factor, mc.estar,
                                           mc.coeff.normal_damping, options.normal_damping_prefactor);
}

// M_r = -mu_r F_cn w/|w| (w the relative angular velocity), zero for mu_r = 0 or w = 0.
FLUIDBED_ALWAYS_INLINE Vec3 rolling_torque(const InteractionCoefficients &c, double f_elastic,
                                           const Vec3 &w_rel) {
  if (c.rolling_friction == 0.0) return Vec3{0.0, 0.0, 0.0};  // (no square root without rolling friction)
  const double wm = std::sqrt(detail::dot(w_rel, w_rel));
  return detail::scale(formulas::rolling_factor<ScalarOps>(c.rolling_friction, f_elastic, wm), w_rel);
}

// Forces and torques of one touching contact (the equations at the top of this file), with the
// type pair's precomputed constants. Always inlined (GCC/Clang; the compiler otherwise keeps an
// out-of-line copy that zero-fills and copies the result structs for every contact): the pair style and the wall fix call it once per
// contact and step. history (kTangentialHistorySize values) is read and, if update_history,
// advanced by one step dt (LAMMPS does not advance it during setup).
template <class Tangential>
FLUIDBED_ALWAYS_INLINE ContactForces evaluate_contact(const ContactGeometry &g, const ContactKinematics &k,
                                                      const ModelConstants &mc, const ModelOptions &options,
                                                      double dt, double *h, bool update_history) {
  using namespace detail;
  const InteractionCoefficients &c = mc.coeff;
  ContactForces out;
  const Vec3 &n = g.normal;
  const double delta = g.overlap;
  const double rstar = g.contact_radius;

  // lever arms from the centres: to the contact point (thesis) or to the own surface point
  const Vec3 lever_i_contact = sub(g.point, k.x_i);
  const Vec3 lever_j_contact = k.wall ? Vec3{0, 0, 0} : sub(g.point, k.x_j);
  const bool lammps = options.lever == LeverConvention::LammpsGranular;
  const Vec3 lever_i_velocity = lammps ? sub(g.surface_a, k.x_i) : lever_i_contact;
  const Vec3 lever_j_velocity =
      k.wall ? Vec3{0, 0, 0} : (lammps ? sub(g.surface_b, k.x_j) : lever_j_contact);
  const Vec3 lever_i_torque = (lammps && k.wall) ? lever_i_velocity : lever_i_contact;

  // relative velocity of i's material point at the contact with respect to j's
  const Vec3 u_i = add(k.v_i, cross(k.omega_i, lever_i_velocity));
  const Vec3 u_j = k.wall ? Vec3{0, 0, 0} : add(k.v_j, cross(k.omega_j, lever_j_velocity));
  const Vec3 u = sub(u_i, u_j);
  const double u_normal = dot(u, n);  // > 0: approaching
  const Vec3 u_t = sub(u, scale(u_normal, n));

  // normal force (magnitude along -n on i)
  const NormalForce nf = normal_force(rstar, delta, u_normal, k.meff, mc, options);
  out.normal_elastic = nf.f_elastic;

  // tangential force
  Vec3 f_t;
  out.sliding = Tangential::force(n, u_t, nf.f_elastic, nf.f_normal, nf.eta_n, nf.sqrt_rd, delta, k.meff, mc,
                                  dt, h, update_history, f_t);

  out.force_i = add(scale(-nf.f_normal, n), f_t);

  // torques: R_c x f (tangential and off-centre normal force) and rolling friction
  // M_r = -mu_r F_cn w/|w|
  const Vec3 w_rel = k.wall ? k.omega_i : sub(k.omega_i, k.omega_j);
  const Vec3 m_roll = rolling_torque(c, nf.f_elastic, w_rel);
  out.torque_i = add(cross(lever_i_torque, out.force_i), m_roll);
  if (!k.wall) out.torque_j = sub(cross(lever_j_contact, scale(-1.0, out.force_i)), m_roll);
  return out;
}

// The same with the tangential law chosen at run time from options.tangential (for callers outside
// a hot loop; the styles dispatch once per force computation, with_tangential below).
FLUIDBED_ALWAYS_INLINE ContactForces evaluate_contact(const ContactGeometry &g, const ContactKinematics &k,
                                                      const ModelConstants &mc, const ModelOptions &options,
                                                      double dt, double *h, bool update_history) {
  if (options.tangential == TangentialModel::Mindlin)
    return evaluate_contact<MindlinTangential>(g, k, mc, options, dt, h, update_history);
  return evaluate_contact<LangstonTangential>(g, k, mc, options, dt, h, update_history);
}

// Calls f(T{}) with T the tangential sub-model of the options: the one run-time dispatch of a
// force computation, outside its loop (f is a generic lambda whose body is the loop).
template <class F> inline auto with_tangential(TangentialModel m, F &&f) {
  if (m == TangentialModel::Mindlin) return f(MindlinTangential{});
  return f(LangstonTangential{});
}

class HertzMindlinModel {
 public:
  explicit HertzMindlinModel(ModelOptions options = ModelOptions()) : options_(options) {}
  const ModelOptions &options() const { return options_; }

  // Forces and torques of one touching contact. history (kTangentialHistorySize values) is read
  // and, if update_history, advanced by one step dt (LAMMPS does not advance it during setup).
  // This form derives the type pair's constants per call; the styles precompute them
  // (model_constants) and call the second form.
  ContactForces evaluate(const ContactGeometry &geometry, const ContactKinematics &kin,
                         const InteractionCoefficients &coeff, double dt, double *history,
                         bool update_history) const;
  ContactForces evaluate(const ContactGeometry &geometry, const ContactKinematics &kin,
                         const ModelConstants &constants, double dt, double *history,
                         bool update_history) const {
    return evaluate_contact(geometry, kin, constants, options_, dt, history, update_history);
  }
  // The same with the tangential sub-model fixed at compile time (with_tangential).
  template <class Tangential>
  ContactForces evaluate_with(const ContactGeometry &geometry, const ContactKinematics &kin,
                              const ModelConstants &constants, double dt, double *history, bool update_history) const {
    return evaluate_contact<Tangential>(geometry, kin, constants, options_, dt, history, update_history);
  }

 private:
  ModelOptions options_;
};

// Validation of coefficients: returns the name of the first bad one ("E", "nu", ...) or nullptr.
const char *invalid_coefficient(const InteractionCoefficients &coeff);

}  // namespace contact
}  // namespace fluidbed
