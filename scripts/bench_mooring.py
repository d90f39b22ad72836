#!/usr/bin/python3
"""Matched-accuracy benchmark of one OC4 line (issue 11), called by `scripts/bench mooring`.

The line of validation/cases/oc4-line-surge.yaml with its fairlead surging 10 m at 50 s (ramped in over the
first period), N = 20, 50, 100, 200, 400 elements, in two configurations:
  A  no axial damping (BA = 0);
  B  MoorDyn's BA = -1: critical damping of the element's axial mode, BA = (L/N) sqrt(EA w) per line.
Integrators: Newmark, HHT (fixed steps), IDA, CVODE (BDF order 5) and ESDIRK (order 5, L-stable).
For each (configuration, N):
  - two references (REFERENCES); the finer one is the reference, and their difference is printed to show it is
    converged;
  - for each integrator, the cheapest setting of a small ladder (coarse to fine, the first that passes) whose
    error is <= 5e-5 (Newmark and HHT: the step, at Newton tolerance 1e-8, see NEWTON_TOLERANCE), with error = max over the last 150 s of |T(t) - T_ref(t)| / T_ref(t), T the fairlead
    tension at the output instants (every 0.1 s);
  - its simulated seconds per CPU second (user + sys of the whole run, statics included), beside MoorDyn v2.7.1's
    figure from issue 11 (its best of RK2/RK4 at its largest stable step, same metric) and the ratio.

Usage: bench_mooring.py FLOATDYN CASE OUT_DIR [--duration S] [--n 20,50] [--a-n 20,50,100,200] [--configs A,B]
                        [--integrators newmark,ida,cvode,esdirk]
"""
import argparse
import os
import resource
import subprocess
import sys
import time

import h5py
import numpy as np

TARGET = 5e-5
WINDOW = 150.0  # s, the metric's window at the end of the run
OUTPUT_DT = 0.1

# Issue 11's MoorDyn v2.7.1 figures at 5e-5, simulated s per CPU s.
MOORDYN = {"A": {20: 121, 50: 38, 100: 22, 200: 15.5, 400: 6.5},
           "B": {20: 406, 50: 243, 100: 90, 200: 31, 400: 10}}
# The issue's floatdyn figures on main d228b84 (best integrator), for the record.
ISSUE_FLOATDYN = {"A": {20: 110, 50: 43, 100: 11, 200: 3.3},
                  "B": {20: 968, 50: 298, 100: 131, 200: 176, 400: 82}}

# The fixed-step integrators' Newton tolerance in the ladders (`newton_tolerance`, relative to 1 + |q_i|). The
# default 1e-10 is meant for convergence studies down to dt ~ 1e-4 s, where the Newton error must stay below a
# truncation error of order 1e-9; IDA and CVODE stop their Newton at a third of their error weights (about
# rtol / 3 relative: 3e-6 at rtol 1e-5), so 1e-10 made Newmark solve each step ~4 orders of magnitude tighter
# than the adaptive methods it is compared with. Measured (200 s, B): the tension error is that of the default
# to within 4 % (N = 200 dt 0.02: 3.75e-5 at 1e-10, 3.91e-5 at 1e-8, 8.0e-5 at 1e-7; N = 400 dt 0.1: 4.608e-5
# and 4.609e-5), with 1.3 instead of 1.8 Newton iterations a step at N = 200.
NEWTON_TOLERANCE = 1e-8

