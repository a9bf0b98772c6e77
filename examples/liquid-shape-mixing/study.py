#!/usr/bin/python3
"""Liquid fluidization of binary mixtures of spheres and spheroids (thesis Ch. 6, Table 6-1): mixing and
segregation driven by shape alone (equal volume and density, 50/50 by volume).

For every AR of the spheroids: pour the bed once (../gas-shape-mixing/in.pour-binary with the Table 6-1
material; segregated by default, thesis Fig. 6-1a; --config segregated,mixed for Fig. 6-3), then fluidize
it at each U0 (in.fluidize) until the mixing index is steady (mean M of the last two --window s windows
within --steady) or --tmax. Reductions and plots: see tools/shape_mixing_study.py and README.md.

  examples/liquid-shape-mixing/study.py --estimate       # run list and cost
  examples/liquid-shape-mixing/study.py                  # quick mode: N = 2000, 9 ARs x 5 velocities
  examples/liquid-shape-mixing/study.py --ar 1,0.8 --u 0.13 --config segregated,mixed   # Fig. 6-3
  examples/liquid-shape-mixing/study.py --full --ar 0.25,1,2 --np 2
  examples/liquid-shape-mixing/study.py --analyse        # CSV + plots from what has run
  examples/liquid-shape-mixing/study.py --ci             # CI size (tests/decks/liquid_shape_mixing)
"""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "tools"))
import shape_mixing_study as sm  # noqa: E402


def rate(ar):
    """Particle-steps per CPU second of a fluidization run, measured in the quick mode (README "Cost")."""
    return 1.15e6


CI = dict(npart=400, ars=[1.0, 0.5], us=[0.13], drags=["multi-nonspherical"], configs=["mixed", "segregated"],
          runlist=[(1.0, 0.13, "multi-nonspherical", "mixed"), (0.5, 0.13, "multi-nonspherical", "segregated")],
          tmin=0.2, tmax=0.2, chunk=0.1, window=0.1, ndump=10000, ncheck=5000, nprof=6000, sample=0.0105)

SPEC = sm.Spec(name="liquid-shape-mixing", here=here, pot="thesis-ch6-liquid-binary-spheroids.lmp",
               ars=[1.0, 0.25, 3.0, 0.5, 2.0, 0.8, 1.13, 0.65, 1.5], us=[0.09, 0.11, 0.13, 0.16, 0.19],
               u_name="U0", u_unit_note="", configs=["segregated"], drags=["multi-nonspherical"],
               thesis={"M_fully_segregated": 0.13, "M": {1.0: 1.0}},
               rate=rate, quick_n=2000, tmax=15.0, tmin=3.0, window=2.0, chunk=1.0, every=50, ci=CI,
               sample_default=sm.thesis_sample_size)
SPEC.doc = __doc__

if __name__ == "__main__":
    sm.main(SPEC)
