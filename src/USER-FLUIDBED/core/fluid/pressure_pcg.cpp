// Deflated preconditioned conjugate gradients of the pressure system; see pressure_pcg.h and, for the parallel
// design, fluid_solver.h.
#include "pressure_pcg.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace fluidbed::fluid {

bool thin_cell_box(const CellBox &box)
{
  std::array<std::size_t, 3> e;
  for (int d = 0; d < 3; d++) e[d] = std::size_t(std::max(0, box.hi[d] - box.lo[d]));
  std::sort(e.begin(), e.end());
  return e[0] * e[1] <= kAutoCholeskyBand;
}

Preconditioner resolve_preconditioner(Preconditioner p, const CellBox &owned)
{
  if (p != Preconditioner::Auto) return p;
  return thin_cell_box(owned) ? Preconditioner::Cholesky : Preconditioner::IncompleteCholesky;
}

// the matrix and its preconditioner, kept between steps: the sparsity pattern never changes, so its
// analysis (the fill-reducing ordering of the Cholesky factor) is done once
struct PressurePcg::State {
  using Matrix = Eigen::SparseMatrix<double>;
  std::shared_ptr<HaloExchange> halo;
  std::vector<std::size_t> owned;  // the block's owned cells (ext-box indices), row order
  Preconditioner kind = Preconditioner::Jacobi;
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
  bool use_ic = false, use_ldlt = false;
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
  Eigen::VectorXd s;  // W^T v (restrict_to_coarse)

  int rows() const { return int(owned.size()); }
  // out = A v; on several ranks with one narrow ghost exchange (collective)
  void matvec(const Eigen::VectorXd &v, Eigen::VectorXd &out);
  // out = M^-1 res
  void precondition(const Eigen::VectorXd &res, Eigen::VectorXd &out);
  // s[0..K) = W^T v (reduced; with one extra slot for a dot product reduced with it; collective)
  void restrict_to_coarse(const Eigen::VectorXd &v, double extra);
  // v -= A W c
  void subtract_aw(const Eigen::VectorXd &c, Eigen::VectorXd &v) const;
  // (a1, b1) and (a2, b2), reduced together (collective)
  void dot2(const Eigen::VectorXd &a1, const Eigen::VectorXd &b1, const Eigen::VectorXd &a2,
            const Eigen::VectorXd &b2, double out[2]);
  // The iterations on A x = b from the warm start x until (r, r) < threshold or maxiter iterations; return
  // the iterations and leave the last (r, r) in rr (collective).
  int cg(const Eigen::VectorXd &b, Eigen::VectorXd &x, double threshold, int maxiter, double &rr);
  int deflated_cg(const Eigen::VectorXd &b, Eigen::VectorXd &x, double threshold, int maxiter, double &rr);
};

PressurePcg::PressurePcg(const Block &blk, std::shared_ptr<HaloExchange> halo, Preconditioner kind,
                         int deflation) :
    st_(std::make_unique<State>())
{
  State &pc = *st_;
  pc.halo = std::move(halo);
  pc.owned = blk.owned_cells();
  pc.kind = kind;
  HaloExchange &hx = *pc.halo;
  const std::vector<std::size_t> &owned = pc.owned;
  const int n = int(owned.size());
  pc.column = owned_rows_of_ext_cells(blk);
  pc.A.resize(n, n);
  pc.ghost_work.assign(blk.size(), 0.0);
  // coarse space: slabs of z-layers of every rank's block, numbered rank by rank
  const int nr = hx.nranks();
  const bool exact = nr == 1 && kind == Preconditioner::Cholesky;
  const int per_rank = (deflation <= 0 || exact) ? 0 : std::max(1, std::min(deflation, kMaxCoarse / nr));
  const int nzo = blk.owned().hi[2] - blk.owned().lo[2];
  const int myslabs = n > 0 ? std::min(per_rank, nzo) : 0;
  std::vector<double> counts(nr, 0.0);
  counts[hx.rank()] = myslabs;
  hx.sum(counts.data(), nr);
  int offset = 0;
  for (int r = 0; r < hx.rank(); r++) offset += int(counts[r]);
  pc.ncoarse = 0;
  for (int r = 0; r < nr; r++) pc.ncoarse += int(counts[r]);
  std::vector<double> gid(blk.size(), -1.0);
  for (int m = 0; m < n && myslabs > 0; m++) {
    int ijk[3];
    blk.coords(owned[m], ijk);
    gid[owned[m]] = offset + (long(ijk[2] - blk.owned().lo[2]) * myslabs) / nzo;
  }
  hx.forward({&gid});
  pc.group.assign(blk.size(), -1);
  for (std::size_t c = 0; c < blk.size(); c++) pc.group[c] = int(gid[c]);
}

