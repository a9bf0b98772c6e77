// Torque-free rotation of an axisymmetric rigid body (a spheroid; a sphere as the special case), exact
// over a time step: the drift of the rotational kick-drift-kick splitting that fix nve/asphere uses
// (angular momentum kicked by the torque over dt/2, the orientation advanced over dt with the angular
// momentum held, kicked again), with the free motion solved in closed form instead of LAMMPS'
// Richardson iteration (MathExtra::richardson, second order in dt).
//
// A body with principal moments I_1 = I_2 (equatorial) and I_3 (about its symmetry axis n) and angular
// momentum L (space frame, constant while no torque acts) precesses regularly (Landau & Lifshitz,
// Mechanics, Sec. 33; Goldstein, Classical Mechanics, Sec. 5.6):
//
//   omega = L / I_1 + (1/I_3 - 1/I_1) (L . n) n,
//   R(t)  = Rot(L/|L|, |L| t / I_1) R(0) Rot_body(e_3, (L . n)(1/I_3 - 1/I_1) t),
//
// a rotation of the whole body about the fixed L at the rate |L|/I_1 composed with a spin about its own
// axis (L . n is constant). In unit quaternions (Hamilton product, body -> space, the LAMMPS convention of
// MathExtra::quat_to_mat): q(t) = q_L (x) q(0) (x) q_3. Kinetic energy and L are conserved to round-off
// whatever dt; the error of the splitting comes from the torque kicks only.
//
// Plain C++, no LAMMPS headers (fix fluidbed/nve/spheroid is the adapter; tests/unit/test_rigid_rotation.cpp).
#pragma once

namespace fluidbed::models {

// Principal moments of a solid ellipsoid of mass m and semi-axes a[0..2] (I_x = m (a_y^2 + a_z^2) / 5 ...)
// and, when two semi-axes are equal within rel_tol of the largest, its symmetry axis (body index 0-2; any
// of them for a sphere).
struct SymmetricTop {
  bool axisymmetric = false;  // false: three different semi-axes (triaxial)
  int axis = 2;               // body axis of symmetry (0, 1 or 2)
  double i_eq = 0.0;          // equatorial moment I_1 = I_2
  double i_axis = 0.0;        // moment about the symmetry axis I_3
};
SymmetricTop symmetric_top(const double semi_axes[3], double mass, double rel_tol = 1e-12);

// Symmetry axis n of the body in the space frame: column `axis` of the rotation matrix of unit q.
void body_axis(const double q[4], int axis, double n[3]);

// Angular velocity (space frame) of the top with angular momentum L and orientation q.
void symmetric_top_omega(const SymmetricTop &top, const double q[4], const double L[3], double omega[3]);

// Advance the unit quaternion q over dt of free rotation with angular momentum L (space frame); q stays
// normalized. Needs top.axisymmetric and positive moments.
void rotate_free_symmetric_top(const SymmetricTop &top, const double L[3], double dt, double q[4]);

}  // namespace fluidbed::models
