// Locally averaged fluid solver; the equations, the discretisation and the parallel design are described in
// fluid_solver.h.
#include "fluid_solver.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fluidbed::fluid {

namespace {

enum class Side { Interior, Wall, Inlet, Outlet };

// type of the face of a cell at global coordinate q (along d) on side s (+1/-1)
Side side_of(const Grid &g, int d, int s, int q)
{
  const int nq = q + s;
  if ((nq >= 0 && nq < g.n[d]) || g.periodic[d]) return Side::Interior;
  if (d == 2) return s < 0 ? Side::Inlet : Side::Outlet;
  return Side::Wall;
}

}  // namespace

struct FluidSolver::PressureSolverCache {
  using Matrix = Eigen::SparseMatrix<double>;
  std::vector<int> column;  // per ext cell: compact index of its owned image on this rank, or -1
  Matrix A;                 // rows and columns of the owned cells (couplings to other ranks dropped)
  std::vector<Eigen::Triplet<double>> triplets;
  struct Remote {
    int row;
    std::size_t ghost;
    double coef;
  };
  std::vector<Remote> remote;  // couplings to cells owned by other ranks
  Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::NaturalOrdering<int>> ic;
  Eigen::SimplicialLDLT<Matrix, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt;
  Eigen::VectorXd diag;
  std::vector<double> ghost_work;  // ext-box vector for the matrix-vector product
  bool analysed = false;
  // deflation: coarse index of every ext cell (-1: none), rows of A W, E = W^T A W and its factor
  int ncoarse = 0;
  std::vector<int> group;
  struct Entry {
    int row, col;
    double value;
  };
  std::vector<Entry> aw;
  Eigen::MatrixXd E;
  Eigen::LLT<Eigen::MatrixXd> coarse;
};

FluidSolver::FluidSolver(const Grid &g, const FluidParams &p) :
    FluidSolver(Block::whole(g), p, nullptr)
{
}

FluidSolver::FluidSolver(const Block &b, const FluidParams &p, std::shared_ptr<HaloExchange> halo) :
    blk_(b), par_(p), halo_(std::move(halo))
{
  if (!(p.rho > 0.0)) throw std::invalid_argument("fluid density must be > 0");
  if (!(p.mu > 0.0)) throw std::invalid_argument("fluid viscosity must be > 0");
  if (!(p.eps_min > 0.0 && p.eps_min < 1.0)) throw std::invalid_argument("porosity floor must be in (0,1)");
  if (!(p.tol > 0.0)) throw std::invalid_argument("solver tolerance must be > 0");
  if (p.maxiter < 1) throw std::invalid_argument("solver iteration limit must be >= 1");
  if (!halo_) halo_ = std::make_shared<LocalHaloExchange>(blk_);
  init_fields();
}

void FluidSolver::init_fields()
{
  const std::size_t nc = blk_.size();
  eps.assign(nc, 1.0);
  eps_old.assign(nc, 1.0);
  p.assign(nc, 0.0);
  beta.assign(nc, 0.0);
  mu_t.assign(nc, 0.0);
  mu_wall.assign(nc, 0.0);
  inlet_grad_.assign(nc, 0.0);
  for (int d = 0; d < 3; d++) {
    u[d].assign(nc, 0.0);
    gradp[d].assign(nc, 0.0);
    source[d].assign(nc, 0.0);
    flux[d].assign(nc, 0.0);
  }
}

int FluidSolver::set_solids_volume(const std::vector<double> &solids_volume)
{
  if (solids_volume.size() != blk_.size()) throw std::invalid_argument("solids volume field has the wrong size");
  const double V = grid().cell_volume();
  int floored = 0;
  eps_old = eps;
  for (std::size_t c : blk_.owned_cells()) {
    double e = 1.0 - solids_volume[c] / V;
    if (e < par_.eps_min) {
      e = par_.eps_min;
      floored++;
    }
    eps[c] = std::min(e, 1.0);
  }
  halo_->forward({&eps}, true);
  return floored;
}

