// Locally averaged fluid solver; the equations, the discretisation and the parallel design are described in
// fluid_solver.h.
#include "fluid_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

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
// One fluid step (fluid_solver.h): 1. predictor, 2. face fluxes and the pressure system of the projection,
// 3. corrected fluxes and velocities, then the report.
StepReport FluidSolver::step(double dt, double U0)
{
  if (!(dt > 0.0)) throw std::invalid_argument("fluid time step must be > 0");
  StepReport rep;
  halo_->forward({&beta, &mu_t});
  const std::size_t nc = blk_.size();
  if (a_.size() != nc) {
    for (auto *v : {&us_[0], &us_[1], &us_[2], &E_[0], &E_[1], &E_[2], &coef_[0], &coef_[1], &coef_[2], &Fstar_[0],
                    &Fstar_[1], &Fstar_[2], &a_, &D_, &coef_out_, &b_})
      v->assign(nc, 0.0);
  }
  predictor(dt, U0);
  face_fluxes(dt);
  pressure_rhs(dt, U0);
  solve_pressure(rep);
  halo_->forward({&p});
  correct_fluxes(dt, U0);
  reconstruct_velocities(U0);
  have_old_flux_ = true;
  halo_->forward({&u[0], &u[1], &u[2], &gradp[0], &gradp[1], &gradp[2], &p}, true);
  diagnostics(dt, U0, rep);
  return rep;
}

// Step 1 (fluid_solver.h): the predictor of the momentum equation
//   d(rho eps u)/dt + div(rho eps u u) = -grad p - F_pf + div(eps tau) + rho eps g,
// with the drag implicit: (rho eps/dt + beta) u* = rho eps_old u^n/dt + S + explicit terms, the explicit
// terms first-order upwind convection and the viscous stress div(eps mu grad u). Sets u* (us_), the
// explicit force density E_ (sources, convection, viscous), a_ = rho eps/dt + beta and D_ = eps/a_; fills
// the ghosts of E_.
void FluidSolver::predictor(double dt, double U0)
{
  const Grid &g = grid();
  const double V = g.cell_volume();
  const double rho = par_.rho, mu = par_.mu;
  const std::size_t stride[3] = {blk_.stride(0), blk_.stride(1), blk_.stride(2)};
  std::array<std::vector<double>, 3> &us = us_, &E = E_;
  std::vector<double> &a = a_, &D = D_;
  const std::vector<std::size_t> &owned = blk_.owned_cells();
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
  halo_->forward({&E[0], &E[1], &E[2]});
}

// Step 2 (fluid_solver.h), the face momentum balance of the normal velocity: a_f = rho eps_f/dt + beta_f,
// beta_f = eps_f (beta_a/eps_a + beta_b/eps_b)/2, and the face fluxes F_f = eps_f (u*_f - D_f dp/dn) A_f,
// D_f = eps_f/a_f. Sets, per + face, the pressure-free flux Fstar_ = eps_f u*_f A_f and the coefficient
// coef_ = eps_f D_f A_f/h of the pressure difference (coef_out_ at the outlet); fills their ghosts.
void FluidSolver::face_fluxes(double dt)
{
  const Grid &g = grid();
  const double rho = par_.rho;
  const std::size_t stride[3] = {blk_.stride(0), blk_.stride(1), blk_.stride(2)};
  const std::array<std::vector<double>, 3> &us = us_, &E = E_;
  const std::vector<double> &D = D_;
  std::array<std::vector<double>, 3> &coef = coef_, &Fstar = Fstar_;
  std::vector<double> &coef_out = coef_out_;
  const std::vector<std::size_t> &owned = blk_.owned_cells();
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
  halo_->forward({&coef[0], &coef[1], &coef[2], &Fstar[0], &Fstar[1], &Fstar[2]});
}

// Right-hand side of the pressure system: the discrete continuity equation d(eps)/dt + div(eps u) = 0
// with the fluxes of step 2 inserted,
//   b_c = sum_minus Fstar - sum_plus Fstar - V (eps - eps_old)/dt  (the inlet flux U0 A enters).
void FluidSolver::pressure_rhs(double dt, double U0)
{
  const Grid &g = grid();
  const double V = g.cell_volume();
  const std::size_t stride[3] = {blk_.stride(0), blk_.stride(1), blk_.stride(2)};
  const std::array<std::vector<double>, 3> &Fstar = Fstar_;
  std::vector<double> &b = b_;
  const std::vector<std::size_t> &owned = blk_.owned_cells();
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
}

