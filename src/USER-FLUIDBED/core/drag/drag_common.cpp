// Shared building blocks of the drag laws; see drag_common.h for the formulas and their sources.
#include "drag/drag_common.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace fluidbed::drag::detail {

namespace {

std::string number(double v)
{
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

[[noreturn]] void bad_input(const std::string &law, const std::string &what, double value, const std::string &need)
{
  throw DragError("drag law '" + law + "': " + what + " = " + number(value) + " is invalid (" + need + ")");
}

void require_positive(const std::string &law, const char *what, double v)
{
  if (!std::isfinite(v) || !(v > 0.0)) bad_input(law, what, v, "must be a finite number > 0");
}

void require_non_negative(const std::string &law, const char *what, double v)
{
  if (!std::isfinite(v) || !(v >= 0.0)) bad_input(law, what, v, "must be a finite number >= 0");
}

// exp(-(c - log Re)^2 / 2) with its Re -> 0 limit (0) taken explicitly
double log_gaussian(double centre, double Re, bool natural_log)
{
  if (!(Re > 0.0)) return 0.0;
  const double l = natural_log ? std::log(Re) : std::log10(Re);
  const double t = centre - l;
  return std::exp(-0.5 * t * t);
}

std::string join(const std::vector<std::string> &v)
{
  std::string s;
  for (size_t i = 0; i < v.size(); i++) s += (i ? ", " : "") + v[i];
  return s;
}

}  // namespace

void validate_common(const std::string &law, const Fluid &fluid, const Mixture &mix, const Particle &p,
                     double slip)
{
  require_positive(law, "fluid density rho", fluid.rho);
  require_positive(law, "fluid viscosity mu", fluid.mu);
  if (!std::isfinite(mix.eps) || !(mix.eps > 0.0) || mix.eps > 1.0)
    bad_input(law, "voidage eps", mix.eps, "must be in (0, 1]");
  require_positive(law, "particle diameter d_v", p.d_v);
  require_non_negative(law, "slip speed |u - v|", slip);
  for (size_t j = 0; j < mix.species.size(); j++) {
    const SpeciesInCell &sp = mix.species[j];
    // (the message strings are built only on failure: this runs for every particle every step)
    const bool ok = std::isfinite(sp.phi) && sp.phi >= 0.0 && std::isfinite(sp.d_v) && sp.d_v > 0.0 &&
                    std::isfinite(sp.d_p) && sp.d_p >= 0.0;
    if (ok) continue;
    const std::string tag = "species " + std::to_string(j) + " ";
    require_non_negative(law, (tag + "volume fraction phi").c_str(), sp.phi);
    require_positive(law, (tag + "diameter d_v").c_str(), sp.d_v);
    require_non_negative(law, (tag + "projected-area diameter d_p").c_str(), sp.d_p);
  }
}

void validate_shape(const std::string &law, const Particle &p)
{
  if (!std::isfinite(p.sphericity) || !(p.sphericity > 0.0) || p.sphericity > 1.0)
    bad_input(law, "particle sphericity", p.sphericity, "must be in (0, 1]");
  require_positive(law, "particle crosswise sphericity", p.crosswise_sphericity);
  require_positive(law, "particle lengthwise sphericity", p.lengthwise_sphericity);
  require_non_negative(law, "particle projected area area_perp", p.area_perp);
}

Result make_result(const std::string &law, double K, double Re, double cd_re, const Fluid &fluid, double eps,
                   double d_v)
{
  if (!std::isfinite(K) || K < 0.0)
    throw DragError("drag law '" + law + "': the momentum-exchange coefficient K = " + number(K) +
                    " is not finite and >= 0 at these conditions (outside the law's range)");
  Result r;
  r.K = K;
  r.Re = Re;
  r.Cd = Re > 0.0 ? cd_re / Re : std::numeric_limits<double>::infinity();
  r.F = K / (3.0 * kPi * fluid.mu * d_v * eps);
  return r;
}

double projected_area(const Particle &p)
{
  return p.area_perp > 0.0 ? p.area_perp : 0.25 * kPi * p.d_v * p.d_v / p.crosswise_sphericity;
}

double bed_reynolds(const Fluid &fluid, double eps, double d, double slip)
{
  return fluid.rho * eps * d * slip / fluid.mu;
}

Options resolve_options(const std::string &law, const std::vector<OptionSpec> &specs, const Options &given)
{
  Options out;
  for (const auto &s : specs) out[s.key] = s.default_value;
  for (const auto &[key, value] : given) {
    const OptionSpec *spec = nullptr;
    for (const auto &s : specs)
      if (s.key == key) spec = &s;
    if (!spec) {
      std::vector<std::string> keys;
      for (const auto &s : specs) keys.push_back(s.key);
      throw DragError("drag law '" + law + "': unknown option '" + key + "' (accepted: " +
                      (keys.empty() ? std::string("none") : join(keys)) + ")");
    }
    bool ok = false;
    for (const auto &v : spec->values) ok = ok || v == value;
    if (!ok)
      throw DragError("drag law '" + law + "': option '" + key + "' has invalid value '" + value +
                      "' (accepted: " + join(spec->values) + ")");
    out[key] = value;
  }
  return out;
}

double dallavalle_cd_re(double Re)
{
  // C_D Re = (0.63 + 4.8/sqrt(Re))^2 Re = (0.63 sqrt(Re) + 4.8)^2
  const double t = 0.63 * std::sqrt(Re) + 4.8;
  return t * t;
}

double holzer_sommerfeld_cd_re(double Re, double phi, double phi_first_term, double phi_perp, bool natural_log)
{
  const double minus_log_phi = std::max(0.0, -(natural_log ? std::log(phi) : std::log10(phi)));  // phi <= 1
  const double last = 0.42 * std::pow(10.0, 0.4 * std::pow(minus_log_phi, 0.2)) / phi_perp;
  return 8.0 / std::sqrt(phi_first_term) + 16.0 / std::sqrt(phi) + 3.0 * std::sqrt(Re) / std::pow(phi, 0.75) +
         last * Re;
}

double difelice_chi(double Re)
{
  return 3.7 - 0.65 * log_gaussian(1.5, Re, false);
}

double rong_beta(double eps, double Re)
{
  return 2.65 * (eps + 1.0) - (5.3 - 3.5 * eps) * eps * eps * log_gaussian(1.5, Re, false);
}

double rong2015_lambda(double phi, double Re, bool natural_log)
{
  const double C = 39.0 * phi - 20.6;
  const double D = 101.8 * (phi - 0.81) * (phi - 0.81) + 2.4;
  return (1.0 - phi) * (C - D * log_gaussian(3.5, Re, natural_log));
}

double vanderhoef_F_low_re(double eps)
{
  const double phi = 1.0 - eps;
  return 10.0 * phi / (eps * eps) + eps * eps * (1.0 + 1.5 * std::sqrt(phi));
}

double beetstra_F(double eps, double Re)
{
  const double phi = 1.0 - eps;
  double inertial = 0.0;
  if (Re > 0.0) {
    // 0.413 Re/(24 eps^2) (1/eps + 3 eps phi + 8.4 Re^-0.343) / (1 + 10^(3 phi) Re^-(1+4phi)/2), with
    // numerator and denominator multiplied by Re^((1+4phi)/2) so that nothing overflows as Re -> 0
    const double q = 0.5 * (1.0 + 4.0 * phi);
    const double rq = std::pow(Re, q);
    const double num = (1.0 / eps + 3.0 * eps * phi) * Re * rq + 8.4 * std::pow(Re, 1.0 - 0.343) * rq;
    const double den = rq + std::pow(10.0, 3.0 * phi);
    inertial = 0.413 / (24.0 * eps * eps) * num / den;
  }
  return vanderhoef_F_low_re(eps) + inertial;
}

MixtureMean mixture_mean(const Mixture &mix, double own_d, bool use_projected)
{
  auto diameter = [use_projected](const SpeciesInCell &s) { return use_projected && s.d_p > 0.0 ? s.d_p : s.d_v; };
  double phi_total = 0.0;
  int n = 0;
  for (const auto &s : mix.species) {
    phi_total += s.phi;
    if (s.phi > 0.0) n++;
  }
  MixtureMean m;
  if (mix.species.empty() || !(phi_total > 0.0)) {
    m.d_mean = own_d;
    return m;
  }
  double inv = 0.0;
  for (const auto &s : mix.species) inv += (s.phi / phi_total) / diameter(s);
  m.d_mean = 1.0 / inv;
  m.sum_x_over_y2 = 0.0;
  m.sum_x_times_y = 0.0;
  for (const auto &s : mix.species) {
    const double x = s.phi / phi_total, y = diameter(s) / m.d_mean;
    m.sum_x_over_y2 += x / (y * y);
    m.sum_x_times_y += x * y;
  }
  m.n_species = n;
  m.monodisperse = false;
  return m;
}

PolydisperseBed polydisperse_bed(const Fluid &fluid, const Mixture &mix, const Particle &p, double slip)
{
  PolydisperseBed b;
  b.eps = mix.eps;
  b.phi = 1.0 - b.eps;
  b.m = mixture_mean(mix, p.d_v, false);
  b.y = p.d_v / b.m.d_mean;
  b.Re_mean = bed_reynolds(fluid, b.eps, b.m.d_mean, slip);
  return b;
}

Result result_from_normalised_drag(const std::string &law, double F, const Fluid &fluid, const PolydisperseBed &bed,
                                   const Particle &p, double slip)
{
  const double K = 3.0 * kPi * fluid.mu * p.d_v * bed.eps * F;
  Result r = make_result(law, K, bed.Re_mean, 0.0, fluid, bed.eps, p.d_v);
  const double Re_own = bed_reynolds(fluid, bed.eps, p.d_v, slip);
  r.Cd = Re_own > 0.0 ? 24.0 * r.F / Re_own : r.Cd;
  return r;
}

}  // namespace fluidbed::drag::detail
