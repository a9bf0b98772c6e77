// Micro-benchmark of the contact kernels of core/contact on synthetic contacts (no LAMMPS): the
// fused sphere-pair kernel, its SSE2 form for two contacts at once, the closed-form sphere
// geometry + general model it replaces (all advancing the tangential history), and the
// warm-started ellipsoid detection + general model (the per-contact work of a settled bed: the
// warm start is the last step's normal turned by ~1e-7 rad). Each kernel runs over N contacts
// stored in arrays, R times; the best time per contact is printed (the best of many short
// repeats filters out the machine's other load far better than whole LAMMPS runs).
//
// build (bench/contact/run_kernel_bench.sh does this):
//   g++ -O3 -DNDEBUG -std=c++17 -I src/USER-FLUIDBED/core bench/contact/kernel_bench.cpp
//       src/USER-FLUIDBED/core/contact/*.cpp -o kernel_bench
// run:   /tmp/kernel_bench [contacts=30000] [repeats=200]
#include "contact/ellipsoid_contact.h"
#include "contact/ellipsoid_contact_batch.h"
#include "contact/hertz_mindlin.h"
#include "contact/sphere_pair.h"
#include "contact/sphere_pair_avx2.h"
#include "contact/sphere_pair_sse2.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace ct = fluidbed::contact;

namespace {

struct SphereCase {
  ct::Vec3 xi, xj;
  double ri, rj;
  double vi[3], vj[3], wi[3], wj[3];
  double meff;
  double h[3];
};

struct EllipsoidCase {
  ct::PreparedEllipsoid a, b;
  ct::Vec3 warm;
  ct::ContactKinematics kin;
  double h[3];
};

ct::Vec3 unit(std::mt19937 &rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  ct::Vec3 v{g(rng), g(rng), g(rng)};
  const double s = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / s, v[1] / s, v[2] / s};
}

ct::Quat quat(std::mt19937 &rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  ct::Quat q{g(rng), g(rng), g(rng), g(rng)};
  const double s = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return {q[0] / s, q[1] / s, q[2] / s, q[3] / s};
}

template <class F> double best_ns_per_contact(int n, int repeats, F &&kernel) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    kernel();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, s);
  }
  return best / n * 1e9;
}

// the lanes of a SIMD batch from W consecutive sphere cases (histories h, 3 values each)
template <int W>
void fill_lanes(ct::SpherePairLanes<W> &b, const SphereCase *cases, double *h, const ct::ModelConstants &mc) {
  for (int l = 0; l < W; ++l) {
    const SphereCase &c = cases[l];
    b.dx[l] = c.xj[0] - c.xi[0], b.dy[l] = c.xj[1] - c.xi[1], b.dz[l] = c.xj[2] - c.xi[2];
    b.rsq[l] = b.dx[l] * b.dx[l] + b.dy[l] * b.dy[l] + b.dz[l] * b.dz[l];
    b.ri[l] = c.ri, b.rj[l] = c.rj;
    b.vix[l] = c.vi[0], b.viy[l] = c.vi[1], b.viz[l] = c.vi[2];
    b.vjx[l] = c.vj[0], b.vjy[l] = c.vj[1], b.vjz[l] = c.vj[2];
    b.wix[l] = c.wi[0], b.wiy[l] = c.wi[1], b.wiz[l] = c.wi[2];
    b.wjx[l] = c.wj[0], b.wjy[l] = c.wj[1], b.wjz[l] = c.wj[2];
    b.meff[l] = c.meff;
    b.h[l] = h + 3 * l;
    b.mc[l] = &mc;
  }
}

}  // namespace