PressurePcg::~PressurePcg() = default;

std::string PressurePcg::describe() const
{
  const State &pc = *st_;
  std::string p = pc.kind == Preconditioner::Cholesky             ? "exact Cholesky"
                  : pc.kind == Preconditioner::IncompleteCholesky ? "incomplete Cholesky"
                                                                  : "Jacobi";
  std::string s = "conjugate gradients (Eigen), " + p + " blocks";
  if (pc.ncoarse) s += ", " + std::to_string(pc.ncoarse) + " deflation vectors";
  return s;
}

int PressurePcg::row_of(std::size_t c) const { return st_->column[c]; }

void PressurePcg::begin_assembly()
{
  State &pc = *st_;
  const int K = pc.ncoarse;
  pc.triplets.clear();
  pc.remote.clear();
  pc.diag.resize(int(pc.owned.size()));
  pc.aw.clear();       // rows of A W: (row, coarse index, value)
  pc.E.setZero(K, K);  // W^T A W, this rank's rows
}

void PressurePcg::add_coupling(int row, std::size_t c, double coef)
{
  State &pc = *st_;
  const int col = pc.column[c];
  if (col >= 0) pc.triplets.emplace_back(row, col, -coef);
  else pc.remote.push_back({row, c, coef});
  if (pc.ncoarse) {
    pc.aw.push_back({row, pc.group[c], -coef});
    pc.E(pc.group[pc.owned[row]], pc.group[c]) -= coef;
  }
}

void PressurePcg::set_diagonal(int row, double diag)
{
  State &pc = *st_;
  pc.triplets.emplace_back(row, row, diag);
  pc.diag[row] = diag;
  if (pc.ncoarse) {
    const int gc = pc.group[pc.owned[row]];
    pc.aw.push_back({row, gc, diag});
    pc.E(gc, gc) += diag;
  }
}

