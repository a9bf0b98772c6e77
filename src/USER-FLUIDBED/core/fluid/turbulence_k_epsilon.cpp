// Standard k-epsilon model with wall functions; see turbulence_k_epsilon.h for the equations and sources.
#include "turbulence_k_epsilon.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fluidbed::fluid {

namespace {
constexpr double kTiny = 1e-14;
constexpr double kYStarLaminar = 11.225;  // log-law / viscous-sublayer switch (Launder & Spalding 1974)
}  // namespace

KEpsilon::KEpsilon(const Grid &g, const KEpsilonParams &p) : KEpsilon(Block::whole(g), p) {}

KEpsilon::KEpsilon(const Block &b, const KEpsilonParams &p) : blk_(b), par_(p)
{
  if (!(p.inlet_length > 0.0)) throw std::invalid_argument("k-epsilon: inlet length scale must be > 0");
  if (!(p.inlet_intensity > 0.0)) throw std::invalid_argument("k-epsilon: inlet intensity must be > 0");
  k.assign(b.size(), kTiny);
  e.assign(b.size(), kTiny);
  mut.assign(b.size(), 0.0);
}

void KEpsilon::initialise(double U)
{
  const double k0 = std::max(1.5 * std::pow(par_.inlet_intensity * U, 2), kTiny);
  const double e0 = std::max(std::pow(par_.C_mu, 0.75) * std::pow(k0, 1.5) / par_.inlet_length, kTiny);
  std::fill(k.begin(), k.end(), k0);
  std::fill(e.begin(), e.end(), e0);
}

