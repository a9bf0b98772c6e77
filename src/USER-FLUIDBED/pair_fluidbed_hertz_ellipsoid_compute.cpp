/* ----------------------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   pair fluidbed/hertz/ellipsoid: the force computation (per-atom kinematics, the pair loops of
   atom_style sphere and ellipsoid, and the forces of one contact). Settings, coefficients,
   initialisation, restart and outputs: pair_fluidbed_hertz_ellipsoid.cpp.

   compute() dispatches to the kernel templates, which are instantiated here, in the file that
   defines them (as before the split: the same translation unit holds the loops and their inlined
   helpers, FLUIDBED_ALWAYS_INLINE in the core/contact headers).
------------------------------------------------------------------------- */

#include "pair_fluidbed_hertz_ellipsoid.h"

#include "atom.h"
#include "atom_vec_ellipsoid.h"
#include "error.h"
#include "fix_fluidbed_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include "fluidbed_particle_geometry.h"

#include "contact/ellipsoid_contact_batch.h"
#include "contact/general_pair_avx2.h"
#include "contact/sphere_pair.h"
#include "contact/sphere_pair_avx2.h"
#include "contact/sphere_pair_sse2.h"

#include <chrono>
#include <type_traits>
#include <cmath>

using namespace LAMMPS_NS;
namespace ct = fluidbed::contact;

static const char *const STYLE = "pair fluidbed/hertz/ellipsoid";
/* ---------------------------------------------------------------------- */

void PairFluidbedHertzEllipsoid::update_per_atom_kinematics()
{
  const int nall = atom->nlocal + atom->nghost;
  if (nall > nmax_omega) {
    memory->destroy(omega);
    memory->destroy(bounding);
    memory->destroy(prepared_index);
    nmax_omega = atom->nmax;
    memory->create(omega, nmax_omega, 3, "pair:omega");
    memory->create(bounding, nmax_omega, "pair:bounding");
    memory->create(prepared_index, nmax_omega, "pair:prepared_index");
    // the references must survive a reallocation (grow copies them)
    memory->grow(x_reference, nmax_omega, 3, "pair:x_reference");
    memory->grow(q_reference, nmax_omega, 4, "pair:q_reference");
    memory->grow(motion, nmax_omega, "pair:motion");
  }
  // references: reset at every neighbour-list build (FixNeighHistory then drops the history of
  // all pairs apart, hence every stored margin); between builds the atoms (owned and ghost) keep
  // their indices. An atom count change without a build would make them inconsistent: then no
  // margins until the next build.
  const bool rebuilt = neighbor->ncalls != reference_build;
  if (rebuilt) {
    reference_build = neighbor->ncalls;
    reference_nall = nall;
    skip_valid = true;
  } else if (nall != reference_nall) {
    skip_valid = false;
  }
  double **x = atom->x;
  // spheres need only their radius (closed forms); the matrices of the others once per step
  prepared.clear();
  int *ellipsoid = atom->ellipsoid;
  for (int i = 0; i < nall; i++) {
    prepared_index[i] = -1;
    if (ellipsoid[i] < 0) {
      omega[i][0] = omega[i][1] = omega[i][2] = 0.0;
      bounding[i] = 0.0;
      motion[i] = 0.0;
      continue;
    }
    const AtomVecEllipsoid::Bonus &b = avec->bonus[ellipsoid[i]];
    const double *s = b.shape;
    bounding[i] = MAX(s[0], MAX(s[1], s[2]));
    const bool sphere = s[0] == s[1] && s[1] == s[2];
    // one rotation matrix per particle for omega and the detection's matrices
    double rot[9];
    if (sphere) {
      fluidbed_atoms::angular_velocity(b, atom->rmass[i], atom->angmom[i], omega[i]);
    } else {
      ct::rotation_matrix({b.quat[0], b.quat[1], b.quat[2], b.quat[3]}, rot);
      fluidbed_atoms::angular_velocity(b, atom->rmass[i], atom->angmom[i], rot, omega[i]);
    }
    if (rebuilt) {
      for (int k = 0; k < 3; k++) x_reference[i][k] = x[i][k];
      for (int k = 0; k < 4; k++) q_reference[i][k] = b.quat[k];
      motion[i] = 0.0;
    } else if (skip_valid) {
      // mu_i bounds the change of the atom's support function along any fixed direction since the
      // build (core/contact: motion_bound)
      const double *q = b.quat, *qr = q_reference[i];
      motion[i] = ct::motion_bound({x[i][0] - x_reference[i][0], x[i][1] - x_reference[i][1],
                                    x[i][2] - x_reference[i][2]},
                                   {q[0], q[1], q[2], q[3]}, {qr[0], qr[1], qr[2], qr[3]},
                                   bounding[i], sphere);
    }
    if (sphere) continue;
    prepared_index[i] = static_cast<int>(prepared.size());
    prepared.push_back(ct::prepare(fluidbed_atoms::pose(b, atom->x[i]), rot));
  }
}