void PressurePcg::factorize()
{
  State &pc = *st_;
  HaloExchange &hx = *pc.halo;
  const int n = int(pc.owned.size());
  const int K = pc.ncoarse;
  pc.A.setFromTriplets(pc.triplets.begin(), pc.triplets.end());
  pc.use_ic = pc.kind == Preconditioner::IncompleteCholesky && n > 0;
  pc.use_ldlt = pc.kind == Preconditioner::Cholesky && n > 0;
  double bad = 0.0;
  if (pc.use_ic) {
    if (!pc.analysed) {
      pc.ic.analyzePattern(pc.A);
      pc.analysed = true;
    }
    pc.ic.factorize(pc.A);
    if (pc.ic.info() != Eigen::Success) bad = 1.0;
  } else if (pc.use_ldlt) {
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
}

void PressurePcg::State::matvec(const Eigen::VectorXd &v, Eigen::VectorXd &out)
{
  const int n = rows();
  out = A * v;
  if (halo->nranks() <= 1) return;
  for (int m = 0; m < n; m++) ghost_work[owned[m]] = v[m];
  halo->forward({&ghost_work});
  for (const auto &e : remote) out[e.row] -= e.coef * ghost_work[e.ghost];
}

void PressurePcg::State::precondition(const Eigen::VectorXd &res, Eigen::VectorXd &out)
{
  if (use_ic) out = ic.solve(res);
  else if (use_ldlt) out = ldlt.solve(res);
  else if (rows() > 0) out = res.cwiseQuotient(diag);
}

void PressurePcg::State::restrict_to_coarse(const Eigen::VectorXd &v, double extra)
{
  const int n = rows(), K = ncoarse;
  s.setZero();
  for (int m = 0; m < n; m++) s[group[owned[m]]] += v[m];
  s[K] = extra;
  halo->sum(s.data(), K + 1);
}

void PressurePcg::State::subtract_aw(const Eigen::VectorXd &c, Eigen::VectorXd &v) const
{
  for (const auto &e : aw) v[e.row] -= e.value * c[e.col];
}

void PressurePcg::State::dot2(const Eigen::VectorXd &a1, const Eigen::VectorXd &b1, const Eigen::VectorXd &a2,
                              const Eigen::VectorXd &b2, double out[2])
{
  const int n = rows();
  out[0] = n ? a1.dot(b1) : 0.0;
  out[1] = n ? a2.dot(b2) : 0.0;
  halo->sum(out, 2);
}

int PressurePcg::State::cg(const Eigen::VectorXd &b, Eigen::VectorXd &x, double threshold, int maxiter, double &rr)
{
  // preconditioned CG
  HaloExchange &hx = *halo;
  const int n = rows();
  Eigen::VectorXd r(n), z(n), dir(n), q(n);
  double rr_rz[2] = {0.0, 0.0};
  int it = 0;
  matvec(x, q);
  r = b - q;
  precondition(r, z);
  dot2(r, r, r, z, rr_rz);
  dir = z;
  while (rr_rz[0] >= threshold && it < maxiter) {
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
  rr = rr_rz[0];
  return it;
}

int PressurePcg::State::deflated_cg(const Eigen::VectorXd &b, Eigen::VectorXd &x, double threshold, int maxiter,
                                    double &rr)
{
  // deflated PCG, "A-DEF2" of Tang et al. 2009 (the variant robust to rounding): start from
  // x = Q b + P^T x_warm, so that W^T r = 0, and precondition with y = P^T M^-1 r + Q r
  // = z - W E^-1 W^T (A z - r), z = M^-1 r. A y follows from A z without a second product, and A p by
  // the recurrence of p, so one matrix-vector product per iteration.
  HaloExchange &hx = *halo;
  const int n = rows(), K = ncoarse;
  Eigen::VectorXd r(n), z(n), dir(n), q(n), t(n), cvec(K);
  double rr_rz[2] = {0.0, 0.0};
  int it = 0;
  matvec(x, q);
  t = b - q;
  restrict_to_coarse(t, 0.0);
  cvec = coarse.solve(s.head(K));
  for (int m = 0; m < n; m++) x[m] += cvec[group[owned[m]]];
  r = t;
  subtract_aw(cvec, r);  // r = b - A x
  Eigen::VectorXd ap(n), ay(n);
  double rho_old = 0.0;
  while (it < maxiter) {
    precondition(r, z);
    matvec(z, t);                                 // t = A z
    ay = t - r;
    restrict_to_coarse(ay, n ? r.squaredNorm() : 0.0);  // W^T (A z - r), and (r, r)
    rr_rz[0] = s[K];
    if (!(rr_rz[0] >= threshold)) break;          // converged (or NaN: caught by solve)
    cvec = coarse.solve(s.head(K));
    for (int m = 0; m < n; m++) z[m] -= cvec[group[owned[m]]];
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
  if (it == maxiter) rr_rz[0] = hx.sum(n ? r.squaredNorm() : 0.0);
  rr = rr_rz[0];
  return it;
}

PressurePcg::Result PressurePcg::solve(const std::vector<double> &bfield, std::vector<double> &p, double tol,
                                       int maxiter)
{
  State &pc = *st_;
  HaloExchange &hx = *pc.halo;
  const std::vector<std::size_t> &owned = pc.owned;
  const int n = pc.rows();
  Result result;
  Eigen::VectorXd b(n), x(n);
  pc.s.resize(pc.ncoarse + 1);
  for (int m = 0; m < n; m++) {
    b[m] = bfield[owned[m]];
    x[m] = p[owned[m]];
  }
  const double bnorm2 = hx.sum(n ? b.squaredNorm() : 0.0);
  if (bnorm2 == 0.0) {
    for (int m = 0; m < n; m++) p[owned[m]] = 0.0;
    return result;
  }
  const double threshold = tol * tol * bnorm2;
  double rr = 0.0;
  const int it = pc.ncoarse ? pc.deflated_cg(b, x, threshold, maxiter, rr) : pc.cg(b, x, threshold, maxiter, rr);
  if (!std::isfinite(rr) || hx.max((n && !x.allFinite()) ? 1.0 : 0.0) > 0.0)
    throw std::runtime_error("pressure solve diverged (NaN/Inf in the solution)");
  for (int m = 0; m < n; m++) p[owned[m]] = x[m];
  result.iterations = it;
  result.residual = std::sqrt(rr / bnorm2);
  result.converged = rr < threshold;
  return result;
}

}  // namespace fluidbed::fluid