void KEpsilon::step(FluidSolver &s, double dt, double U0)
{
  const Block &blk = s.block();
  if (blk.size() != k.size()) throw std::logic_error("k-epsilon: the fluid solver has another block");
  const Grid &g = blk.grid();
  const std::size_t nc = blk.size();
  const std::size_t stride[3] = {blk.stride(0), blk.stride(1), blk.stride(2)};
  const double V = g.cell_volume();
  const double rho = s.params().rho, mu = s.params().mu;
  const KEpsilonParams &P = par_;
  const double cmu25 = std::pow(P.C_mu, 0.25), cmu75 = std::pow(P.C_mu, 0.75);
  const double k_in = std::max(1.5 * std::pow(P.inlet_intensity * U0, 2), kTiny);
  const double e_in = std::max(cmu75 * std::pow(k_in, 1.5) / P.inlet_length, kTiny);

  // local index of the neighbour of owned cell c along d on side sd, or -1 at a non-periodic boundary
  auto nbr = [&](std::size_t c, const int ijk[3], int d, int sd) -> long {
    const int q = ijk[d] + sd;
    if ((q < 0 || q >= g.n[d]) && !g.periodic[d]) return -1;
    return long(sd > 0 ? c + stride[d] : c - stride[d]);
  };
  // volume flux through the face of c on side sd (in +d); faces are stored as the + face of their cell
  auto face_flux = [&](std::size_t c, int d, int sd) { return sd > 0 ? s.flux[d][c] : s.flux[d][c - stride[d]]; };

  std::vector<double> G(nc, 0.0), ewall(nc, -1.0);
  std::fill(s.mu_wall.begin(), s.mu_wall.end(), 0.0);
  for (std::size_t c : blk.owned_cells()) {
    int ijk[3];
    blk.coords(c, ijk);
    // velocity gradient du_m/dx_d by central differences (boundary values at the faces)
    double grad[3][3];
    for (int d = 0; d < 3; d++) {
      const long lo = nbr(c, ijk, d, -1), hi = nbr(c, ijk, d, +1);
      for (int m = 0; m < 3; m++) {
        double ulo, uhi, dlo = g.h[d], dhi = g.h[d];
        if (lo >= 0) ulo = s.u[m][lo];
        else if (d == 2) ulo = (m == 2) ? U0 / s.eps[c] : 0.0, dlo = 0.5 * g.h[d];  // inlet
        else ulo = 0.0, dlo = 0.5 * g.h[d];                                          // wall
        if (hi >= 0) uhi = s.u[m][hi];
        else if (d == 2) uhi = s.u[m][c], dhi = 0.5 * g.h[d];  // outlet: zero gradient
        else uhi = 0.0, dhi = 0.5 * g.h[d];                    // wall
        grad[m][d] = (uhi - ulo) / (dlo + dhi);
      }
    }
    double SS = 0.0;
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        const double sab = 0.5 * (grad[a][b] + grad[b][a]);
        SS += sab * sab;
      }
    G[c] = mut[c] * 2.0 * SS;
    // wall functions for the nearest wall of a wall-adjacent cell
    double yp = 0.0;
    int wd = -1;
    for (int d = 0; d < 2; d++)
      if (!g.periodic[d] && (ijk[d] == 0 || ijk[d] == g.n[d] - 1) && (wd < 0 || 0.5 * g.h[d] < yp)) {
        wd = d;
        yp = 0.5 * g.h[d];
      }
    if (wd >= 0) {
      double up2 = 0.0;
      for (int m = 0; m < 3; m++)
        if (m != wd) up2 += s.u[m][c] * s.u[m][c];
      const double up = std::sqrt(up2);
      const double ustar = cmu25 * std::sqrt(std::max(k[c], 0.0));
      const double ystar = rho * ustar * yp / mu;
      double muw = mu;
      if (ystar > kYStarLaminar) muw = rho * P.kappa * ustar * yp / std::log(P.E * ystar);
      s.mu_wall[c] = muw;
      const double tauw = muw * up / yp;
      G[c] = tauw * ustar / (P.kappa * yp);
      ewall[c] = std::max(cmu75 * std::pow(std::max(k[c], 0.0), 1.5) / (P.kappa * yp), kTiny);
    }
  }

  // transport: advective upwind form with the face fluxes, diffusion, implicit destruction
  std::vector<double> kn(k), en(e);
  double bad = 0.0;
  for (std::size_t c : blk.owned_cells()) {
    int ijk[3];
    blk.coords(c, ijk);
    double adv_k = 0.0, adv_e = 0.0, dif_k = 0.0, dif_e = 0.0;
    for (int d = 0; d < 3; d++)
      for (int sd = -1; sd <= 1; sd += 2) {
        const long nb = nbr(c, ijk, d, sd);
        const double A = g.face_area(d), h = g.h[d];
        double Fout, kb, eb, dist = h;
        if (nb >= 0) {
          Fout = sd * face_flux(c, d, sd);
          kb = k[nb];
          eb = e[nb];
        } else if (d == 2 && sd < 0) {  // inlet
          Fout = -U0 * A;
          kb = k_in;
          eb = e_in;
          dist = 0.5 * h;
        } else if (d == 2) {  // outlet: zero gradient
          Fout = face_flux(c, d, sd);
          kb = k[c];
          eb = e[c];
        } else {  // wall: no flux of k (e is fixed in wall cells)
          continue;
        }
        if (Fout < 0.0) {  // inflow through this face carries the upstream value
          adv_k += rho * Fout * (kb - k[c]);
          adv_e += rho * Fout * (eb - e[c]);
        }
        const double ef = nb >= 0 ? 0.5 * (s.eps[c] + s.eps[nb]) : s.eps[c];
        const double mtf = nb >= 0 ? 0.5 * (mut[c] + mut[nb]) : mut[c];
        dif_k += ef * (mu + mtf / P.sigma_k) * A / dist * (kb - k[c]);
        dif_e += ef * (mu + mtf / P.sigma_e) * A / dist * (eb - e[c]);
      }
    const double ep = s.eps[c];
    const double kc = std::max(k[c], kTiny), ec = std::max(e[c], kTiny);
    // rho eps dk/dt = -adv/V (adv holds rho F_in (k_b - k_c) < 0 terms) + dif/V + eps (G - rho e)
    kn[c] = (rho * ep * kc / dt - adv_k / V + dif_k / V + ep * G[c]) / (rho * ep / dt + ep * rho * ec / kc);
    if (ewall[c] > 0.0) {
      en[c] = ewall[c];
    } else {
      en[c] = (rho * ep * ec / dt - adv_e / V + dif_e / V + ep * P.C1 * G[c] * ec / kc) /
              (rho * ep / dt + ep * P.C2 * rho * ec / kc);
    }
    kn[c] = std::max(kn[c], kTiny);
    en[c] = std::max(en[c], kTiny);
    if (!std::isfinite(kn[c]) || !std::isfinite(en[c])) bad = 1.0;
  }
  if (s.halo().max(bad) > 0.0)
    throw std::runtime_error("k-epsilon: k or epsilon is not finite (reduce the fluid time step)");
  k.swap(kn);
  e.swap(en);
  for (std::size_t c : blk.owned_cells()) mut[c] = std::min(rho * P.C_mu * k[c] * k[c] / e[c], 1.0e5 * mu);
  s.halo().forward({&k, &e, &mut});
  s.mu_t = mut;
}

}  // namespace fluidbed::fluid