int main(int argc, char **argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 30000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 200;
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> uni(0.0, 1.0);

  ct::InteractionCoefficients coeff;
  coeff.youngs_modulus = 1e7;
  coeff.poisson_ratio = 0.3;
  coeff.friction = 0.1;
  coeff.normal_damping = 0.3;
  coeff.tangential_damping = 0.3;
  coeff.rolling_friction = 0.0;
  const ct::ModelConstants mc = ct::model_constants(coeff);
  const ct::ModelOptions options;
  const double dt = 2e-6;

  // spheres of 1 mm touching with overlaps 1e-5 - 1e-3 of the radius (a settled bed)
  std::vector<SphereCase> spheres(n);
  for (auto &c : spheres) {
    c.ri = c.rj = 0.5e-3;
    const ct::Vec3 u = unit(rng);
    const double dist = c.ri + c.rj - c.ri * std::pow(10.0, -5.0 + 2.0 * uni(rng));
    c.xi = {1e-2 * uni(rng), 1e-2 * uni(rng), 1e-2 * uni(rng)};
    c.xj = {c.xi[0] + dist * u[0], c.xi[1] + dist * u[1], c.xi[2] + dist * u[2]};
    for (int k = 0; k < 3; ++k) {
      c.vi[k] = 1e-4 * (uni(rng) - 0.5);
      c.vj[k] = 1e-4 * (uni(rng) - 0.5);
      c.wi[k] = 0.1 * (uni(rng) - 0.5);
      c.wj[k] = 0.1 * (uni(rng) - 0.5);
    }
    c.meff = 0.5 * 2500.0 * 4.0 / 3.0 * 3.14159265 * c.ri * c.ri * c.ri;
    const ct::Vec3 t = unit(rng);  // a small sticking displacement, nearly tangential
    const double tn = t[0] * u[0] + t[1] * u[1] + t[2] * u[2];
    for (int k = 0; k < 3; ++k) c.h[k] = 1e-9 * (t[k] - (1.0 - 1e-4) * tn * u[k]);
  }

  // spheroids AR 0.5 / 2 (volume of a 1 mm sphere) touching, warm start 1e-7 rad off
  std::vector<EllipsoidCase> ellipsoids;
  ct::EllipsoidContactDetector detector;
  while (static_cast<int>(ellipsoids.size()) < n) {
    const double ar = ellipsoids.size() % 2 ? 2.0 : 0.5;
    const double r = 0.5e-3 / std::cbrt(ar);
    ct::EllipsoidPose pa, pb;
    pa.semi = pb.semi = {r, r, ar * r};
    pa.quat = quat(rng);
    pb.quat = quat(rng);
    pa.centre = {1e-2 * uni(rng), 1e-2 * uni(rng), 1e-2 * uni(rng)};
    const ct::Vec3 u = unit(rng);
    // move B along u until the pair just touches, then press by a small overlap
    double lo = 0.0, hi = 2.0 * ar * r + 2.0 * r;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      pb.centre = {pa.centre[0] + mid * u[0], pa.centre[1] + mid * u[1], pa.centre[2] + mid * u[2]};
      (detector.detect(pa, pb).touching ? lo : hi) = mid;
    }
    const double press = lo - r * std::pow(10.0, -5.0 + 2.0 * uni(rng));
    pb.centre = {pa.centre[0] + press * u[0], pa.centre[1] + press * u[1], pa.centre[2] + press * u[2]};
    EllipsoidCase c;
    c.a = ct::prepare(pa);
    c.b = ct::prepare(pb);
    const ct::ContactGeometry g = detector.detect(c.a, c.b);
    if (!g.touching) continue;
    const ct::Vec3 t = unit(rng);
    for (int k = 0; k < 3; ++k) c.warm[k] = g.normal[k] + 1e-7 * t[k];
    c.kin.x_i = pa.centre;
    c.kin.x_j = pb.centre;
    for (int k = 0; k < 3; ++k) {
      c.kin.v_i[k] = 1e-4 * (uni(rng) - 0.5);
      c.kin.omega_i[k] = 0.1 * (uni(rng) - 0.5);
    }
    c.kin.meff = spheres[0].meff;
    for (int k = 0; k < 3; ++k) c.h[k] = 0.0;
    ellipsoids.push_back(c);
  }

  double sink = 0.0;
  std::vector<double> hist(3 * static_cast<size_t>(n));
  auto reset = [&](const auto &cases) {
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) hist[3 * i + k] = cases[i].h[k];
  };

  reset(spheres);
  const double t_fused = best_ns_per_contact(n, repeats, [&]() {
    for (int i = 0; i < n; ++i) {
      const SphereCase &c = spheres[i];
      const ct::Vec3 d{c.xj[0] - c.xi[0], c.xj[1] - c.xi[1], c.xj[2] - c.xi[2]};
      ct::SpherePairForces f;
      if (ct::evaluate_sphere_pair(d, d[0] * d[0] + d[1] * d[1] + d[2] * d[2], c.ri, c.rj, c.vi, c.vj,
                                   c.wi, c.wj, c.meff, mc, options, dt, &hist[3 * i], true, f))
        sink += f.force_i[0] + f.torque_i[1];
    }
  });
  double t_sse2 = 0.0;
#ifdef FLUIDBED_SPHERE_PAIR_SSE2
  reset(spheres);
  t_sse2 = best_ns_per_contact(n, repeats, [&]() {
    for (int i = 0; i + 1 < n; i += 2) {
      ct::SpherePairBatch b;
      fill_lanes(b, &spheres[i], &hist[3 * i], mc);
      ct::SpherePairForces f[2];
      ct::evaluate_sphere_pairs_sse2(b, options, dt, f);
      sink += f[0].force_i[0] + f[1].torque_i[1];
    }
  });