/* ---------------------------------------------------------------------- */

void PairFluidbedHertzEllipsoid::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (neighbor->ago == 0) check_bounding_radii();
  // the tangential sub-model is a compile-time policy of the loops, picked here once
  ct::with_tangential(model.options().tangential, [&](auto tangential) {
    using T = decltype(tangential);
    (void) tangential;
    if (sphere_style) {  // radius and omega of the atoms are used as they are
      if (profile)
        compute_sphere_pairs<true, 2, T>();
      else if (simd && ct::sphere_pairs_avx2_supported())
        compute_sphere_pairs<false, 4, T>();
      else
        compute_sphere_pairs<false, 2, T>();
    } else {
      update_per_atom_kinematics();
      if (profile)
        compute_pairs<true, T>();
      else
        compute_pairs<false, T>();
    }
  });
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   the pair loop of atom_style sphere (all particles spheres): the fused sphere kernel on every
   pair within reach, the radii and omega of the atoms as they are; PROFILE times the kernel as
   force model (the closed-form geometry is part of it)
------------------------------------------------------------------------- */

template <bool PROFILE, int W, class Tangential> void PairFluidbedHertzEllipsoid::compute_sphere_pairs()
{
  const bool update_history = update->setupflag == 0;
  const double dt = update->dt;
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **om = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int ntypes1 = atom->ntypes + 1;
  const ct::ModelOptions &opts = model.options();

  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firsthistory = fix_history->firstvalue;
  const int stride = history_stride;
  const bool track = image_history != nullptr;

  double contacts = 0.0, model_time = 0.0;
  using Clock = std::chrono::steady_clock;

  // one contact with the scalar kernel (the pair is within reach; history zeroed if new)
  auto one_pair = [&](int i, int j, int jj, int *touch, double *history, double delx, double dely,
                      double delz, double rsq) {
    Clock::time_point t0;
    if (PROFILE) t0 = Clock::now();
    const double m_i = rmass[i], m_j = rmass[j];
    ct::SpherePairForces sf;
    const bool touching = ct::evaluate_sphere_pair<Tangential>(
        {-delx, -dely, -delz}, rsq, radius[i], radius[j], v[i], v[j], om[i], om[j],
        m_i * m_j / (m_i + m_j), constants[type[i] * ntypes1 + type[j]], opts, dt, history,
        update_history, sf);
    if (PROFILE) model_time += std::chrono::duration<double>(Clock::now() - t0).count();
    if (!touching) {  // only at |d| = r_i + r_j in floating point
      touch[jj] = 0;
      return;
    }
    touch[jj] = 1;
    contacts += (newton_pair || j < nlocal) ? 1.0 : 0.5;
    apply_contact(f, torque, i, j, sf.force_i, sf.torque_i, sf.torque_j, delx, dely, delz);
  };

#ifdef FLUIDBED_SPHERE_PAIR_SSE2
  // the thesis' default model (langston, contact-point levers) in batches of W contacts, SSE2 (W =
  // 2) or AVX2 (W = 4; core/contact/sphere_pair_simd_body.h: the same bits as the scalar kernel),
  // queued across atoms i and applied in loop order; a batch that it does not cover (a pair
  // without friction or exactly touching) runs through the scalar kernel
  const bool batched = !PROFILE && (simd || W == 2) && update_history &&
                       std::is_same<Tangential, ct::LangstonTangential>::value &&
                       opts.lever == ct::LeverConvention::ContactPoint;
  ct::SpherePairLanes<W> batch;
  int queued = 0, queued_i[W], queued_j[W], queued_jj[W];
  int *queued_touch[W];
  auto flush_batch = [&]() {
    if (queued == W && ct::lanes_usable(batch)) {
      ct::SpherePairForces out[W];
      if constexpr (W == 4)
        ct::evaluate_sphere_pairs_avx2(batch, opts, dt, out);
      else
        ct::evaluate_sphere_pairs_sse2(batch, opts, dt, out);
      for (int l = 0; l < W; l++) {
        const int j = queued_j[l];
        queued_touch[l][queued_jj[l]] = 1;
        contacts += (newton_pair || j < nlocal) ? 1.0 : 0.5;
        apply_contact(f, torque, queued_i[l], j, out[l].force_i, out[l].torque_i, out[l].torque_j,
                      -batch.dx[l], -batch.dy[l], -batch.dz[l]);
      }
    } else {
      for (int l = 0; l < queued; l++)
        one_pair(queued_i[l], queued_j[l], queued_jj[l], queued_touch[l], batch.h[l], -batch.dx[l],
                 -batch.dy[l], -batch.dz[l], batch.rsq[l]);
    }
    queued = 0;
  };
#endif

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double r_i = radius[i];
#ifdef FLUIDBED_SPHERE_PAIR_SSE2
    const ct::ModelConstants *constants_i = &constants[type[i] * ntypes1];
    const double m_i = rmass[i];
#endif
    const double xi0 = x[i][0], xi1 = x[i][1], xi2 = x[i][2];
    int *touch = firsttouch[i];
    double *allhistory = firsthistory[i];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double *history = &allhistory[stride * jj];
      const double delx = xi0 - x[j][0], dely = xi1 - x[j][1], delz = xi2 - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double reach = r_i + radius[j];
      if (rsq >= reach * reach) {
        if (touch[jj]) {
          touch[jj] = 0;
          history[0] = history[1] = history[2] = 0.0;
        }
        continue;
      }
      if (touch[jj] == 0) history[0] = history[1] = history[2] = 0.0;  // a new contact
      if (track) {  // the separation x_j - x_i that tells periodic images of j apart
        history[kSphereHistorySize] = -delx;
        history[kSphereHistorySize + 1] = -dely;
        history[kSphereHistorySize + 2] = -delz;
      }
#ifdef FLUIDBED_SPHERE_PAIR_SSE2
      if (batched) {  // queue the pair; W queued pairs run as one batch
        const int l = queued++;
        batch.dx[l] = -delx;
        batch.dy[l] = -dely;
        batch.dz[l] = -delz;
        batch.rsq[l] = rsq;
        batch.ri[l] = r_i;
        batch.rj[l] = radius[j];
        batch.vix[l] = v[i][0], batch.viy[l] = v[i][1], batch.viz[l] = v[i][2];
        batch.vjx[l] = v[j][0], batch.vjy[l] = v[j][1], batch.vjz[l] = v[j][2];
        batch.wix[l] = om[i][0], batch.wiy[l] = om[i][1], batch.wiz[l] = om[i][2];
        batch.wjx[l] = om[j][0], batch.wjy[l] = om[j][1], batch.wjz[l] = om[j][2];
        batch.meff[l] = m_i * rmass[j] / (m_i + rmass[j]);
        batch.h[l] = history;
        batch.mc[l] = &constants_i[type[j]];
        queued_i[l] = i;
        queued_j[l] = j;
        queued_jj[l] = jj;
        queued_touch[l] = touch;
        if (queued == W) flush_batch();
        continue;
      }
#endif
      one_pair(i, j, jj, touch, history, delx, dely, delz, rsq);
    }
  }
