// Particle <-> grid transfer; see particle_fields.h.
#include "particle_fields.h"

#include "block.h"

#include <algorithm>

namespace fluidbed::fluid {

bool map_to_block(const Grid &g, const Block &b, const MappingParams &p, const double x[3], const double semi[3],
                  const double rot[9], std::vector<CellWeight> &out, std::size_t &bad_cell)
{
  if (p.kind == Mapping::Kernel) {
    // separable: the 1-D factors mapped to the block once per direction (not once per cell), then the
    // products in map_particle's order (z outermost): the same cells and weights as map_particle followed
    // by local_of_global per cell. A factor outside the block falls through to that general path, which
    // names the first cell outside.
    thread_local std::vector<std::pair<int, double>> w1[3];
    thread_local std::vector<int> u1[3];
    bool inside = true;
    for (int d = 0; d < 3 && inside; d++) {
      kernel_weights_1d(g, d, x[d], p.sigma, p.cutoff, w1[d]);
      u1[d].resize(w1[d].size());
      for (std::size_t k = 0; k < w1[d].size() && inside; k++) inside = b.local_coord(d, w1[d][k].first, u1[d][k]);
    }
    if (inside) {
      const std::size_t nx = w1[0].size();
      out.resize(nx * w1[1].size() * w1[2].size());
      thread_local std::vector<std::size_t> xoff;
      xoff.resize(nx);
      for (std::size_t kx = 0; kx < nx; kx++) xoff[kx] = std::size_t(u1[0][kx] - b.ext_lo(0));
      CellWeight *o = out.data();
      for (std::size_t kz = 0; kz < w1[2].size(); kz++)
        for (std::size_t ky = 0; ky < w1[1].size(); ky++) {
          const double wzy = w1[2][kz].second * w1[1][ky].second;
          const std::size_t row = b.local(b.ext_lo(0), u1[1][ky], u1[2][kz]);
          for (std::size_t kx = 0; kx < nx; kx++) *o++ = {row + xoff[kx], wzy * w1[0][kx].second};
        }
      return true;
    }
  }
  map_particle(g, p, x, semi, rot, out);
  for (auto &cw : out) {
    std::size_t local;
    if (!b.local_of_global(cw.cell, local)) {
      bad_cell = cw.cell;
      out.clear();
      return false;
    }
    cw.cell = local;
  }
  return true;
}

void ParticleFields::begin(std::size_t ncells, int nspecies, int nparticles)
{
  solids_.assign(ncells, 0.0);
  for (auto *v : {&phi_, &invdv_, &invdp_}) {
    v->resize(nspecies);
    for (auto &f : *v) f.assign(ncells, 0.0);
  }
  woff_.assign(nparticles + 1, 0);
  wlist_.clear();
  nparticles_ = nparticles;
  next_ = 0;
}

void ParticleFields::add(const DepositedParticle &p, const std::vector<CellWeight> &w)
{
  woff_[next_++] = int(wlist_.size());
  const int s = p.species;
  for (const auto &cw : w) {
    const double wv = cw.w * p.volume;
    solids_[cw.cell] += wv;
    phi_[s][cw.cell] += wv;
    invdv_[s][cw.cell] += wv / p.d_v;
    invdp_[s][cw.cell] += wv / p.d_p;
    wlist_.push_back(cw);
  }
}

void ParticleFields::skip()
{
  woff_[next_++] = int(wlist_.size());
}

void ParticleFields::finish()
{
  while (next_ < nparticles_) skip();
  woff_[nparticles_] = int(wlist_.size());
}

std::vector<std::vector<double> *> ParticleFields::fields()
{
  std::vector<std::vector<double> *> f{&solids_};
  for (int s = 0; s < nspecies(); s++) {
    f.push_back(&phi_[s]);
    f.push_back(&invdv_[s]);
    f.push_back(&invdp_[s]);
  }
  return f;
}

void ParticleFields::to_fractions(const std::vector<std::size_t> &cells, double cell_volume)
{
  for (int s = 0; s < nspecies(); s++)
    for (auto *v : {&phi_[s], &invdv_[s], &invdp_[s]})
      for (std::size_t c : cells) (*v)[c] /= cell_volume;
}

bool ParticleFields::weights(int i, const CellWeight *&w, std::size_t &n) const
{
  if (i < 0 || i >= nparticles_) return false;
  w = wlist_.data() + woff_[i];
  n = std::size_t(woff_[i + 1] - woff_[i]);
  return true;
}

void ParticleFields::clear()
{
  nparticles_ = next_ = 0;
  woff_.clear();
  wlist_.clear();
}

void ParticleFields::deposit_coefficients(int n, const double *K, const double *const *v, double cell_volume,
                                          std::vector<double> &beta,
                                          std::array<std::vector<double>, 3> &source) const
{
  std::fill(beta.begin(), beta.end(), 0.0);
  for (int m = 0; m < 3; m++) std::fill(source[m].begin(), source[m].end(), 0.0);
  n = std::min(n, nparticles_);
  for (int i = 0; i < n; i++)
    for (int k = woff_[i]; k < woff_[i + 1]; k++) {
      const std::size_t c = wlist_[k].cell;
      const double wk = wlist_[k].w * K[i] / cell_volume;
      beta[c] += wk;
      for (int m = 0; m < 3; m++) source[m][c] += wk * v[i][m];
    }
}

void ParticleFields::interpolate(const CellWeight *w, std::size_t nw, const std::vector<double> &eps,
                                 const std::array<std::vector<double>, 3> &u,
                                 const std::array<std::vector<double>, 3> &gradp, double rho_g, LocalFluid &out) const
{
  // one pass over the weights: the fluid fields and the species sums together (the sums in the same
  // order as separate passes would add them)
  constexpr int kMaxFusedSpecies = 4;
  const int ns = nspecies();
  double eps_sum = 0.0, usum[3] = {0.0, 0.0, 0.0}, gsum[3] = {0.0, 0.0, 0.0};
  double phi[kMaxFusedSpecies] = {}, idv[kMaxFusedSpecies] = {}, idp[kMaxFusedSpecies] = {};
  const bool fused = ns <= kMaxFusedSpecies;
  const double *E = eps.data(), *U0 = u[0].data(), *U1 = u[1].data(), *U2 = u[2].data();
  const double *G0 = gradp[0].data(), *G1 = gradp[1].data(), *G2 = gradp[2].data();
  for (std::size_t k = 0; k < nw; k++) {
    const std::size_t c = w[k].cell;
    const double wk = w[k].w;
    eps_sum += wk * E[c];
    usum[0] += wk * U0[c];
    gsum[0] += wk * G0[c];
    usum[1] += wk * U1[c];
    gsum[1] += wk * G1[c];
    usum[2] += wk * U2[c];
    gsum[2] += wk * G2[c];
    if (fused)
      for (int sp = 0; sp < ns; sp++) {
        phi[sp] += wk * phi_[sp][c];
        idv[sp] += wk * invdv_[sp][c];
        idp[sp] += wk * invdp_[sp][c];
      }
  }
  out.eps = eps_sum;
  for (int m = 0; m < 3; m++) {
    out.u[m] = usum[m];
    out.gradp[m] = gsum[m];
  }
  // total pressure p = p_d + rho g (z_top - z): its gradient has the hydrostatic -rho g in z
  out.gradp[2] -= rho_g;
  out.mix.eps = out.eps;
  out.mix.species.clear();
  for (int sp = 0; sp < ns; sp++) {
    double ph = 0.0, iv = 0.0, ip = 0.0;
    if (fused) {
      ph = phi[sp], iv = idv[sp], ip = idp[sp];
    } else {
      const double *P = phi_[sp].data(), *IV = invdv_[sp].data(), *IP = invdp_[sp].data();
      for (std::size_t k = 0; k < nw; k++) {
        const std::size_t c = w[k].cell;
        ph += w[k].w * P[c];
        iv += w[k].w * IV[c];
        ip += w[k].w * IP[c];
      }
    }
    if (ph > 0.0) out.mix.species.push_back({ph, ph / iv, ph / ip});
  }
}

}  // namespace fluidbed::fluid
