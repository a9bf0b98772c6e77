#!/usr/bin/python3
"""tools/shape_mixing_study.py mixing_time (t_mix of thesis Figs. 5-6b/d/f and 6-6: the first time from
which the trailing mean of M over `average` stays within `band` of the steady M), on series whose answer
is worked out here by hand:
  * a step of M from 0.1 to 0.9 at t = 2 s (rows every 1 ms), average 0.5 s, band 0.05: the trailing
    mean is 0.1 + 0.8 (t - 2) / 0.5 on the ramp and enters the band at t = 2 + 0.5 * 0.75 / 0.8;
  * an exponential approach M = Mf - (Mf - M0) exp(-t / tau): for t >= A the trailing mean is
    Mf - (Mf - M0) (tau / A) (exp(A / tau) - 1) exp(-t / tau), so it enters the band at
    t = tau ln((Mf - M0) (tau / A) (exp(A / tau) - 1) / band);
  * an excursion of M after the bed had settled moves t_mix to after the excursion;
  * a bed that never changes has t_mix at its first row; an empty series gives None."""
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "lib"))
sys.path.insert(0, os.path.join(here, "..", "..", "tools"))
from fluidbed_testlib import Checks  # noqa: E402
from shape_mixing_study import mixing_time  # noqa: E402

checks = Checks("tools.mixing_time")
dt = 1e-3
t = [i * dt for i in range(8001)]  # 0 .. 8 s

# step at 2 s
m = [0.1 if ti < 2.0 - 1e-12 else 0.9 for ti in t]
got = mixing_time(t, m, 0.9, 0.05, 0.5)
want = 2.0 + 0.5 * 0.75 / 0.8
checks.true(abs(got - want) <= 1.5 * dt, "step: t_mix %.4f s, by hand %.4f s" % (got, want))

# exponential approach
M0, Mf, tau, A, band = 0.08, 0.95, 1.3, 0.5, 0.05
m = [Mf - (Mf - M0) * math.exp(-ti / tau) for ti in t]
got = mixing_time(t, m, Mf, band, A)
want = tau * math.log((Mf - M0) * (tau / A) * (math.exp(A / tau) - 1.0) / band)
checks.true(abs(got - want) <= 0.01, "exponential: t_mix %.4f s, by hand %.4f s" % (got, want))
# without averaging (a trailing mean over less than a row is M itself): M enters the band at tau ln((Mf-M0)/band)
got0 = mixing_time(t, m, Mf, band, 0.5 * dt)
want0 = tau * math.log((Mf - M0) / band)
checks.true(abs(got0 - want0) <= 1.5 * dt, "exponential, no averaging: %.4f s, by hand %.4f s" % (got0, want0))

# the step, then an excursion to 0.5 over 5.0-5.2 s: the trailing mean leaves the band (0.9 - 0.4 * 0.2 / 0.5 <
# 0.85) and is back inside when the excursion's share of the window falls below 0.05 / 0.4: at 5.2 + 0.5 - 0.0625
m = [0.1 if ti < 2.0 - 1e-12 else (0.5 if 5.0 - 1e-12 <= ti < 5.2 - 1e-12 else 0.9) for ti in t]
got = mixing_time(t, m, 0.9, 0.05, 0.5)
want = 5.7 - 0.5 * 0.05 / 0.4
checks.true(abs(got - want) <= 1.5 * dt, "excursion: t_mix %.4f s, by hand %.4f s" % (got, want))

# a bed that stays where it started
m = [0.11] * len(t)
checks.true(mixing_time(t, m, 0.11, 0.05, 0.5) == 0.0, "no change: t_mix at the first row")
checks.true(mixing_time([], [], 0.5, 0.05, 0.5) is None, "empty series: None")

sys.exit(checks.report())