#ifdef FLUIDBED_SPHERE_PAIR_SSE2
  if (queued) flush_batch();
#endif
  counted[OUT_MODEL_TIME] += model_time;
  publish_outputs(contacts);
}

/* ----------------------------------------------------------------------
   the pair loop of atom_style ellipsoid; PROFILE adds the timers around detection and force model
------------------------------------------------------------------------- */

template <bool PROFILE, class Tangential> void PairFluidbedHertzEllipsoid::compute_pairs()
{
  const bool update_history = update->setupflag == 0;
  const double dt = update->dt;
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **torque = atom->torque;
  double *rmass = atom->rmass;
  int *type = atom->type;
  int *ellipsoid = atom->ellipsoid;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int ntypes1 = atom->ntypes + 1;
  const ct::ModelOptions &opts = model.options();

  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firsthistory = fix_history->firstvalue;
  const int stride = history_stride;
  const bool track = image_history != nullptr;

  double contacts = 0.0;
  double weighted[NOUT] = {};
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  Clock::time_point t0;
  // per-pair scratch, constructed once: detect_into sets every field read
  ct::ContactGeometry g;
  ct::PreparedEllipsoid sphere_prepared;  // a sphere meeting an ellipsoid

  // the detection of one pair by the scalar detector, its multi-start counters weighted by share
  auto detect_scalar = [&](const ct::PreparedEllipsoid &pi, const ct::PreparedEllipsoid &pj,
                           const ct::Vec3 *warm, double share, ct::ContactGeometry &out) {
    const long long ms = detector.counters().multistarts, fb = detector.counters().fallbacks,
                    fl = detector.counters().failures;
    detector.detect_into(pi, pj, warm, out);
    const ct::DetectionCounters &after = detector.counters();
    if (after.multistarts != ms || after.fallbacks != fb || after.failures != fl) {
      weighted[OUT_MULTISTARTS] += share * (after.multistarts - ms);
      weighted[OUT_FALLBACKS] += share * (after.fallbacks - fb);
      weighted[OUT_FAILURES] += share * (after.failures - fl);
    }
  };

  // a touching pair: counted, its history zeroed if the contact is new
  auto begin_contact = [&](int jj, int *touch, double *history, double share) {
    contacts += share;
    if (touch[jj] == 0) history[0] = history[1] = history[2] = 0.0;  // a new contact
    touch[jj] = 1;
  };
  auto kinematics = [&](int i, int j) {
    ct::ContactKinematics kin;
    for (int k = 0; k < 3; k++) {
      kin.x_i[k] = x[i][k];
      kin.x_j[k] = x[j][k];
      kin.v_i[k] = v[i][k];
      kin.v_j[k] = v[j][k];
      kin.omega_i[k] = omega[i][k];
      kin.omega_j[k] = omega[j][k];
    }
    kin.meff = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);
    return kin;
  };

  // after the detection: the history of a pair apart (margin, separating direction), or the
  // force model and the forces of a contact
  auto finish_pair = [&](int i, int j, int jj, int *touch, double *history, double share, double delx,
                         double dely, double delz, const ct::ContactGeometry &geo) {
    if (!geo.touching) {
      // no contact: no tangential history; keep the separating direction (FixNeighHistory drops
      // it at the next neighbour-list build, as only touching pairs are carried over)
      // and the margin for skipping the next tests (conservative advancement, above)
      double margin = 0.0;
      if (advance && skip_valid && geo.separation > 0.0)
        margin = MAX(0.0, geo.separation - motion[i] - motion[j] - 1e-12 * (bounding[i] + bounding[j]));
      touch[jj] = 0;
      history[0] = margin;
      history[1] = history[2] = 0.0;
      for (int k = 0; k < 3; k++) history[3 + k] = geo.normal[k];
      return;
    }
    begin_contact(jj, touch, history, share);
    const ct::ContactKinematics kin = kinematics(i, j);
    Clock::time_point t1;
    if (PROFILE) t1 = Clock::now();
    const ct::ContactForces out = ct::evaluate_contact<Tangential>(geo, kin, constants[type[i] * ntypes1 + type[j]], opts,
                                                       dt, history, update_history);
    if (PROFILE) weighted[OUT_MODEL_TIME] += seconds(t1, Clock::now());
    for (int k = 0; k < 3; k++) history[3 + k] = geo.normal[k];

    apply_contact(f, torque, i, j, out.force_i, out.torque_i, out.torque_j, delx, dely, delz);
  };

  // ellipsoid pairs queued for the four-lane warm-started detection (core/contact/
  // ellipsoid_contact_batch.h: the bits of the scalar detector), then finished in loop order; the
  // lanes it leaves, and every pair with profile yes, run through the scalar detector
  struct Pending {
    int i, j, jj;
    int *touch;
    double *history;
    double share, delx, dely, delz;
  };
  const bool batched = !PROFILE && simd && ct::warm_batch_supported();
  // the touching pairs of a batch with the thesis' model (langston, contact-point levers): their
  // forces four lanes at once (core/contact/general_pair_simd_body.h: the bits of evaluate_contact)
  const bool general_lanes = batched && std::is_same<Tangential, ct::LangstonTangential>::value &&
      ct::general_lanes_options(opts, update_history) && ct::general_pairs_avx2_supported();
  Pending pending[4];
  ct::WarmDetectionBatch batch;
  ct::ContactGeometry batch_out[4];
  ct::GeneralPairBatch4 lanes;
  ct::GeneralPairForces lane_out[4];
  int npending = 0;
  auto detect_pending = [&]() {
    if (npending == 0) return;
    const unsigned done = ct::detect_warm_batch(batch, npending, detector.settings(), detector.counters(),
                                                batch_out);
    for (int l = 0; l < npending; l++) {
      const Pending &pd = pending[l];
      if (!(done & (1u << l))) {
        const ct::Vec3 &w = batch.warm[l];
        const bool have_warm = w[0] * w[0] + w[1] * w[1] + w[2] * w[2] > 0.25;
        detect_scalar(*batch.a[l], *batch.b[l], have_warm ? &w : nullptr, pd.share, batch_out[l]);
      }
    }
    // the touching lanes with friction, if two or more (one contact costs less in the scalar kernel)
    int lane_of[4] = {-1, -1, -1, -1}, nlanes = 0;
    if (general_lanes) {
      for (int l = 0; l < npending; l++)
        if (ct::general_lane_usable(batch_out[l], constants[type[pending[l].i] * ntypes1 + type[pending[l].j]]))
          lane_of[l] = nlanes++;
      if (nlanes < 2) {
        lane_of[0] = lane_of[1] = lane_of[2] = lane_of[3] = -1;
      } else {
        int first = -1;
        for (int l = 0; l < npending; l++) {
          if (lane_of[l] < 0) continue;
          const Pending &pd = pending[l];
          begin_contact(pd.jj, pd.touch, pd.history, pd.share);
          lanes.set(lane_of[l], batch_out[l], kinematics(pd.i, pd.j), pd.history,
                    &constants[type[pd.i] * ntypes1 + type[pd.j]]);
          if (first < 0) first = l;
        }
        for (int q = nlanes; q < 4; q++)  // unused lanes: a copy of the first contact, results dropped
          lanes.set(q, batch_out[first], kinematics(pending[first].i, pending[first].j), pending[first].history,
                    lanes.mc[0]);
        ct::evaluate_general_pairs_avx2(lanes, opts, dt, lane_out);
      }
    }
    // in loop order: the forces of the lanes, finish_pair for the rest
    for (int l = 0; l < npending; l++) {
      const Pending &pd = pending[l];
      if (lane_of[l] < 0) {
        finish_pair(pd.i, pd.j, pd.jj, pd.touch, pd.history, pd.share, pd.delx, pd.dely, pd.delz, batch_out[l]);
        continue;
      }
      const ct::GeneralPairForces &r = lane_out[lane_of[l]];
      for (int k = 0; k < 3; k++) {
        pd.history[k] = r.history[k];
        pd.history[3 + k] = batch_out[l].normal[k];
      }
      apply_contact(f, torque, pd.i, pd.j, r.force_i, r.torque_i, r.torque_j, pd.delx, pd.dely, pd.delz);
    }
    npending = 0;
  };

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    if (ellipsoid[i] < 0)
      error->one(FLERR, "{}: atom {} has no ellipsoid shape", STYLE, atom->tag[i]);
    const ct::ModelConstants *constants_i = &constants[itype * ntypes1];
    const bool sphere_i = prepared_index[i] < 0;
    const double bound_i = bounding[i];
    const ct::Vec3 x_i{x[i][0], x[i][1], x[i][2]};
    int *touch = firsttouch[i];
    double *allhistory = firsthistory[i];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
