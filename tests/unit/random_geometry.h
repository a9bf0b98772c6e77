// Random directions and orientations for the contact unit tests (uniform on the sphere and on the
// rotations: normalised Gaussian vectors).
#pragma once

#include "contact/ellipsoid_contact.h"

#include <cmath>
#include <random>

namespace fluidbed_test {

inline fluidbed::contact::Quat random_quat(std::mt19937 &rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  fluidbed::contact::Quat q{g(rng), g(rng), g(rng), g(rng)};
  const double s = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double &v : q) v /= s;
  return q;
}

inline fluidbed::contact::Vec3 random_unit(std::mt19937 &rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  fluidbed::contact::Vec3 v{g(rng), g(rng), g(rng)};
  const double s = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (double &c : v) c /= s;
  return v;
}

}  // namespace fluidbed_test