# Ladders, coarse to fine: (label, --set assignments). BDF order 5 only for IDA and CVODE: at order 2 they need
# about 10x more steps for the same error (measured: A, N = 50, IDA rtol 1e-8: 229k steps, error 4.9e-4 at
# order 2; 117k steps, 7.5e-6 at order 5).
def ladders(names):
    # Steps that divide the 0.1 s output interval; 0.02 and 1/60 between 0.025 and 0.0125, where N = 200 passes
    # (its error falls from 5.3e-5 at 0.025 to 3.8e-5 at 0.02, 2.2e-5 at 1/60 and 1.6e-5 at 0.0125); 0.1, where
    # N = 400 passes (4.6e-5; 1.9e-5 at 0.05).
    # Newton tolerance 1e-8 (NEWTON_TOLERANCE below) instead of the default 1e-10; each chosen setting is also run
    # at the default, printed beside it.
    def fixed(name):
        return [(f"dt {dt:.4g}", [f"simulation.dt={dt!r}", f"simulation.{name}.newton_tolerance={NEWTON_TOLERANCE:g}"])
                for dt in (0.1, 0.05, 0.025, 0.02, 1.0 / 60.0, 0.0125, 0.01, 0.00625, 0.005)]
    def adaptive(name):
        return [(f"rtol {rtol:g}", [f"simulation.{name}.rtol={rtol:g}", f"simulation.{name}.max_order=5"])
                for rtol in (1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 1e-8)]
    # ESDIRK (order 5, L-stable, no order to choose): its steps do not depend on N (A, rtol 1e-7: 9812 steps at
    # N = 50, 9455 at N = 200). 6e-7 between 1e-6 and 3e-7, where A at N = 200 passes (tension error 5.5e-5 at
    # 1e-6, 4.9e-5 at 6e-7, 1.5e-5 at 3e-7).
    esdirk = [(f"rtol {rtol:g}", [f"simulation.esdirk.rtol={rtol:g}"])
              for rtol in (1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 6e-7, 3e-7, 1e-7, 3e-8, 1e-8)]
    all_ladders = {"newmark": fixed("newmark"), "hht": fixed("hht"), "ida": adaptive("ida"),
                   "cvode": adaptive("cvode"), "esdirk": esdirk}
    return {n: all_ladders[n] for n in names}


# The references, two per case, the finer one the reference and their difference printed to show it converged.
# A: ESDIRK at rtol 1e-9 against IDA with BDF order 5 at rtol 1e-10, two methods (N = 200: 3.4e-8 apart; Newmark
# is no reference without axial damping: the undamped axial modes keep ringing and its phase error grows; dt
# 0.001 s and 0.0005 s differ by 2.3e-4 at N = 50).
# B: Newmark at dt 0.002 s and 0.001 s (second order, their difference about 3/4 of the coarser one's error;
# 3x cheaper than IDA at 1e-10 at N = 200, where IDA's steps are bounded by the element modes).
REFERENCES = {"A": [("esdirk rtol 1e-9", "esdirk", ["simulation.esdirk.rtol=1e-9"]),
                    ("ida rtol 1e-10", "ida", ["simulation.ida.rtol=1e-10", "simulation.ida.max_order=5"])],
              "B": [("newmark dt 0.002", "newmark", ["simulation.dt=0.002"]),
                    ("newmark dt 0.001", "newmark", ["simulation.dt=0.001"])]}


def run(floatdyn, case, out, integrator, n, config, duration, sets):
    """One run; returns (tension times, tensions, CPU s, wall s, steps) or None if it failed."""
    path = os.path.join(out, f"bench-mooring-run.h5")
    args = [floatdyn, "run", case, "--quiet", "-o", path,
            "--set", f"simulation.integrator={integrator}",
            "--set", f"mooring.lines[0].elements={n}",
            "--set", f"simulation.duration={duration:g}",
            "--set", f"simulation.output_dt={OUTPUT_DT:g}",
            "--set", "mooring.line_types[0].axial_damping=" + ("-1" if config == "B" else "0")]
    for s in sets:
        args += ["--set", s]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if done.returncode != 0:
        return None
    with h5py.File(path, "r", swmr=True) as f:
        t = f["time"][:]
        T = f["mooring/line1/fairlead_tension"][:]
        steps = int(f["solver/steps"][()])
    os.remove(path)
    return t, T, cpu, wall, steps


