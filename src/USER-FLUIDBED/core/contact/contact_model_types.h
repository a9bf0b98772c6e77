// The types shared by the Hertz-Mindlin sub-models (hertz_mindlin.h has the equations): the
// coefficients of a type pair and the constants derived from them once, the model options, the
// kinematics and result of one contact, and small vector helpers.
#pragma once

#include <array>
#include <cmath>

#include "contact/contact_formulas.h"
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
// (The per-formula forms of the laws above, F_cn, eta_n, delta_t,max, the Langston force and damping,
// k_t, M_r, are the test reference tests/unit/contact_formula_reference.h; the kernels below combine
// the formulas of contact_formulas_body.h, shared with the SIMD sphere kernels.)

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
}  // namespace detail



}  // namespace contact
}  // namespace fluidbed