// The symmetric positive definite system (A p)_c = sum_f coef_f (p_c - p_nb) + coef_out p_c (7-point
// stencil) of the owned rows, from the face coefficients of step 2: assembled here, solved by the deflated
// PCG (pressure_pcg.h) warm-started from the previous pressure.
void FluidSolver::solve_pressure(StepReport &rep)
{
  prepare_pressure_solver();
  PressureSystemSolver &pcg = *pcg_;
  const Grid &g = grid();
  const std::vector<std::size_t> &owned = blk_.owned_cells();
  const int n = int(owned.size());
  const std::size_t stride[3] = {blk_.stride(0), blk_.stride(1), blk_.stride(2)};
  const std::array<std::vector<double>, 3> &coef = coef_;
  pcg.begin_assembly();
  for (int m = 0; m < n; m++) {
    const std::size_t c = owned[m];
    int ijk[3];
    blk_.coords(c, ijk);
    double diag = (ijk[2] == g.n[2] - 1) ? coef_out_[c] : 0.0;
    for (int d = 0; d < 3; d++)
      for (int s = -1; s <= 1; s += 2) {
        if (side_of(g, d, s, ijk[d]) != Side::Interior) continue;
        const std::size_t nb = s > 0 ? c + stride[d] : c - stride[d];
        const double cf = s > 0 ? coef[d][c] : coef[d][nb];
        diag += cf;
        if (pcg.row_of(nb) == m) {
          diag -= cf;  // a single periodic cell is its own neighbour: no coupling
          continue;
        }
        pcg.add_coupling(m, nb, cf);
      }
    pcg.set_diagonal(m, diag);
  }
  pcg.factorize();
  const PressureSolveResult res = pcg.solve(b_, p, par_.tol, par_.maxiter);
  rep.iterations = res.iterations;
  rep.residual = res.residual;
  rep.converged = res.converged;
}

// Step 3 (fluid_solver.h), the projection: the face fluxes F_f = Fstar_f - coef_f (p_nb - p_c) of the
// corrected face velocities u_f = u*_f - D_f dp/dn, the face gradients of p_d (at a wall or the inlet the
// gradient consistent with the face momentum balance and the prescribed normal velocity) and the cell
// gradient, the mean of the two face gradients, handed to the particles.
void FluidSolver::correct_fluxes(double dt, double U0)
{
  const Grid &g = grid();
  const double rho = par_.rho;
  const std::size_t stride[3] = {blk_.stride(0), blk_.stride(1), blk_.stride(2)};
  const std::array<std::vector<double>, 3> &E = E_, &coef = coef_, &Fstar = Fstar_;
  const std::vector<double> &a = a_, &D = D_, &coef_out = coef_out_;
  const std::vector<std::size_t> &owned = blk_.owned_cells();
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
  halo_->forward({&flux[0], &flux[1], &flux[2]});
}

// flux through the - face of owned cell c along d
double FluidSolver::minus_flux(std::size_t c, const int ijk[3], int d, double U0) const
{
  const Grid &g = grid();
  const Side t = side_of(g, d, -1, ijk[d]);
  if (t == Side::Interior) return flux[d][c - blk_.stride(d)];
  return t == Side::Inlet ? U0 * g.face_area(d) : 0.0;
}

// Step 3 (fluid_solver.h): cell velocities reconstructed from the face fluxes (mean superficial velocity of
// the two faces along each direction, over the cell porosity), u_c = (F_- + F_+)/(2 eps_c A).
// Correcting u* with the averaged cell gradient instead admits an odd-even velocity/pressure mode that a
// porosity jump (the top of a bed) excites; the reconstruction is free of it and keeps u consistent with
// the fluxes that satisfy continuity.
void FluidSolver::reconstruct_velocities(double U0)
{
  const Grid &g = grid();
  const std::vector<std::size_t> &owned = blk_.owned_cells();
  for (std::size_t c : owned) {
    int ijk[3];
    blk_.coords(c, ijk);
    for (int d = 0; d < 3; d++)
      u[d][c] = 0.5 * (flux[d][c] + minus_flux(c, ijk, d, U0)) / (g.face_area(d) * eps[c]);
  }
}

// The step report: the residual of the continuity equation, max |sum of outward fluxes + V d(eps)/dt| / A_z,
// the CFL number, the inflow and outflow; throws if the solution is not finite (collective).
void FluidSolver::diagnostics(double dt, double U0, StepReport &rep) const
{
  const Grid &g = grid();
  const double V = g.cell_volume();
  HaloExchange &hx = *halo_;
  const std::vector<std::size_t> &owned = blk_.owned_cells();
  const double Az = g.face_area(2);
  double mx[3] = {0.0, 0.0, 0.0};  // continuity, cfl, non-finite flag
  double outflow = 0.0;
  for (std::size_t c : owned) {
    int ijk[3];
    blk_.coords(c, ijk);
    double div = V * (eps[c] - eps_old[c]) / dt, cfl = 0.0;
    for (int d = 0; d < 3; d++) {
      div += flux[d][c] - minus_flux(c, ijk, d, U0);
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
}

std::string FluidSolver::prepare_pressure_solver()
{
  if (!pcg_) {
    if (backend_) pcg_ = backend_(blk_, halo_);
    else pcg_ = std::make_shared<PressurePcg>(blk_, halo_, resolved_preconditioner(), par_.deflation);
  }
  return pcg_->describe();
}

void FluidSolver::set_pressure_backend(PressureBackendFactory factory)
{
  backend_ = std::move(factory);
  pcg_.reset();
}

Preconditioner FluidSolver::resolved_preconditioner() const
{
  return resolve_preconditioner(par_.precond, blk_.owned());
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