#endif
  double t_avx2 = 0.0;
  if (ct::sphere_pairs_avx2_supported()) {
    reset(spheres);
    t_avx2 = best_ns_per_contact(n, repeats, [&]() {
      for (int i = 0; i + 3 < n; i += 4) {
        ct::SpherePairBatch4 b;
        fill_lanes(b, &spheres[i], &hist[3 * i], mc);
        ct::SpherePairForces f[4];
        ct::evaluate_sphere_pairs_avx2(b, options, dt, f);
        sink += f[0].force_i[0] + f[3].torque_i[1];
      }
    });
  }
  reset(spheres);
  const double t_general = best_ns_per_contact(n, repeats, [&]() {
    for (int i = 0; i < n; ++i) {
      const SphereCase &c = spheres[i];
      ct::ContactGeometry g;
      if (!ct::sphere_contact(c.xi, c.ri, c.xj, c.rj, g)) continue;
      ct::ContactKinematics kin;
      kin.x_i = c.xi;
      kin.x_j = c.xj;
      for (int k = 0; k < 3; ++k) {
        kin.v_i[k] = c.vi[k];
        kin.v_j[k] = c.vj[k];
        kin.omega_i[k] = c.wi[k];
        kin.omega_j[k] = c.wj[k];
      }
      kin.meff = c.meff;
      const ct::ContactForces f = ct::evaluate_contact(g, kin, mc, options, dt, &hist[3 * i], true);
      sink += f.force_i[0] + f.torque_i[1];
    }
  });
  reset(ellipsoids);
  detector.counters().reset();
  const double t_detect = best_ns_per_contact(n, repeats, [&]() {
    for (int i = 0; i < n; ++i) {
      ct::ContactGeometry g;
      detector.detect_into(ellipsoids[i].a, ellipsoids[i].b, &ellipsoids[i].warm, g);
      sink += g.overlap;
    }
  });
  // the same four at a time (AVX2 kernel; lanes it leaves go through the scalar detector)
  double t_batch = 0.0;
  long long batch_done = 0;
  if (ct::warm_batch_supported()) {
    t_batch = best_ns_per_contact(n, repeats, [&]() {
      for (int i = 0; i + 3 < n; i += 4) {
        ct::WarmDetectionBatch b;
        for (int l = 0; l < 4; ++l) {
          b.a[l] = &ellipsoids[i + l].a;
          b.b[l] = &ellipsoids[i + l].b;
          b.warm[l] = ellipsoids[i + l].warm;
        }
        ct::ContactGeometry g[4];
        const unsigned done = ct::detect_warm_batch(b, 4, detector.settings(), detector.counters(), g);
        for (int l = 0; l < 4; ++l) {
          if (!(done & (1u << l))) detector.detect_into(ellipsoids[i + l].a, ellipsoids[i + l].b, &ellipsoids[i + l].warm, g[l]);
          else ++batch_done;
          sink += g[l].overlap;
        }
      }
    });
  }
  const double t_ellipsoid = best_ns_per_contact(n, repeats, [&]() {
    for (int i = 0; i < n; ++i) {
      EllipsoidCase &c = ellipsoids[i];
      ct::ContactGeometry g;
      detector.detect_into(c.a, c.b, &c.warm, g);
      if (!g.touching) continue;
      const ct::ContactForces f = ct::evaluate_contact(g, c.kin, mc, options, dt, &hist[3 * i], true);
      sink += f.force_i[0] + f.torque_i[1];
    }
  });
  std::printf("contacts %d, best of %d repeats, ns per contact:\n", n, repeats);
  std::printf("  spheres, fused kernel (sphere_pair.h)          %7.1f\n", t_fused);
  std::printf("  spheres, SSE2 kernel, two contacts at once     %7.1f\n", t_sse2);
  std::printf("  spheres, AVX2 kernel, four contacts at once    %7.1f\n", t_avx2);
  std::printf("  spheres, closed form + general model           %7.1f\n", t_general);
  std::printf("  spheroids AR 0.5/2, warm-started detection     %7.1f\n", t_detect);
  std::printf("  spheroids AR 0.5/2, detection, 4 lanes (AVX2)  %7.1f  (%.3f of the lanes in the batch)\n", t_batch,
              double(batch_done) / double(repeats) / double(n));
  std::printf("  spheroids AR 0.5/2, detection + general model  %7.1f\n", t_ellipsoid);
  std::printf("  ratio spheroid contact / fused sphere contact  %7.2f\n", t_ellipsoid / t_fused);
  std::printf("  Newton iterations per detection %.3f  (checksum %g)\n",
              double(detector.counters().iterations) / double(detector.counters().newton_runs), sink);
  return 0;
}