StepReport FluidSolver::step(double dt, double U0)
{
  if (!(dt > 0.0)) throw std::invalid_argument("fluid time step must be > 0");
  StepReport rep;
  const Grid &g = grid();
  const std::size_t nc = blk_.size();
  const std::vector<std::size_t> &owned = blk_.owned_cells();
  const double V = g.cell_volume();
  const double rho = par_.rho, mu = par_.mu;
  const std::size_t stride[3] = {blk_.stride(0), blk_.stride(1), blk_.stride(2)};
  HaloExchange &hx = *halo_;
  hx.forward({&beta, &mu_t});

  // ---- 1. predictor u* and D = eps/a, a = rho eps/dt + beta
  // u*, the explicit force density (sources, convection, viscous), a and D
  std::array<std::vector<double>, 3> &us = us_, &E = E_;
  std::vector<double> &a = a_, &D = D_;
  if (a.size() != nc) {
    for (auto *v : {&us[0], &us[1], &us[2], &E[0], &E[1], &E[2], &coef_[0], &coef_[1], &coef_[2], &Fstar_[0],
                    &Fstar_[1], &Fstar_[2], &a_, &D_, &coef_out_, &b_})
      v->assign(nc, 0.0);
  }
  for (std::size_t c : owned) {
    int ijk[3];
    blk_.coords(c, ijk);
    double rhs[3];
    for (int m = 0; m < 3; m++) rhs[m] = rho * eps_old[c] * u[m][c] / dt + source[m][c];
    const double u_in[3] = {0.0, 0.0, U0 / eps[c]}, u_plenum[3] = {0.0, 0.0, U0};
    for (int d = 0; d < 3; d++)
      for (int s = -1; s <= 1; s += 2) {
        const Side t = side_of(g, d, s, ijk[d]);
        const std::size_t nb = s > 0 ? c + stride[d] : c - stride[d];
        const double A = g.face_area(d), h = g.h[d];
        // outward volume flux (a wall's is zero; the outlet flux is stored on the cell's + face)
        double Fout = 0.0;
        if (t == Side::Inlet) Fout = -U0 * A;
        else if (t == Side::Interior) Fout = s > 0 ? flux[d][c] : -flux[d][nb];
        else if (t == Side::Outlet) Fout = flux[d][c];
        for (int m = 0; m < 3; m++) {
          // convection, first-order upwind: div(rho eps u u) as sum of rho F_out u_upwind
          double uup = u[m][c];
          // (the inflow carries the momentum of the plenum below the inlet: pure fluid at U0)
          if (Fout < 0.0) uup = (t == Side::Interior) ? u[m][nb] : (t == Side::Inlet ? u_plenum[m] : u[m][c]);
          const double conv = rho * Fout * uup;
          // viscous stress div(eps mu grad u)
          double visc = 0.0;
          if (t == Side::Interior) {
            const double muf = mu + 0.5 * (mu_t[c] + mu_t[nb]);
            visc = muf * 0.5 * (eps[c] + eps[nb]) * A / h * (u[m][nb] - u[m][c]);
          } else if (t == Side::Wall) {
            const double muw = mu_wall[c] > 0.0 ? mu_wall[c] : mu + mu_t[c];
            visc = muw * eps[c] * A / (0.5 * h) * (0.0 - u[m][c]);
          } else if (t == Side::Inlet) {
            visc = (mu + mu_t[c]) * eps[c] * A / (0.5 * h) * (u_in[m] - u[m][c]);
          }
          rhs[m] += (visc - conv) / V;
        }
      }
    a[c] = rho * eps[c] / dt + beta[c];
    D[c] = eps[c] / a[c];
    for (int m = 0; m < 3; m++) {
      us[m][c] = rhs[m] / a[c];
      E[m][c] = rhs[m] - rho * eps_old[c] * u[m][c] / dt;
    }
  }
  hx.forward({&E[0], &E[1], &E[2]});

  // ---- 2. face coefficients and pressure-free fluxes of the + faces from the face momentum balance
  std::array<std::vector<double>, 3> &coef = coef_, &Fstar = Fstar_;
  std::vector<double> &coef_out = coef_out_, &b = b_;
  for (std::size_t c : owned) {
    int ijk[3];
    blk_.coords(c, ijk);
    for (int d = 0; d < 3; d++) {
      const Side t = side_of(g, d, +1, ijk[d]);
      const std::size_t nb = c + stride[d];
      const double A = g.face_area(d), h = g.h[d];
      if (t == Side::Interior) {
        // face momentum balance of the normal velocity (MAC-like): the porosity at the face is the mean of
        // the two cells, the transient term uses the face's own old velocity, the explicit forces are
        // interpolated. It is dt-independent in the steady state (beta_f u_f = -eps_f dp/dn) and keeps a
        // porosity jump (the top of a bed) free of overshoots. The implicit drag of the face,
        // beta_f = eps_f (beta_a/eps_a + beta_b/eps_b)/2, is the one for which the drag of all face
        // balances, sum_f beta_f u_f V with u_f = F_f/(eps_f A), equals the drag the particles feel from
        // the cell velocities u_c = (F_- + F_+)/(2 eps_c A), sum_c beta_c u_c V: the fluid loses exactly
        // the momentum the particles gain, also across a porosity jump. (With the plain mean of beta a
        // bed a few cells tall lost ~15% of its frictional pressure drop.)
        const double ef = 0.5 * (eps[c] + eps[nb]);
        const double ef_old = 0.5 * (eps_old[c] + eps_old[nb]);
        const double uf_old = have_old_flux_ ? flux[d][c] / (ef_old * A) : 0.5 * (u[d][c] + u[d][nb]);
        const double af = rho * ef / dt + ef * 0.5 * (beta[c] / eps[c] + beta[nb] / eps[nb]);
        const double ubar = (rho * ef_old * uf_old / dt + 0.5 * (E[d][c] + E[d][nb])) / af;
        coef[d][c] = ef * (ef / af) * A / h;
        Fstar[d][c] = ef * ubar * A;
      } else if (t == Side::Outlet) {
        coef_out[c] = eps[c] * D[c] * A / (0.5 * h);
        Fstar[d][c] = eps[c] * us[d][c] * A;
      }
    }
  }
  hx.forward({&coef[0], &coef[1], &coef[2], &Fstar[0], &Fstar[1], &Fstar[2]});
  // right-hand side b_c = sum_minus Fstar - sum_plus Fstar - V (eps - eps_old)/dt (inlet flux U0 A enters)
  for (std::size_t c : owned) {
    int ijk[3];
    blk_.coords(c, ijk);
    double bc = -V * (eps[c] - eps_old[c]) / dt;
    for (int d = 0; d < 3; d++) {
      Side t = side_of(g, d, +1, ijk[d]);
      if (t == Side::Interior || t == Side::Outlet) bc -= Fstar[d][c];
      t = side_of(g, d, -1, ijk[d]);
      if (t == Side::Interior) bc += Fstar[d][c - stride[d]];
      else if (t == Side::Inlet) bc += U0 * g.face_area(d);
    }
    b[c] = bc;
  }
  solve_pressure(coef, coef_out, b, rep);
  hx.forward({&p});

  // ---- 3. fluxes, face and cell pressure gradients, corrected velocities
  for (std::size_t c : owned) {
    int ijk[3];
    blk_.coords(c, ijk);
    for (int d = 0; d < 3; d++) {
      double gsum = 0.0;
      for (int s = -1; s <= 1; s += 2) {
        const Side t = side_of(g, d, s, ijk[d]);
        const std::size_t nb = s > 0 ? c + stride[d] : c - stride[d];
        const double h = g.h[d];
        double gf = 0.0;  // face gradient of p_d in +d
        if (t == Side::Interior) {
          gf = s * (p[nb] - p[c]) / h;
          if (s > 0) flux[d][c] = Fstar[d][c] - coef[d][c] * (p[nb] - p[c]);
        } else if (t == Side::Outlet) {
          gf = (0.0 - p[c]) / (0.5 * h);
          flux[d][c] = Fstar[d][c] - coef_out[c] * (0.0 - p[c]);
        } else {
          // prescribed normal velocity (wall 0, inlet U0/eps): the face gradient consistent with the
          // face momentum balance u_f = u*_f - D grad p
          const double uf = (t == Side::Inlet) ? U0 / eps[c] : 0.0;
          const double uf_old = (t == Side::Inlet) ? U0 / eps_old[c] : 0.0;
          const double ubar = (rho * eps_old[c] * uf_old / dt + E[d][c]) / a[c];
          gf = (ubar - uf) / D[c];
          if (s > 0) flux[d][c] = 0.0;  // a wall's + face
          if (t == Side::Inlet) inlet_grad_[c] = gf;
        }
        gsum += gf;
      }
      gradp[d][c] = 0.5 * gsum;
    }
  }
  hx.forward({&flux[0], &flux[1], &flux[2]});
  // flux through the - face of owned cell c along d
  auto minus_flux = [&](std::size_t c, const int ijk[3], int d) {
    const Side t = side_of(g, d, -1, ijk[d]);
    if (t == Side::Interior) return flux[d][c - stride[d]];
    return t == Side::Inlet ? U0 * g.face_area(d) : 0.0;
  };
  // cell velocities reconstructed from the face fluxes (mean superficial velocity of the two faces along each
  // direction, over the cell porosity).
  // Correcting u* with the averaged cell gradient instead admits an odd-even velocity/pressure mode that a
  // porosity jump (the top of a bed) excites; the reconstruction is free of it and keeps u consistent with
  // the fluxes that satisfy continuity.
  for (std::size_t c : owned) {
    int ijk[3];
    blk_.coords(c, ijk);
    for (int d = 0; d < 3; d++)
      u[d][c] = 0.5 * (flux[d][c] + minus_flux(c, ijk, d)) / (g.face_area(d) * eps[c]);
  }
  have_old_flux_ = true;
  hx.forward({&u[0], &u[1], &u[2], &gradp[0], &gradp[1], &gradp[2], &p}, true);

  // ---- diagnostics
  const double Az = g.face_area(2);
  double mx[3] = {0.0, 0.0, 0.0};  // continuity, cfl, non-finite flag
  double outflow = 0.0;
  for (std::size_t c : owned) {
    int ijk[3];
    blk_.coords(c, ijk);
    double div = V * (eps[c] - eps_old[c]) / dt, cfl = 0.0;
    for (int d = 0; d < 3; d++) {
      div += flux[d][c] - minus_flux(c, ijk, d);
      cfl += std::fabs(u[d][c]) * dt / g.h[d];
    }
    mx[0] = std::max(mx[0], std::fabs(div) / Az);
    mx[1] = std::max(mx[1], cfl);
    if (ijk[2] == g.n[2] - 1) outflow += flux[2][c];
    if (!std::isfinite(u[0][c] + u[1][c] + u[2][c] + p[c])) mx[2] = 1.0;
  }
  hx.max(mx, 3);
  if (mx[2] > 0.0) throw std::runtime_error("fluid solution is not finite (NaN/Inf)");
  rep.continuity = mx[0];
  rep.cfl = mx[1];
  rep.outflow = hx.sum(outflow);
  rep.inflow = U0 * Az * g.n[0] * g.n[1];
  return rep;
}

