// Restart layout of the fluid state; see restart_layout.h.
#include "restart_layout.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fluidbed::fluid {

namespace {
std::string shortest(double v)  // the shortest text that reads back as v
{
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
}  // namespace

std::vector<std::pair<std::string, double>> fluid_definition(const Grid &g, const MappingParams &m,
                                                             const FluidParams &p, bool turbulence,
                                                             const KEpsilonParams &k)
{
  std::vector<std::pair<std::string, double>> d;
  const char *xyz[3] = {"x", "y", "z"};
  for (int q = 0; q < 3; q++) d.emplace_back(std::string("bounds ") + xyz[q] + " lo", g.lo[q]);
  for (int q = 0; q < 3; q++) d.emplace_back(std::string("bounds ") + xyz[q] + " hi", g.hi(q));
  for (int q = 0; q < 3; q++) d.emplace_back(std::string("periodic ") + xyz[q], g.periodic[q] ? 1.0 : 0.0);
  d.emplace_back("mapping (0 centre, 1 divided, 2 kernel)", double(int(m.kind)));
  d.emplace_back("mapping kernel width", m.kind == Mapping::Kernel ? m.sigma : 0.0);
  d.emplace_back("density", p.rho);
  d.emplace_back("viscosity", p.mu);
  d.emplace_back("gravity", p.gravity);
  d.emplace_back("porosity_floor", p.eps_min);
  d.emplace_back("turbulence intensity", turbulence ? k.inlet_intensity : 0.0);
  d.emplace_back("turbulence length", turbulence ? k.inlet_length : 0.0);
  return d;
}

std::vector<double> encode_restart_header(const RestartHeader &h)
{
  std::vector<double> out = {double(h.version),  double(h.n[0]),           double(h.n[1]),
                             double(h.n[2]),     h.turbulence ? 1.0 : 0.0, h.have_old_flux ? 1.0 : 0.0,
                             h.last_solve_step, h.u0,                     double(h.nfields)};
  if (h.version >= 3) {
    out.push_back(double(h.definition.size()));
    out.insert(out.end(), h.definition.begin(), h.definition.end());
  }
  return out;
}

std::size_t decode_restart_header(const double *buf, RestartHeader &h, std::size_t nmax)
{
  h = RestartHeader();
  h.version = int(buf[0]);
  if (h.version != 2 && h.version != kRestartVersion) return 1;
  for (int d = 0; d < 3; d++) h.n[d] = int(buf[1 + d]);
  h.turbulence = int(buf[4]) != 0;
  h.have_old_flux = buf[5] != 0.0;
  h.last_solve_step = buf[6];
  h.u0 = buf[7];
  h.nfields = int(buf[8]);
  std::size_t pos = kRestartHeader;
  if (h.version >= 3) {
    const double ndef = buf[pos];
    if (!(ndef >= 0.0) || ndef > double(nmax)) throw std::invalid_argument("restart definition length");
    h.definition.assign(buf + pos + 1, buf + pos + 1 + std::size_t(ndef));
    pos += 1 + std::size_t(ndef);
  }
  return pos;
}

std::string definition_differences(const std::vector<double> &stored,
                                   const std::vector<std::pair<std::string, double>> &now)
{
  std::ostringstream diff;
  if (stored.size() != now.size()) {
    diff << "definition length " << stored.size() << " (restart) vs " << now.size() << " (this fix)";
    return diff.str();
  }
  bool first = true;
  for (std::size_t k = 0; k < now.size(); k++) {
    const double a = stored[k], b = now[k].second;
    if (std::fabs(a - b) > 1e-12 * std::max(std::fabs(a), std::fabs(b))) {
      diff << (first ? "" : "; ") << now[k].first << " " << shortest(a) << " (restart) vs " << shortest(b) << " (this fix)";
      first = false;
    }
  }
  return diff.str();
}

}  // namespace fluidbed::fluid
