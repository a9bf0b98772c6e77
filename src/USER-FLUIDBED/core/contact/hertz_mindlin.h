// Hertz-Mindlin contact forces of thesis Table 4-1 (with Tables 2-3 / 3-1 for the tangential
// elastic force, whose "1 - (1 - ...)" is lost in the OCR of Table 4-1), as small sub-models
// combined by one HertzMindlinModel that both pair fluidbed/hertz/ellipsoid and fix
// fluidbed/wall/ellipsoid use. A wall is the same model with infinite radius and mass.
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

#include <array>
#include <cmath>

#include "contact/ellipsoid_contact.h"

namespace fluidbed {
namespace contact {

// Coefficients of one type pair (pair_coeff / fix arguments), thesis Table 4-1 symbols.
struct InteractionCoefficients {
  double youngs_modulus = 0.0;      // E
  double poisson_ratio = 0.0;       // nu
  double friction = 0.0;            // mu_s, sliding friction coefficient
  double normal_damping = 0.0;      // c_n
  double tangential_damping = 0.0;  // c_t
  double rolling_friction = 0.0;    // mu_r, a length
};

enum class TangentialModel { Langston, Mindlin };
enum class LeverConvention { ContactPoint, LammpsGranular };

struct ModelOptions {
  double normal_damping_prefactor = 8.0;  // P in eta_n; 8 (Table 4-1) or 6 (Tables 2-3, 3-1)
  TangentialModel tangential = TangentialModel::Langston;
  LeverConvention lever = LeverConvention::ContactPoint;
};

// ---- sub-models ---------------------------------------------------------------------------
// E* = E / (2 (1 - nu^2)) for two bodies of the same material (thesis, below Table 4-1).
double effective_modulus(double youngs_modulus, double poisson_ratio);
// G* = G / (2 (2 - nu)), G = E / (2 (1 + nu)) (Mindlin 1949, same material).
double effective_shear_modulus(double youngs_modulus, double poisson_ratio);
// F_cn = 4/3 E* sqrt(R*) delta^(3/2).
double hertz_normal_force(double estar, double rstar, double delta);
// eta_n = c_n sqrt(P m E* sqrt(R* delta)).
double normal_damping_coefficient(double c_n, double prefactor, double meff, double estar,
                                  double rstar, double delta);
// delta_t,max = mu_s (2 - nu) / (2 (1 - nu)) delta_n.
double langston_max_tangential_displacement(double mu_s, double poisson_ratio, double delta);
// mu_s F_cn [1 - (1 - min(dt, dt_max)/dt_max)^(3/2)].
double langston_tangential_elastic_force(double mu_s, double fcn, double dt, double dt_max);
// eta_t = c_t sqrt(6 mu_s m F_cn sqrt(1 - dt/dt_max) / dt_max), dt < dt_max.
double langston_tangential_damping_coefficient(double c_t, double mu_s, double meff, double fcn,
                                               double dt, double dt_max);
// k_t = 8 G* sqrt(R* delta).
double mindlin_tangential_stiffness(double gstar, double rstar, double delta);
// M_r = -mu_r F_cn w/|w| (zero for w = 0).
Vec3 rolling_friction_torque(double mu_r, double fcn, const Vec3 &relative_omega);

// ---- combined model -----------------------------------------------------------------------
struct ContactKinematics {
  Vec3 x_i{0, 0, 0}, x_j{0, 0, 0};  // centres (x_j unused for a wall)
  Vec3 v_i{0, 0, 0}, v_j{0, 0, 0};
  Vec3 omega_i{0, 0, 0}, omega_j{0, 0, 0};
  double meff = 0.0;  // m_ij (m_i for a wall)
  bool wall = false;
};

struct ContactForces {
  Vec3 force_i{0, 0, 0};   // on i; j (or the wall) receives -force_i
  Vec3 torque_i{0, 0, 0};
  Vec3 torque_j{0, 0, 0};  // zero for a wall
  double normal_elastic = 0.0;  // F_cn
  bool sliding = false;
};

// History per contact: the accumulated tangential displacement delta_t (lab frame, i relative to j).
constexpr int kTangentialHistorySize = 3;

// The material constants of one type pair that do not depend on the contact, computed once from
// the coefficients (pair init_style / fix init) instead of per contact. Each is evaluated with the
// same expression (and operation order) as the per-contact sub-model above, so that using them
// changes no result bit: E*, G*, 4/3 E* (F_cn = (4/3 E*) sqrt(R* delta) delta) and the factor of
// delta_t,max = [mu_s (2 - nu) / (2 (1 - nu))] delta_n.
struct ModelConstants {
  InteractionCoefficients coeff;
  double estar = 0.0;          // E*
  double gstar = 0.0;          // G*
  double hertz_factor = 0.0;   // 4/3 E*
  double dt_max_factor = 0.0;  // mu_s (2 - nu) / (2 (1 - nu))
};
ModelConstants model_constants(const InteractionCoefficients &coeff);

namespace detail {
inline Vec3 add(const Vec3 &a, const Vec3 &b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3 &a, const Vec3 &b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scale(double s, const Vec3 &a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3 &a, const Vec3 &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3 &a, const Vec3 &b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
// Rotate the stored tangential displacement into the current tangent plane, keeping its length
// (Luding 2008, Granular Matter 10:235, Eq. 17; as LAMMPS pair granular). LAMMPS skips the
// update when the normal part is negligible against the Coulomb limit (the mindlin law here).
inline void rotate_into_tangent_plane(double *h, const Vec3 &n, double normal_stiffness,
                                      double coulomb_limit) {
  const double along = h[0] * n[0] + h[1] * n[1] + h[2] * n[2];
  if (!(std::fabs(along) * normal_stiffness > 1e-10 * coulomb_limit)) return;
  const double before = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  for (int k = 0; k < 3; ++k) h[k] -= along * n[k];
  const double after = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  const double factor = after > 0.0 ? before / after : 0.0;
  for (int k = 0; k < 3; ++k) h[k] *= factor;
}
// The same rotation, always done (the langston law): |h| before / after as one square root.
inline void rotate_into_tangent_plane(double *h, const Vec3 &n) {
  const double along = h[0] * n[0] + h[1] * n[1] + h[2] * n[2];
  const double before2 = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
  for (int k = 0; k < 3; ++k) h[k] -= along * n[k];
  const double after2 = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
  const double factor = after2 > 0.0 ? std::sqrt(before2 / after2) : 0.0;
  for (int k = 0; k < 3; ++k) h[k] *= factor;
}
}  // namespace detail

#if defined(__GNUC__)
#define FLUIDBED_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define FLUIDBED_ALWAYS_INLINE inline
#endif

// The tangential force f_t of a touching contact (mindlin or langston law, the equations at the
// top of this file) from the normal n, the tangential relative velocity u_t, F_cn = f_elastic,
// the normal force f_normal = F_cn + eta_n u_n, eta_n, sqrt(R* delta) and delta; advances the
// history h if update_history. Returns true when sliding. Shared by evaluate_contact and
// evaluate_sphere_pair.
FLUIDBED_ALWAYS_INLINE bool tangential_force(const Vec3 &n, const Vec3 &u_t, double f_elastic,
                                             double f_normal, double eta_n, double sqrt_rd,
                                             double delta, double meff, const ModelConstants &mc,
                                             const ModelOptions &options, double dt, double *h,
                                             bool update_history, Vec3 &f_t) {
  using namespace detail;
  const InteractionCoefficients &c = mc.coeff;
  f_t = Vec3{0.0, 0.0, 0.0};
  if (options.tangential == TangentialModel::Mindlin) {
    const double k_t = 8.0 * mc.gstar * sqrt_rd;  // k_t = 8 G* sqrt(R* delta)
    const double eta_t = c.tangential_damping * eta_n;
    const double coulomb = c.friction * std::fabs(f_normal);
    if (update_history) {
      rotate_into_tangent_plane(h, n, k_t, coulomb);
      for (int d = 0; d < 3; ++d) h[d] += u_t[d] * dt;
    }
    for (int d = 0; d < 3; ++d) f_t[d] = -k_t * h[d] - eta_t * u_t[d];
    const double ft2 = dot(f_t, f_t);
    if (ft2 > coulomb * coulomb) {  // |f_t| > mu |F_n| (no square root while sticking)
      const double hm2 = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
      if (hm2 != 0.0) {
        // as LAMMPS, the displacement is reset to the Coulomb limit even when not advancing
        const double ratio = coulomb / std::sqrt(ft2), inv_kt = 1.0 / k_t;
        for (int d = 0; d < 3; ++d) {
          f_t[d] *= ratio;
          h[d] = -(f_t[d] + eta_t * u_t[d]) * inv_kt;
        }
      } else {
        f_t = {0.0, 0.0, 0.0};
      }
      return true;
    }
    return false;
  }
  if (!(c.friction > 0.0)) {
    if (update_history) h[0] = h[1] = h[2] = 0.0;
    return false;
  }
  if (update_history) {
    rotate_into_tangent_plane(h, n);
    for (int d = 0; d < 3; ++d) h[d] += u_t[d] * dt;
  }
  const double dt_max = mc.dt_max_factor * delta;  // delta_t,max
  const double hm = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  const double inv_hm = hm > 0.0 ? 1.0 / hm : 0.0;  // direction h / |h|
  if (hm >= dt_max) {
    // Coulomb sliding, f_t = -mu_s F_cn delta_t / |delta_t|; hold |delta_t| at delta_t,max
    const double f = -c.friction * f_elastic * inv_hm;
    for (int d = 0; d < 3; ++d) f_t[d] = f * h[d];
    if (update_history) {
      const double hold = dt_max * inv_hm;
      for (int d = 0; d < 3; ++d) h[d] *= hold;
    }
    return true;
  }
  // |delta_t| < delta_t,max: remaining = 1 - |delta_t|/delta_t,max, shared by
  // F_ct = mu_s F_cn (1 - remaining^(3/2)) and eta_t = c_t sqrt(6 mu_s m F_cn sqrt(remaining)
  // / delta_t,max) (the sub-models' min/max clamps are inactive here)
  const double inv_dt_max = 1.0 / dt_max;
  const double remaining = 1.0 - hm * inv_dt_max;
  const double sqrt_remaining = std::sqrt(remaining);
  const double f_et = c.friction * f_elastic * (1.0 - remaining * sqrt_remaining);
  const double eta_t = c.tangential_damping *
                       std::sqrt(6.0 * c.friction * meff * f_elastic * sqrt_remaining * inv_dt_max);
  const double along_h = -f_et * inv_hm;
  for (int d = 0; d < 3; ++d) f_t[d] = along_h * h[d] - eta_t * u_t[d];
  return false;
}

// The normal force of a touching contact (thesis Table 4-1): F_cn = 4/3 E* sqrt(R* delta) delta and
// eta_n = c_n sqrt(P m E* sqrt(R* delta)), with sqrt(R* delta) shared; the normal force on i is
// -(F_cn + eta_n u_n) n (u_n > 0: approaching). Shared by evaluate_contact and evaluate_sphere_pair.
struct NormalForce {
  double sqrt_rd;    // sqrt(R* delta)
  double f_elastic;  // F_cn
  double eta_n;      // eta_n
  double f_normal;   // F_cn + eta_n u_n
};
FLUIDBED_ALWAYS_INLINE NormalForce normal_force(double rstar, double delta, double u_normal, double meff,
                                                const ModelConstants &mc, const ModelOptions &options) {
  NormalForce nf;
  nf.sqrt_rd = std::sqrt(rstar * delta);
  nf.f_elastic = mc.hertz_factor * nf.sqrt_rd * delta;
  nf.eta_n = mc.coeff.normal_damping *
             std::sqrt(options.normal_damping_prefactor * meff * mc.estar * nf.sqrt_rd);
  nf.f_normal = nf.f_elastic + nf.eta_n * u_normal;
  return nf;
}

// M_r = -mu_r F_cn w/|w| (w the relative angular velocity), zero for mu_r = 0 or w = 0.
FLUIDBED_ALWAYS_INLINE Vec3 rolling_torque(const InteractionCoefficients &c, double f_elastic,
                                           const Vec3 &w_rel) {
  if (c.rolling_friction == 0.0) return Vec3{0.0, 0.0, 0.0};
  const double wm = std::sqrt(detail::dot(w_rel, w_rel));
  if (wm == 0.0) return Vec3{0.0, 0.0, 0.0};
  return detail::scale(-c.rolling_friction * f_elastic / wm, w_rel);
}

// Forces and torques of one touching contact (the equations at the top of this file), with the
// type pair's precomputed constants. Always inlined (GCC/Clang; the compiler otherwise keeps an
// out-of-line copy that zero-fills and copies the result structs for every contact): the pair style and the wall fix call it once per
// contact and step. history (kTangentialHistorySize values) is read and, if update_history,
// advanced by one step dt (LAMMPS does not advance it during setup).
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
  out.sliding = tangential_force(n, u_t, nf.f_elastic, nf.f_normal, nf.eta_n, nf.sqrt_rd, delta, k.meff,
                                 mc, options, dt, h, update_history, f_t);

  out.force_i = add(scale(-nf.f_normal, n), f_t);

  // torques: R_c x f (tangential and off-centre normal force) and rolling friction
  // M_r = -mu_r F_cn w/|w|
  const Vec3 w_rel = k.wall ? k.omega_i : sub(k.omega_i, k.omega_j);
  const Vec3 m_roll = rolling_torque(c, nf.f_elastic, w_rel);
  out.torque_i = add(cross(lever_i_torque, out.force_i), m_roll);
  if (!k.wall) out.torque_j = sub(cross(lever_j_contact, scale(-1.0, out.force_i)), m_roll);
  return out;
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

 private:
  ModelOptions options_;
};

// Validation of coefficients: returns the name of the first bad one ("E", "nu", ...) or nullptr.
const char *invalid_coefficient(const InteractionCoefficients &coeff);

}  // namespace contact
}  // namespace fluidbed