void FluidSolver::solve_pressure(const std::array<std::vector<double>, 3> &coef, const std::vector<double> &cout,
                                 const std::vector<double> &bfield, StepReport &rep)
{
  // The symmetric positive definite system (A p)_c = sum_f coef_f (p_c - p_nb) + coef_out p_c (7-point
  // stencil) of the owned rows, solved by deflated, preconditioned conjugate gradients warm-started from
  // the previous pressure (see fluid_solver.h for the parallel design).
  const Grid &g = grid();
  const std::vector<std::size_t> &owned = blk_.owned_cells();
  const int n = int(owned.size());
  const std::size_t stride[3] = {blk_.stride(0), blk_.stride(1), blk_.stride(2)};
  HaloExchange &hx = *halo_;
  if (!pcache_) {
    pcache_ = std::make_shared<PressureSolverCache>();
    PressureSolverCache &pc = *pcache_;
    pc.column.assign(blk_.size(), -1);
    for (int m = 0; m < n; m++) pc.column[owned[m]] = m;
    for (std::size_t c = 0; c < blk_.size(); c++) {
      int ijk[3], w[3];
      blk_.coords(c, ijk);
      bool ok = true;
      for (int d = 0; d < 3 && ok; d++) ok = (w[d] = blk_.wrap(d, ijk[d])) >= 0;
      if (ok && !blk_.owns(ijk[0], ijk[1], ijk[2]) && blk_.owns(w[0], w[1], w[2]))
        pc.column[c] = pc.column[blk_.local(w[0], w[1], w[2])];  // a periodic image of an owned cell
    }
    pc.A.resize(n, n);
    pc.ghost_work.assign(blk_.size(), 0.0);
    // coarse space: slabs of z-layers of every rank's block, numbered rank by rank
    const int nr = hx.nranks();
    const bool exact = nr == 1 && resolved_preconditioner() == Preconditioner::Cholesky;
    const int per_rank =
        (par_.deflation <= 0 || exact) ? 0 : std::max(1, std::min(par_.deflation, kMaxCoarse / nr));
    const int nzo = blk_.owned().hi[2] - blk_.owned().lo[2];
    const int myslabs = n > 0 ? std::min(per_rank, nzo) : 0;
    std::vector<double> counts(nr, 0.0);
    counts[hx.rank()] = myslabs;
    hx.sum(counts.data(), nr);
    int offset = 0;
    for (int r = 0; r < hx.rank(); r++) offset += int(counts[r]);
    pc.ncoarse = 0;
    for (int r = 0; r < nr; r++) pc.ncoarse += int(counts[r]);
    std::vector<double> gid(blk_.size(), -1.0);
    for (int m = 0; m < n && myslabs > 0; m++) {
      int ijk[3];
      blk_.coords(owned[m], ijk);
      gid[owned[m]] = offset + (long(ijk[2] - blk_.owned().lo[2]) * myslabs) / nzo;
    }
    hx.forward({&gid});
    pc.group.assign(blk_.size(), -1);
    for (std::size_t c = 0; c < blk_.size(); c++) pc.group[c] = int(gid[c]);
  }
  PressureSolverCache &pc = *pcache_;
  const int K = pc.ncoarse;
  pc.triplets.clear();
  pc.remote.clear();
  pc.diag.resize(n);
  pc.aw.clear();          // rows of A W: (row, coarse index, value)
  pc.E.setZero(K, K);     // W^T A W, this rank's rows
  for (int m = 0; m < n; m++) {
    const std::size_t c = owned[m];
    int ijk[3];
    blk_.coords(c, ijk);
    double diag = (ijk[2] == g.n[2] - 1) ? cout[c] : 0.0;
    const int gc = K ? pc.group[c] : -1;
    for (int d = 0; d < 3; d++)
      for (int s = -1; s <= 1; s += 2) {
        if (side_of(g, d, s, ijk[d]) != Side::Interior) continue;
        const std::size_t nb = s > 0 ? c + stride[d] : c - stride[d];
        const double cf = s > 0 ? coef[d][c] : coef[d][nb];
        diag += cf;
        const int col = pc.column[nb];
        if (col == m) {
          diag -= cf;  // a single periodic cell is its own neighbour: no coupling
          continue;
        }
        if (col >= 0) pc.triplets.emplace_back(m, col, -cf);
        else pc.remote.push_back({m, nb, cf});
        if (K) {
          pc.aw.push_back({m, pc.group[nb], -cf});
          pc.E(gc, pc.group[nb]) -= cf;
        }
      }
    pc.triplets.emplace_back(m, m, diag);
    pc.diag[m] = diag;
    if (K) {
      pc.aw.push_back({m, gc, diag});
      pc.E(gc, gc) += diag;
    }
  }
  pc.A.setFromTriplets(pc.triplets.begin(), pc.triplets.end());
  const bool distributed = hx.nranks() > 1;
  const Preconditioner kind = resolved_preconditioner();
  const bool use_ic = kind == Preconditioner::IncompleteCholesky && n > 0;
  const bool use_ldlt = kind == Preconditioner::Cholesky && n > 0;
  double bad = 0.0;
  if (use_ic) {
    if (!pc.analysed) {
      pc.ic.analyzePattern(pc.A);
      pc.analysed = true;
    }
    pc.ic.factorize(pc.A);
    if (pc.ic.info() != Eigen::Success) bad = 1.0;
  } else if (use_ldlt) {
    if (!pc.analysed) {
      pc.ldlt.analyzePattern(pc.A);
      pc.analysed = true;
    }
    pc.ldlt.factorize(pc.A);
    if (pc.ldlt.info() != Eigen::Success) bad = 1.0;
  }
  if (hx.max(bad) > 0.0) throw std::runtime_error("pressure preconditioner failed (matrix not SPD?)");
  if (K) {
    hx.sum(pc.E.data(), K * K);
    pc.coarse.compute(pc.E);
    if (pc.coarse.info() != Eigen::Success) throw std::runtime_error("pressure coarse matrix is not SPD");
  }

  Eigen::VectorXd b(n), x(n), r(n), z(n), dir(n), q(n), t(n);
  Eigen::VectorXd s(K + 1), cvec(K);
  for (int m = 0; m < n; m++) {
    b[m] = bfield[owned[m]];
    x[m] = p[owned[m]];
  }
  auto matvec = [&](const Eigen::VectorXd &v, Eigen::VectorXd &out) {
    out = pc.A * v;
    if (!distributed) return;
    for (int m = 0; m < n; m++) pc.ghost_work[owned[m]] = v[m];
    hx.forward({&pc.ghost_work});
    for (const auto &e : pc.remote) out[e.row] -= e.coef * pc.ghost_work[e.ghost];
  };
  auto precondition = [&](const Eigen::VectorXd &res, Eigen::VectorXd &out) {
    if (use_ic) out = pc.ic.solve(res);
    else if (use_ldlt) out = pc.ldlt.solve(res);
    else if (n > 0) out = res.cwiseQuotient(pc.diag);
  };
  // s[0..K) = W^T v (reduced; with one extra slot for a dot product reduced with it)
  auto restrict_to_coarse = [&](const Eigen::VectorXd &v, double extra) {
    s.setZero();
    for (int m = 0; m < n; m++) s[pc.group[owned[m]]] += v[m];
    s[K] = extra;
    hx.sum(s.data(), K + 1);
  };
  auto subtract_aw = [&](const Eigen::VectorXd &c, Eigen::VectorXd &v) {  // v -= A W c
    for (const auto &e : pc.aw) v[e.row] -= e.value * c[e.col];
  };
  auto dot2 = [&](const Eigen::VectorXd &a1, const Eigen::VectorXd &b1, const Eigen::VectorXd &a2,
                  const Eigen::VectorXd &b2, double out[2]) {
    out[0] = n ? a1.dot(b1) : 0.0;
    out[1] = n ? a2.dot(b2) : 0.0;
    hx.sum(out, 2);
  };
  const double bnorm2 = hx.sum(n ? b.squaredNorm() : 0.0);
  if (bnorm2 == 0.0) {
    for (int m = 0; m < n; m++) p[owned[m]] = 0.0;
    rep.iterations = 0;
    rep.residual = 0.0;
    return;
  }
  const double threshold = par_.tol * par_.tol * bnorm2;
  double rr_rz[2] = {0.0, 0.0};
  int it = 0;
  if (!K) {
    // preconditioned CG
    matvec(x, q);
    r = b - q;
    precondition(r, z);
    dot2(r, r, r, z, rr_rz);
    dir = z;
    while (rr_rz[0] >= threshold && it < par_.maxiter) {
      matvec(dir, q);
      const double dq = hx.sum(n ? dir.dot(q) : 0.0);
      const double alpha = rr_rz[1] / dq;
      x += alpha * dir;
      r -= alpha * q;
      precondition(r, z);
      const double rz_old = rr_rz[1];
      dot2(r, r, r, z, rr_rz);
      it++;
      if (!std::isfinite(rr_rz[0])) break;
      dir = z + (rr_rz[1] / rz_old) * dir;
    }
  } else {
    // deflated PCG, "A-DEF2" of Tang et al. 2009 (the variant robust to rounding): start from
    // x = Q b + P^T x_warm, so that W^T r = 0, and precondition with y = P^T M^-1 r + Q r
    // = z - W E^-1 W^T (A z - r), z = M^-1 r. A y follows from A z without a second product, and A p by
    // the recurrence of p, so one matrix-vector product per iteration.
    matvec(x, q);
    t = b - q;
    restrict_to_coarse(t, 0.0);
    cvec = pc.coarse.solve(s.head(K));
    for (int m = 0; m < n; m++) x[m] += cvec[pc.group[owned[m]]];
    r = t;
    subtract_aw(cvec, r);  // r = b - A x
    Eigen::VectorXd ap(n), ay(n);
    double rho_old = 0.0;
    while (it < par_.maxiter) {
      precondition(r, z);
      matvec(z, t);                                 // t = A z
      ay = t - r;
      restrict_to_coarse(ay, n ? r.squaredNorm() : 0.0);  // W^T (A z - r), and (r, r)
      rr_rz[0] = s[K];
      if (!(rr_rz[0] >= threshold)) break;          // converged (or NaN: caught below)
      cvec = pc.coarse.solve(s.head(K));
      for (int m = 0; m < n; m++) z[m] -= cvec[pc.group[owned[m]]];
      ay = t;
      subtract_aw(cvec, ay);                        // A y = A z - A W c
      const double rho = hx.sum(n ? r.dot(z) : 0.0);
      if (it == 0) {
        dir = z;
        ap = ay;
      } else {
        const double beta = rho / rho_old;
        dir = z + beta * dir;
        ap = ay + beta * ap;
      }
      rho_old = rho;
      const double pap = hx.sum(n ? dir.dot(ap) : 0.0);
      const double alpha = rho / pap;
      x += alpha * dir;
      r -= alpha * ap;
      it++;
    }
    if (it == par_.maxiter) rr_rz[0] = hx.sum(n ? r.squaredNorm() : 0.0);
  }
  if (!std::isfinite(rr_rz[0]) || hx.max((n && !x.allFinite()) ? 1.0 : 0.0) > 0.0)
    throw std::runtime_error("pressure solve diverged (NaN/Inf in the solution)");
  for (int m = 0; m < n; m++) p[owned[m]] = x[m];
  rep.iterations = it;
  rep.residual = std::sqrt(rr_rz[0] / bnorm2);
  rep.converged = rr_rz[0] < threshold;
}

