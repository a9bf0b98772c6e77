/* -*- c++ -*- ----------------------------------------------------------
   USER-FLUIDBED package for LAMMPS: CFD-DEM of fluidized beds.
   pair fluidbed/hertz/ellipsoid: Hertz-Mindlin contact of ellipsoids (thesis Table 4-1), spheres
   as a = b = c. Thin adapter over core/contact (detection + HertzMindlinModel).
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(fluidbed/hertz/ellipsoid,PairFluidbedHertzEllipsoid);
// clang-format on
#else

#ifndef LMP_PAIR_FLUIDBED_HERTZ_ELLIPSOID_H
#define LMP_PAIR_FLUIDBED_HERTZ_ELLIPSOID_H

#include "pair.h"

#include "fluidbed_particle_geometry.h"

#include "contact/ellipsoid_contact.h"
#include "contact/hertz_mindlin.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairFluidbedHertzEllipsoid : public Pair {
 public:
  PairFluidbedHertzEllipsoid(class LAMMPS *);
  ~PairFluidbedHertzEllipsoid() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void setup() override;
  void check_bounding_radii();
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double memory_usage() override;

  // history per neighbour: tangential displacement (3) and the last common normal (3, warm start)
  static constexpr int kHistorySize = fluidbed::contact::kTangentialHistorySize + 3;
  // atom_style sphere: the tangential displacement only
  static constexpr int kSphereHistorySize = fluidbed::contact::kTangentialHistorySize;
  // pvector: contacts now, multi-starts, fallbacks, failures (cumulative since the pair was defined),
  // and with "profile yes" the CPU seconds spent in contact detection and in the force model; in a
  // periodic box shorter than twice the contact range, the neighbour images that took the stored
  // contact of another image of their partner (rematched) and those left without one (reset)
  enum {
    OUT_CONTACTS,
    OUT_MULTISTARTS,
    OUT_FALLBACKS,
    OUT_FAILURES,
    OUT_DETECT_TIME,
    OUT_MODEL_TIME,
    OUT_IMAGES_REMATCHED,
    OUT_IMAGES_RESET,
    NOUT
  };

 protected:
  fluidbed::contact::ModelOptions options;
  fluidbed::contact::HertzMindlinModel model;
  fluidbed::contact::EllipsoidContactDetector detector;
  std::vector<fluidbed::contact::InteractionCoefficients> coefficients;  // (ntypes+1)^2
  std::vector<fluidbed::contact::ModelConstants> constants;             // (ntypes+1)^2, init_one
  std::vector<double> max_bounding_radius;                              // per type
  double counted[NOUT];  // this rank's share of the cumulative counters
  bool profile;          // time detection and force model (pair_style keyword profile)
  bool advance;          // skip pairs apart by their margins (pair_style keyword advance)
  bool simd;             // four-lane warm-started detection when the CPU has AVX2 (keyword simd)
  bool legacy_restart;   // read_restart_settings found the old binary layout (no record marker)
  double **omega;        // angular velocity of owned + ghost atoms, from angmom
  double *bounding;      // largest semi-axis of owned + ghost atoms (bounding-sphere test)
  int *prepared_index;   // owned + ghost: index into prepared, -1 for a sphere (closed forms)
  std::vector<fluidbed::contact::PreparedEllipsoid> prepared;  // the non-spheres, this step
  int nmax_omega;
  // conservative advancement of pairs apart (see compute_pairs): position and orientation of owned
  // + ghost atoms at the last neighbour-list build, and the bound on each atom's support-function
  // change since then
  double **x_reference, **q_reference, *motion;
  bigint reference_build;  // neighbor->ncalls of the references
  int reference_nall;      // owned + ghost atoms then
  bool skip_valid;         // references consistent: margins may be stored and used

  class FixDummy *fix_dummy;
  class FixNeighHistory *fix_history;
  class AtomVecEllipsoid *avec;
  FluidbedParticleGeometry shapes;  // the package's one reader of the particle sizes
  bool sphere_style;  // atom_style sphere (radius, omega): every atom a sphere
  // a periodic box shorter than twice the contact range: the history fix is a FixFluidbedNeighHistory
  // (else nullptr) and the history of each contact also holds its separation vector (3 values after
  // the model's), which keeps the contacts with two periodic images of one partner apart
  class FixFluidbedNeighHistory *image_history;
  int history_stride;  // values per neighbour: kHistorySize or kSphereHistorySize, + 3 with image_history
  double contact_range() const;  // the largest sum of two types' bounding radii

  void allocate();
  fluidbed::contact::InteractionCoefficients &coeff_of(int i, int j);
  void update_per_atom_kinematics();
  // the force computation: pair_fluidbed_hertz_ellipsoid_compute.cpp
  // Tangential: the tangential sub-model (core/contact/tangential_*.h), chosen once per compute()
  template <bool PROFILE, class Tangential> void compute_pairs();
  template <bool PROFILE, int W, class Tangential> void compute_sphere_pairs();
  void apply_contact(double **f, double **torque, int i, int j, const fluidbed::contact::Vec3 &force_i,
                     const fluidbed::contact::Vec3 &torque_i, const fluidbed::contact::Vec3 &torque_j,
                     double delx, double dely, double delz);
  void publish_outputs(double contacts);
  // restart records: int length + text (core/contact/model_record.h); read_record broadcasts
  void write_record(FILE *fp, const std::string &text);
  std::string read_record(FILE *fp, const char *what);
};

}    // namespace LAMMPS_NS

#endif
#endif