#if defined(__GNUC__)
      if (jj + 2 < jnum) {
        // the next neighbours' data come from scattered atoms: prefetch them (latency-bound
        // loop), all of them only for a pair that the margin test below will not skip
        const int jn = jlist[jj + 2] & NEIGHMASK;
        __builtin_prefetch(&motion[jn]);
        if (touch[jj + 2] || !(allhistory[stride * (jj + 2)] > 0.0)) {
          __builtin_prefetch(x[jn]);
          __builtin_prefetch(v[jn]);
          __builtin_prefetch(omega[jn]);
          const int pn = prepared_index[jn];
          if (pn >= 0) {
            __builtin_prefetch(&prepared[pn]);
            __builtin_prefetch(reinterpret_cast<const char *>(&prepared[pn]) + 64);
          }
        }
      }
#endif
      double *history = &allhistory[stride * jj];
      // conservative advancement of a pair apart: history[0] holds the margin M = g - mu_i - mu_j
      // (g = -f(n) the gap along its separating direction n when last tested, mu the motion
      // bounds then). Since f along a fixed n changes by at most the change of the two support
      // functions, f(n) < 0 still holds while mu_i + mu_j (now) < M: n still separates, which
      // is exactly what the search from the warm start n would find (its first evaluation).
      // Tested first, before any other data of j are read. (A sphere pair not touching has
      // history[0] = 0: never skipped.)
      if (skip_valid && touch[jj] == 0 && history[0] > motion[i] + motion[j]) continue;
      const double delx = x_i[0] - x[j][0], dely = x_i[1] - x[j][1], delz = x_i[2] - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double reach = bound_i + bounding[j];
      if (rsq >= reach * reach) {  // bounding spheres apart (the exact test for two spheres)
        // no history (zero already for most such pairs: only read then, not rewritten; a pair
        // apart has history[1], history[2] = 0)
        if (touch[jj] || history[0] != 0.0 || history[3] != 0.0 || history[4] != 0.0 ||
            history[5] != 0.0) {
          touch[jj] = 0;
          for (int k = 0; k < stride; k++) history[k] = 0.0;
        }
        continue;
      }
      if (ellipsoid[j] < 0)
        error->one(FLERR, "{}: atom {} has no ellipsoid shape", STYLE, atom->tag[j]);
      if (track) {  // the separation x_j - x_i that tells periodic images of j apart
        history[kHistorySize] = -delx;
        history[kHistorySize + 1] = -dely;
        history[kHistorySize + 2] = -delz;
      }
      // pairs across ranks are computed twice with newton off: count each half
      const double share = (newton_pair || j < nlocal) ? 1.0 : 0.5;
      const ct::Vec3 x_j{x[j][0], x[j][1], x[j][2]};
      if (PROFILE) t0 = Clock::now();
      if (sphere_i && prepared_index[j] < 0) {
        // two spheres: closed-form geometry and force model in one kernel (core/contact/
        // sphere_pair.h); the warm-start normal (history[3..5]) is not used and stays zero
        if (batched) detect_pending();  // the queued pairs first: forces are added in loop order
        ct::SpherePairForces sf;
        if (touch[jj] == 0) history[0] = history[1] = history[2] = 0.0;  // a new contact
        const double mass_i = rmass[i], mass_j = rmass[j];
        const bool touching = ct::evaluate_sphere_pair<Tangential>(
            {-delx, -dely, -delz}, rsq, bound_i, bounding[j], v[i], v[j], omega[i], omega[j],
            mass_i * mass_j / (mass_i + mass_j), constants_i[type[j]], opts, dt, history,
            update_history, sf);
        if (PROFILE) weighted[OUT_MODEL_TIME] += seconds(t0, Clock::now());
        if (!touching) {  // only at |d| = r_i + r_j in floating point
          touch[jj] = 0;
          history[0] = history[1] = history[2] = 0.0;  // (a margin of zero: never skipped)
          continue;
        }
        touch[jj] = 1;
        contacts += share;
        apply_contact(f, torque, i, j, sf.force_i, sf.torque_i, sf.torque_j, delx, dely, delz);
        continue;
      }
      // warm start: the last common normal, or the last separating direction of a pair apart
      const ct::Vec3 warm{history[3], history[4], history[5]};
      const bool have_warm = warm[0] * warm[0] + warm[1] * warm[1] + warm[2] * warm[2] > 0.25;
      if (batched && !sphere_i && prepared_index[j] >= 0) {
        // two ellipsoids: queued; four queued pairs run as one batch (detect_pending)
        Pending &pd = pending[npending];
        pd.i = i, pd.j = j, pd.jj = jj, pd.touch = touch, pd.history = history;
        pd.share = share, pd.delx = delx, pd.dely = dely, pd.delz = delz;
        batch.a[npending] = &prepared[prepared_index[i]];
        batch.b[npending] = &prepared[prepared_index[j]];
        batch.warm[npending] = have_warm ? warm : ct::Vec3{0.0, 0.0, 0.0};
        if (++npending == 4) detect_pending();
        continue;
      }
      if (batched) detect_pending();  // the queued pairs first: forces are added in loop order
      // a sphere meeting an ellipsoid: its (orientation-free) matrices on the fly
      const ct::PreparedEllipsoid *pi = nullptr, *pj = nullptr;
      if (sphere_i) {
        sphere_prepared = ct::prepare(ct::EllipsoidPose{x_i, {bound_i, bound_i, bound_i}, {1, 0, 0, 0}});
        pi = &sphere_prepared;
      } else {
        pi = &prepared[prepared_index[i]];
      }
      if (prepared_index[j] < 0) {
        const double r = bounding[j];
        sphere_prepared = ct::prepare(ct::EllipsoidPose{x_j, {r, r, r}, {1, 0, 0, 0}});
        pj = &sphere_prepared;
      } else {
        pj = &prepared[prepared_index[j]];
      }
      detect_scalar(*pi, *pj, have_warm ? &warm : nullptr, share, g);
      if (PROFILE) weighted[OUT_DETECT_TIME] += seconds(t0, Clock::now());
      finish_pair(i, j, jj, touch, history, share, delx, dely, delz, g);
    }
  }
  if (batched) detect_pending();

  counted[OUT_MULTISTARTS] += weighted[OUT_MULTISTARTS];
  counted[OUT_FALLBACKS] += weighted[OUT_FALLBACKS];
  counted[OUT_FAILURES] += weighted[OUT_FAILURES];
  counted[OUT_DETECT_TIME] += weighted[OUT_DETECT_TIME];
  counted[OUT_MODEL_TIME] += weighted[OUT_MODEL_TIME];
  publish_outputs(contacts);
}

/* ----------------------------------------------------------------------
   the forces and torques of one contact on i and (owned, or newton on) j, and the virial
------------------------------------------------------------------------- */

inline void PairFluidbedHertzEllipsoid::apply_contact(double **f, double **torque, int i, int j,
                                                      const ct::Vec3 &force_i,
                                                      const ct::Vec3 &torque_i,
                                                      const ct::Vec3 &torque_j, double delx,
                                                      double dely, double delz)
{
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  for (int k = 0; k < 3; k++) {
    f[i][k] += force_i[k];
    torque[i][k] += torque_i[k];
  }
  if (newton_pair || j < nlocal) {
    for (int k = 0; k < 3; k++) {
      f[j][k] -= force_i[k];
      torque[j][k] += torque_j[k];
    }
  }
  if (evflag)
    ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, force_i[0], force_i[1], force_i[2], delx,
                 dely, delz);
}