Preconditioner FluidSolver::resolved_preconditioner() const
{
  if (par_.precond != Preconditioner::Auto) return par_.precond;
  std::array<std::size_t, 3> e;
  for (int d = 0; d < 3; d++) e[d] = std::size_t(std::max(0, blk_.owned().hi[d] - blk_.owned().lo[d]));
  std::sort(e.begin(), e.end());
  return e[0] * e[1] <= kAutoCholeskyBand ? Preconditioner::Cholesky : Preconditioner::IncompleteCholesky;
}

double FluidSolver::inlet_dynamic_pressure() const
{
  double s = 0.0;
  for (std::size_t c : blk_.owned_cells()) {
    int ijk[3];
    blk_.coords(c, ijk);
    if (ijk[2] == 0) s += p[c] - inlet_grad_[c] * 0.5 * grid().h[2];
  }
  return halo_->sum(s) / (double(grid().n[0]) * grid().n[1]);
}

std::vector<double> FluidSolver::layer_profiles() const
{
  const int nz = grid().n[2];
  std::vector<double> prof(3 * std::size_t(nz), 0.0);
  for (std::size_t c : blk_.owned_cells()) {
    int ijk[3];
    blk_.coords(c, ijk);
    double *row = &prof[3 * std::size_t(ijk[2])];
    row[0] += eps[c];
    row[1] += p[c];
    row[2] += eps[c] * u[2][c];
  }
  halo_->sum(prof.data(), int(prof.size()));
  const double nl = double(grid().n[0]) * grid().n[1];
  for (double &v : prof) v /= nl;
  return prof;
}

