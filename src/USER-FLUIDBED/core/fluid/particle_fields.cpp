// Particle <-> grid transfer; see particle_fields.h.
#include "particle_fields.h"

#include "block.h"

#include <algorithm>

namespace fluidbed::fluid {

bool map_to_block(const Grid &g, const Block &b, const MappingParams &p, const double x[3], const double semi[3],
                  const double rot[9], std::vector<CellWeight> &out, std::size_t &bad_cell)
{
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
  out.eps = 0.0;
  for (int m = 0; m < 3; m++) out.u[m] = out.gradp[m] = 0.0;
  for (std::size_t k = 0; k < nw; k++) {
    const std::size_t c = w[k].cell;
    const double wk = w[k].w;
    out.eps += wk * eps[c];
    for (int m = 0; m < 3; m++) {
      out.u[m] += wk * u[m][c];
      out.gradp[m] += wk * gradp[m][c];
    }
  }
  // total pressure p = p_d + rho g (z_top - z): its gradient has the hydrostatic -rho g in z
  out.gradp[2] -= rho_g;
  out.mix.eps = out.eps;
  out.mix.species.clear();
  for (int sp = 0; sp < nspecies(); sp++) {
    double phi = 0.0, idv = 0.0, idp = 0.0;
    const double *P = phi_[sp].data(), *IV = invdv_[sp].data(), *IP = invdp_[sp].data();
    for (std::size_t k = 0; k < nw; k++) {
      const std::size_t c = w[k].cell;
      phi += w[k].w * P[c];
      idv += w[k].w * IV[c];
      idp += w[k].w * IP[c];
    }
    if (phi > 0.0) out.mix.species.push_back({phi, phi / idv, phi / idp});
  }
}

}  // namespace fluidbed::fluid