def error(run_a, reference):
    t, T = run_a[0], run_a[1]
    tr, Tr = reference[0], reference[1]
    if len(t) != len(tr) or np.max(np.abs(t - tr)) > 1e-9:
        return float("inf")
    window = t >= t[-1] - WINDOW - 1e-9
    return float(np.max(np.abs(T[window] - Tr[window]) / np.abs(Tr[window])))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("floatdyn")
    p.add_argument("case")
    p.add_argument("out")
    p.add_argument("--duration", type=float, default=200.0)
    p.add_argument("--n", default="20,50,100,200,400")
    p.add_argument("--configs", default="A,B")
    p.add_argument("--integrators", default="newmark,ida,cvode,esdirk")
    # Configuration A's IDA steps are bounded by the undamped element modes (BDF orders 3-5 are not A-stable):
    # measured at rtol 1e-6 and at the reference 1e-10 alike, 261k and 276k steps at N = 100, 500k and 856k at
    # N = 200, so its cost grows ~N^2; at N = 400 only its reference runs (about 2 minutes).
    p.add_argument("--a-n", default="20,50,100,200,400", help="N of configuration A")
    a = p.parse_args()
    sizes = [int(x) for x in a.n.split(",")]
    names = a.integrators.split(",")
    rows = []
    print(f"max relative fairlead-tension error over the last {WINDOW:g} s of {a.duration:g} s <= {TARGET:g}")
    print(f"{'cfg':>3s} {'N':>4s} {'integrator':>10s} {'setting':>14s} {'error':>9s} {'steps':>7s} {'CPU s':>7s} "
          f"{'sim s/CPU s':>11s} {'MoorDyn':>8s} {'ratio':>6s}")
    sys.stdout.flush()
    for config in a.configs.split(","):
        for n in (sizes if config == "B" else [int(x) for x in a.a_n.split(",")]):
            (coarse_label, coarse_integrator, coarse_sets), (fine_label, fine_integrator, fine_sets) = REFERENCES[config]
            coarse = run(a.floatdyn, a.case, a.out, coarse_integrator, n, config, a.duration, coarse_sets)
            fine = run(a.floatdyn, a.case, a.out, fine_integrator, n, config, a.duration, fine_sets)
            if coarse is None or fine is None:
                print(f"{config:>3s} {n:4d} reference failed")
                continue
            print(f"{config:>3s} {n:4d} {'reference':>10s} {'convergence':>14s} {error(coarse, fine):9.2e} "
                  f"{fine[4]:7d} {fine[2]:7.1f}   ({fine_label} against {coarse_label})")
            sys.stdout.flush()
            best = None
            # CVODE is left out of A: its ladder alone took ~90 s at N = 50 and its best (rtol 1e-8, 11.6 sim s per
            # CPU s) is 2.3x slower than IDA's there, nothing passing at N = 20.
            # IDA and CVODE are left out at N = 400: their steps are bounded by the element modes (cost ~ N^2; IDA at
            # N = 400, B: rtol 1e-6 in 53 CPU s, 3.8 sim s per CPU s, its ladder ~2 minutes), Newmark wins there.
            # ESDIRK runs at every N (L-stable: its steps are not bounded by those modes).
            chosen = [x for x in names if (config == "B" or x != "cvode") and
                      (n < 400 or x in ("newmark", "hht", "esdirk"))]
            for name, ladder in ladders(chosen).items():
                found = None
                for label, sets in ladder:
                    r = run(a.floatdyn, a.case, a.out, name, n, config, a.duration, sets)
                    if r is None:
                        continue
                    e = error(r, fine)
                    if e <= TARGET:
                        found = (label, e, r)
                        break
                if found is None:
                    print(f"{config:>3s} {n:4d} {name:>10s} {'none passes':>14s}")
                    continue
                label, e, r = found
                rate = a.duration / r[2]
                moordyn = MOORDYN[config].get(n)
                print(f"{config:>3s} {n:4d} {name:>10s} {label:>14s} {e:9.2e} {r[4]:7d} {r[2]:7.2f} {rate:11.1f} "
                      f"{moordyn:8g} {rate / moordyn:6.2f}")
                if name in ("newmark", "hht"):  # the same step at the default Newton tolerance, for comparison
                    default = run(a.floatdyn, a.case, a.out, name, n, config, a.duration,
                                  [x for x in dict(ladder)[label] if "newton_tolerance" not in x])
                    if default is not None:
                        rate_default = a.duration / default[2]
                        print(f"{config:>3s} {n:4d} {name:>10s} {'(Newton 1e-10)':>14s} {error(default, fine):9.2e} "
                              f"{default[4]:7d} {default[2]:7.2f} {rate_default:11.1f} {moordyn:8g} "
                              f"{rate_default / moordyn:6.2f}")
                sys.stdout.flush()
                if best is None or rate > best[1]:
                    best = (name + " " + label, rate)
            if best:
                rows.append((config, n, best[0], best[1]))
    print("\nbest integrator per case (simulated s per CPU s) against MoorDyn v2.7.1 (issue 11):")
    print(f"{'cfg':>3s} {'N':>4s} {'best':>24s} {'floatdyn':>9s} {'MoorDyn':>8s} {'ratio':>6s} {'issue floatdyn':>15s}")
    for config, n, label, rate in rows:
        moordyn = MOORDYN[config][n]
        before = ISSUE_FLOATDYN[config].get(n)
        print(f"{config:>3s} {n:4d} {label:>24s} {rate:9.1f} {moordyn:8g} {rate / moordyn:6.2f} "
              f"{before if before else '-':>15}")


if __name__ == "__main__":
    main()
