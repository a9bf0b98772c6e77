#!/usr/bin/python3
"""Gas fluidization of binary mixtures of spheres and spheroids (thesis Ch. 5, Table 5-1): mixing and
segregation driven by shape alone (equal volume and density, 50/50 by volume).

For every AR of the spheroids: pour the bed once (in.pour-binary; segregated by default: spheres below,
spheroids on top, thesis Fig. 5-2), then fluidize it at each U (in.fluidize) with each drag model until the
mixing index is steady (mean M of the last two --window s windows within --steady) or --tmax. Reductions
and plots: see tools/shape_mixing_study.py and README.md.

  examples/gas-shape-mixing/study.py --estimate          # run list and cost
  examples/gas-shape-mixing/study.py                     # quick mode: N = 2000, 6 ARs x 5 velocities
  examples/gas-shape-mixing/study.py --ar 1,0.25 --u 2.4 --drag multi-nonspherical,holzer-sommerfeld  # Fig. 5-3
  examples/gas-shape-mixing/study.py --full --ar 0.25,1,3.5 --u 2.4 --scan --np 2
  examples/gas-shape-mixing/study.py --analyse           # CSV + plots from what has run
  examples/gas-shape-mixing/study.py --ci                # CI size (tests/decks/gas_shape_mixing)
"""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "tools"))
import shape_mixing_study as sm  # noqa: E402


def rate(ar):
    """Particle-steps per CPU second of a fluidization run, measured in the quick mode (README "Cost")."""
    return 1.02e6


CI = dict(npart=400, ars=[1.0, 0.5], us=[2.4], drags=["multi-nonspherical", "holzer-sommerfeld:exponent=rong2013"],
          configs=["mixed", "segregated"], runlist=[(1.0, 2.4, "multi-nonspherical", "mixed"),
                                                   (1.0, 2.4, "holzer-sommerfeld:exponent=rong2013", "mixed"),
                                                   (0.5, 2.4, "multi-nonspherical", "segregated")],
          tmin=0.2, tmax=0.2, chunk=0.1, window=0.1, ndump=10000, ncheck=5000, nprof=6000, sample=0.0105)

SPEC = sm.Spec(name="gas-shape-mixing", here=here, pot="thesis-ch5-gas-binary-spheroids.lmp",
               ars=[1.0, 0.25, 3.5, 0.5, 1.5, 2.0], us=[1.6, 1.8, 2.0, 2.2, 2.4], u_name="U", u_unit_note="",
               configs=["segregated"], drags=["multi-nonspherical"],
               thesis={"M_drop_vs_AR1": {0.5: 0.17, 1.5: 0.08}, "M": {1.0: 1.0}},
               rate=rate, quick_n=2000, tmax=10.0, tmin=2.0, window=1.0, chunk=1.0, every=20, ci=CI,
               sample_default=sm.thesis_sample_size)
SPEC.doc = __doc__

if __name__ == "__main__":
    sm.main(SPEC)
