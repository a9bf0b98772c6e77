// fluidbed-tool: command-line calculators over the USER-FLUIDBED core library.
//
//   fluidbed-tool shape AR [AR ...]     spheroid sphericity and crosswise sphericity table
//   fluidbed-tool help                  list subcommands
//
// Subcommands are a table of (name, summary, function); each prints plain whitespace-separated
// columns with a '#' header so that the output can be plotted or diffed directly.
#include "geometry/ellipsoid.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

bool parse_positive(const char *s, double &out)
{
  char *end = nullptr;
  out = std::strtod(s, &end);
  return end != s && *end == '\0' && std::isfinite(out) && out > 0.0;
}

int cmd_shape(int argc, char **argv)
{
  if (argc < 1) {
    std::fprintf(stderr, "usage: fluidbed-tool shape AR [AR ...]   (AR = polar/equatorial radius; >1 prolate)\n");
    return 2;
  }
  std::printf("# AR sphericity phi_perp(theta=0) phi_perp(theta=90) dv/(2r)\n");
  for (int i = 0; i < argc; i++) {
    double ar;
    if (!parse_positive(argv[i], ar)) {
      std::fprintf(stderr, "fluidbed-tool shape: invalid aspect ratio '%s' (need a positive number)\n", argv[i]);
      return 2;
    }
    namespace sp = fluidbed::geometry::spheroid;
    std::printf("%.6g %.6f %.6f %.6f %.6f\n", ar, sp::sphericity(ar), sp::crosswise_sphericity(ar, 0.0),
                sp::crosswise_sphericity(ar, 0.5 * kPi), std::cbrt(ar));
  }
  return 0;
}

struct Command {
  const char *name;
  const char *summary;
  int (*run)(int, char **);
};

const std::vector<Command> &commands()
{
  static const std::vector<Command> table = {
      {"shape", "spheroid sphericity and crosswise sphericity vs aspect ratio", cmd_shape},
  };
  return table;
}

void usage(FILE *out)
{
  std::fprintf(out, "usage: fluidbed-tool <command> [args]\ncommands:\n");
  for (const auto &c : commands()) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char **argv)
{
  if (argc < 2 || std::strcmp(argv[1], "help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  for (const auto &c : commands())
    if (std::strcmp(argv[1], c.name) == 0) return c.run(argc - 2, argv + 2);
  std::fprintf(stderr, "fluidbed-tool: unknown command '%s'\n", argv[1]);
  usage(stderr);
  return 2;
}
