#!/usr/bin/env python3
"""Warnings of inputs that run but give unreliable physics: each must be printed with its cause and
numbers, at the start of EVERY run it concerns (not once per fix), and not for a sound input.

  - pair fluidbed/hertz/ellipsoid: timestep longer than the Rayleigh time (E = 1e300 or a huge dt),
    against T_R computed here from the particle (independent of the code's formula);
  - fix fluidbed/drag: timestep above the shortest relaxation time m/K in a later run;
  - fix fluidbed/cfd: the centre mapping in a coupled bed, at any cell size (pressure noise), with the jump
    V_p / V_c it gives; none for the default kernel mapping, whose width is printed.
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "lib"))
from fluidbed_testlib import Checks, deck_args, run_lmp  # noqa: E402

BED = """units si
atom_style sphere
boundary f f f
comm_modify vel yes
region box block 0 0.1 0 0.1 0 0.1
create_box 1 box
create_atoms 1 single 0.05 0.05 0.05
create_atoms 1 single 0.05 0.05 0.03
set group all diameter 0.01 density 2500
pair_style fluidbed/hertz/ellipsoid
pair_coeff * * E {E} nu 0.3 mu_s 0.3 c_n 0.1 c_t 0.1 mu_r 0
fix c all fluidbed/cfd {cells} density 1000 viscosity 1e-3
fix d all fluidbed/drag c difelice
fix n all nve/sphere
"""

args = deck_args(__doc__)
checks = Checks("warnings")


def warnings(run, what):
    return [l for l in run.output.splitlines() if l.startswith("WARNING") and what in l]


# Rayleigh time of the particles: R = 5 mm, rho = 2500, E = 1e7, nu = 0.3
E = 1e7
G = E / (2 * 1.3)
t_r = math.pi * 5e-3 * math.sqrt(2500 / G) / (0.1631 * 0.3 + 0.8766)
deck = BED.format(E=E, cells="2 2 4") + "timestep %g\nrun 0\ntimestep %g\nrun 0\ntimestep %g\nrun 0\n" % (
    0.5 * t_r, 2 * t_r, 3 * t_r)
run = run_lmp(args, deck, "in.rayleigh")
w = warnings(run, "Rayleigh time")
checks.true(len(w) == 2, "Rayleigh warning in the two runs with dt > T_R only (got %d)" % len(w))
m = re.search(r"shortest Rayleigh time ([0-9.e+-]+)", w[0]) if w else None
checks.true(m is not None and abs(float(m.group(1)) - t_r) <= 0.01 * t_r,
            "the warning gives T_R = %.4g (got %r)" % (t_r, m.group(1) if m else None))
run = run_lmp(args, BED.format(E="1e300", cells="2 2 4") + "timestep 1e-5\nrun 0\n", "in.stiff")
checks.true(len(warnings(run, "Rayleigh time")) == 1, "E = 1e300: the Rayleigh warning")

# drag relaxation time: the particles' m/K is printed per run; a later run with dt > m/K warns
run = run_lmp(args, BED.format(E=E, cells="2 2 4") + "timestep 1e-6\nrun 0\ntimestep 100\nrun 0\n", "in.relax")
tau = [float(x) for x in re.findall(r"relaxation time m/K = ([0-9.e+-]+) \(DEM timestep", run.output)]
checks.true(len(tau) == 2, "m/K reported in both runs (the timestep changed) (got %d)" % len(tau))
checks.true(len(warnings(run, "exceeds the shortest particle relaxation time")) == 1,
            "the second run (dt = 100 > m/K) warns, the first does not")

# centre mapping: warned at any cell size with the porosity jump V_p / V_c (10 mm spheres, 5.24e-7 m^3):
# 10 x 10 x 10 cells of 1e-6 m^3 (jump 0.524) and 2 2 4 cells of 6.25e-5 m^3 (jump 0.00838)
v_p = math.pi / 6 * 0.01 ** 3
for cells, v_c in (("10 10 10", 1e-6), ("2 2 4", 0.05 * 0.05 * 0.025)):
    run = run_lmp(args, BED.format(E=E, cells=cells + " mapping centre") + "timestep 1e-5\nrun 0\nrun 0\n",
                  "in.centre_" + cells.replace(" ", "x"))
    w = warnings(run, "mapping centre")
    m = re.search(r"jumps by up to ([0-9.e+-]+)", w[0]) if w else None
    checks.true(len(w) == 1 and "kernel auto" in w[0] and "crosses a cell face" in w[0],
                "cells %s with mapping centre: one warning naming the cause and the kernel mapping (got %r)"
                % (cells, w))
    checks.true(m is not None and abs(float(m.group(1)) / (v_p / v_c) - 1) < 2e-3,
                "cells %s: the warning gives the jump V_p/V_c = %.4g (got %r)" % (cells, v_p / v_c,
                                                                                   m.group(1) if m else None))
# the default (kernel auto): no mapping warning, and the width it uses is printed (the smallest cell edge of
# the directions with more than one cell: 2 2 4 cells of a 0.1 m box -> 0.025 m; 1 1 4 -> 0.025 m too;
# 4 2 1 -> 0.025 m (x), z has one cell)
for cells, sigma in (("2 2 4", 0.025), ("1 1 4", 0.025), ("4 2 1", 0.025), ("1 1 1", 0.1), ("10 10 10", 0.01)):
    run = run_lmp(args, BED.format(E=E, cells=cells) + "timestep 1e-5\nrun 0\n", "in.default_" + cells.replace(" ", "x"))
    checks.true(len(warnings(run, "mapping")) == 0, "cells %s, default mapping: no mapping warning" % cells)
    m = re.search(r"mapping kernel, sigma = ([0-9.e+-]+) m \(auto", run.output)
    checks.true(m is not None and abs(float(m.group(1)) / sigma - 1) < 1e-5,
                "cells %s, default mapping: sigma = %g printed (got %r)" % (cells, sigma, m.group(1) if m else None))
run = run_lmp(args, BED.format(E=E, cells="10 10 10 mapping kernel 0.01") + "timestep 1e-5\nrun 0\n", "in.kernel")
checks.true(len(warnings(run, "mapping")) == 0, "small cells with an explicit kernel: no warning")
checks.true(re.search(r"mapping kernel, sigma = 0.01 m\n", run.output) is not None, "explicit sigma printed as given")
sys.exit(checks.report())