double FluidSolver::layer_pressure(int k) const
{
  return layer_profiles()[3 * std::size_t(k) + 1];
}

double FluidSolver::total(const std::vector<double> &f) const
{
  double s = 0.0;
  for (std::size_t c : blk_.owned_cells()) s += f[c];
  return halo_->sum(s);
}

std::vector<const std::vector<double> *> FluidSolver::state_fields() const
{
  // the fields a restart must restore, in file order (shared by pack_owned and unpack_global)
  std::vector<const std::vector<double> *> f = {&eps, &eps_old, &p, &inlet_grad_};
  for (int d = 0; d < 3; d++) {
    f.push_back(&u[d]);
    f.push_back(&gradp[d]);
    f.push_back(&flux[d]);
  }
  return f;
}

void FluidSolver::pack_owned(std::vector<double> &out) const
{
  const std::size_t no = blk_.nowned();
  out.resize(kStateFields * no);
  int f = 0;
  for (const std::vector<double> *v : state_fields()) blk_.pack_owned(*v, out.data() + no * f++);
}

void FluidSolver::unpack_global(const double *global, bool have_old_flux)
{
  const std::size_t nc = grid().ncells();
  int f = 0;
  for (const std::vector<double> *v : state_fields())
    blk_.extract(global + nc * f++, *const_cast<std::vector<double> *>(v));
  have_old_flux_ = have_old_flux;
}

}  // namespace fluidbed::fluid
