#!/usr/bin/python3
"""The commands the docs print, run as printed, and the numbers the docs quote from them, checked.

Each claim below names a doc file, the command as the doc shows it (it must appear there, whitespace
aside), the command run (the shown one unless the doc gives options elsewhere, e.g. in a table cell, which
must then appear in the doc too), and the numbers the doc quotes from its output: each must appear in the
doc and be printed by the command, to the digits the doc gives (4.958 matches a printed 4.9578; `percent`
numbers are printed as fractions, 4.29 matches 0.04294; `scaled` numbers are quoted in other units, each with its
factor: 5.6 mm, factor 1000, matches a printed heave of 0.0056 m; `reciprocal` ones are 1 / a printed number, a
frequency of a period). Then every command in the docs (inline code and
indented blocks that start with `floatdyn` or `build/floatdyn`) must be a claim's shown command or a synopsis
(placeholders such as MODEL.yaml, [options], ...): a new command in the docs without a claim fails.

Usage: doc_claims.py FLOATDYN_BINARY SOURCE_DIR [--heavy | --heavy-only] [--only SUBSTRING]
Claims marked heavy (RAO sweeps, long runs of the paper's model: minutes each) run only with --heavy (all claims)
or --heavy-only (those alone: the test doc_claims_heavy, which ctest runs beside the others).
Commands run in a scratch directory holding `validation` (a link to the tree's), `out/` and `build/floatdyn`,
with `floatdyn` on the PATH, so that they run exactly as printed.
"""
import os
import re
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field


@dataclass
class Claim:
    doc: str                 # file, relative to the source tree
    shown: str               # the command as the doc prints it
    run: str = ""            # what runs (default: shown)
    fragments: list = field(default_factory=list)  # further text the doc must hold (options given apart)
    context: list = field(default_factory=list)    # the doc's text (a table row, a sentence) holding the numbers
    numbers: list = field(default_factory=list)    # quoted as printed
    percent: list = field(default_factory=list)    # quoted in %, printed as fractions
    scaled: list = field(default_factory=list)     # (value as quoted, factor from the printed unit to the quoted)
    reciprocal: list = field(default_factory=list)  # quoted as 1 / a printed number (a frequency in Hz of a period)
    heavy: bool = False


README = "README.md"
VALIDATION = "docs/validation.md"
QS_SWAY = "floatdyn decay validation/cases/case2-decay-quasi-static.yaml --dof sway --amplitude 0.1"
RAD_SWAY = "floatdyn decay validation/cases/case2-2-radiation.yaml --dof sway --amplitude 0.1"
QS_SWAY_5MM = "floatdyn decay validation/cases/case2-decay-quasi-static.yaml --dof sway --amplitude 0.005 --duration 100"
CASE1 = "floatdyn statics validation/cases/case1-statics.yaml"
EA = "--set mooring.line_types[0].EA=7.65e5"
YAW_DECAY = "floatdyn decay validation/cases/case2-decay.yaml --dof yaw --amplitude 5 --duration 30"
STICK_SLIP = " --set 'mooring.seabed.friction={model: stick_slip, stick_displacement: 0.001}'"
RAYLEIGH = "hydro.rayleigh_damping.modes=[{period: 2.307, ratio: 0.01}, {period: 3.911, ratio: 0.01}]"
OC4_CHECK = "floatdyn check validation/cases/oc4-semi.yaml"
OC4_DECAY = ("floatdyn decay validation/cases/oc4-semi.yaml --all --amplitude 10,10,1,3,3,5 --set simulation.dt=0.1 "
             "--set simulation.output_dt=0.5")
OC4_PERIODS = [
    "| surge | 10 m | 109.4 s | 109.8 s | 109.5 s | 107 s | +2.3 % | 3.6 % |",
    "| heave | 1 m | 17.13 s | 17.13 s | 17.13 s | 17.3 s | -1.0 % | 4.1 % |",
    "| roll | 3 deg | 25.59 s | 25.59 s | 27.06 s | 26.7 s | -4.2 % | 3.8 % |",
    "| pitch | 3 deg | 25.57 s | 25.57 s | 27.04 s | 26.8 s | -4.6 % | 3.7 % |",
    "| yaw | 5 deg | 77.2 s | 77.3 s | 77.3 s | about 80 s | -3.5 % | 1.3 % |",
]
CASE2_DECAY = "floatdyn decay validation/cases/case2-decay.yaml --all --amplitude 0.05,0.05,0.02,3,3,5"
CASE2_QS_DECAY = "floatdyn decay validation/cases/case2-decay-quasi-static.yaml --all --amplitude 0.05,0.05,0.02,3,3,5"
ENERGY_TABLE = [
    "| surge | 75 % | 25 % (13 + 12) | 100 % | 62.9 / 64.4 |",
    "| sway | 75 % | 25 % (13 + 12) | 100 % | 60.7 / 62.1 |",
    "| heave | 89 % | 11 % (9 + 2) | 100 % | 104.5 / 103.1 |",
    "| roll | 87 % | 13 % (11 + 2) | 100 % | 46.9 / 46.5 |",
    "| pitch | 87 % | 13 % (11 + 2) | 100 % | 46.9 / 46.5 |",
    "| yaw | 61 % | 39 % (17 + 23) | 100 % | 56.4 / 56.9 |",
]
DEG = 180.0 / 3.141592653589793  # deg per rad: the RAO command prints rad
# Case 3's RAO table.
CASE3_TABLE = ["| 1.60 | 0.577 | 0.182 | 16.89 | -8 | 15.55 | 0.182 |", "| 1.80 | 0.697 | 0.138 | 15.47 | -32 | 13.90 | 0.139 |", "| 2.00 | 0.814 | 0.288 | 13.98 | -96 | 12.38 | 0.288 |", "| 2.20 | 0.926 | 0.861 | 16.24 | -81 | 15.53 | 0.860 |", "| 2.40 | 1.024 | 1.344 | 21.35 | -48 | 21.15 | 1.344 |", "| 2.60 | 1.149 | 1.407 | 19.93 | -23 | 19.55 | 1.407 |", "| 2.80 | 1.302 | 1.279 | 18.03 | -11 | 18.28 | 1.278 |", "| 3.00 | 1.468 | 1.175 | 21.17 | -7 | 22.85 | 1.173 |"]
CASE3_RAO = "floatdyn rao validation/cases/case3-regular.yaml --periods 1.6:0.2:3.0 --height 0.06"
RHO_G_A = 1000.0 * 9.80665 * 0.03  # N/m^2: the tank deck's rho g (environment) times the wave amplitude A = H / 2
TENSION_TABLE = [
    "| 1.60 | 0.0133 | 0.0241 | 1.80 | 0.0052 | 0.0089 | 1.72 | 0.0124 | 0.0324 | 2.62 |",
    "| 1.80 | 0.0160 | 0.0269 | 1.68 | 0.0050 | 0.0080 | 1.60 | 0.0194 | 0.0408 | 2.10 |",
    "| 2.00 | 0.0177 | 0.0233 | 1.31 | 0.0046 | 0.0013 | 0.29 | 0.0292 | 0.0555 | 1.90 |",
    "| 2.20 | 0.0160 | 0.0137 | 0.85 | 0.0044 | 0.0174 | 3.93 | 0.0454 | 0.0812 | 1.79 |",
    "| 2.40 | 0.0243 | 0.0385 | 1.59 | 0.0164 | 0.0344 | 2.10 | 0.0573 | 0.0906 | 1.58 |",
    "| 2.60 | 0.0388 | 0.0549 | 1.41 | 0.0235 | 0.0385 | 1.64 | 0.0577 | 0.0862 | 1.49 |",
    "| 2.80 | 0.0467 | 0.0621 | 1.33 | 0.0256 | 0.0381 | 1.49 | 0.0609 | 0.0885 | 1.45 |",
    "| 3.00 | 0.0525 | 0.0683 | 1.30 | 0.0267 | 0.0383 | 1.44 | 0.0683 | 0.0965 | 1.41 |",
]
TENSION_DYNAMIC = ["0.0133", "0.0052", "0.0124", "0.0160", "0.0050", "0.0194", "0.0177", "0.0046", "0.0292", "0.0160",
                   "0.0044", "0.0454", "0.0243", "0.0164", "0.0573", "0.0388", "0.0235", "0.0577", "0.0467", "0.0256",
                   "0.0609", "0.0525", "0.0267", "0.0683"]
TENSION_QUASI_STATIC = ["0.0241", "0.0089", "0.0324", "0.0269", "0.0080", "0.0408", "0.0233", "0.0013", "0.0555",
                        "0.0137", "0.0174", "0.0812", "0.0385", "0.0344", "0.0906", "0.0549", "0.0385", "0.0862",
                        "0.0621", "0.0381", "0.0885", "0.0683", "0.0383", "0.0965"]
PM24 = ("floatdyn run validation/cases/case3-regular.yaml -o pm24.h5 --set simulation.duration=28.8 --set "
        "simulation.output_dt=0.05 --set \"simulation.prescribed_motion={type: harmonic, amplitude: [0.0307, 0, 0], "
        "period: 2.4, ramp_time: 4.8}\"")
PM48 = ("floatdyn run validation/cases/case3-regular.yaml -o pm48.h5 --set simulation.duration=576 --set "
        "simulation.output_dt=1 --set \"simulation.prescribed_motion={type: harmonic, amplitude: [0.0307, 0, 0], "
        "period: 48, ramp_time: 96}\"")
PM_SCRIPT = """/usr/bin/python3 -c 'import h5py, numpy as np
for name, T in (("pm24.h5", 2.4), ("pm48.h5", 48)):
    f = h5py.File(name); t = f["time"][()]; m = t >= t[-1] - 4 * T
    print(name, [round(float(np.ptp(f["mooring/%s/fairlead_tension" % l][()][m]) / 2), 4) for l in ("T1", "T2", "T3")])'"""
EA_TABLE = [
    "| dynamic decay periods surge / sway / heave / roll / pitch / yaw [s] | 6.56 / 6.58 / 2.31 / 3.91 / 3.91 / 5.53 | "
    "6.47 / 6.49 / 2.31 / 3.91 / 3.90 / 5.49 |",
    "| dynamic decay damping, same order [%] | 3.34 / 3.33 / 3.39 / 3.29 / 3.22 / 3.27 | 3.48 / 3.47 / 3.39 / 3.36 / "
    "3.29 / 3.28 |",
    "| T1 tension amplitude / (rho g A^2) [m], dynamic, T 2.0 / 3.0 s | 0.0177 / 0.0525 | 0.0181 / 0.0542 |",
]
# The case 2 tables of docs/validation.md: decays by deck, and the controlled comparison.
CASE2_TABLE = [
    "| surge | 6.559 | 3.34 | 6.529 | 3.11 |",
    "| sway | 6.580 | 3.33 | 6.533 | 3.11 |",
    "| heave | 2.307 | 3.39 | 2.249 | 3.36 |",
    "| roll | 3.914 | 3.29 | 3.830 | 2.94 |",
    "| pitch | 3.911 | 3.22 | 3.825 | 2.88 |",
    "| yaw | 5.525 | 3.27 | 5.689 | 3.30 |",
]
CONTROLLED_TABLE = [
    "| surge | 6.559, 3.34 % | 6.602, 2.71 % | 6.602, 3.01 % | +0.63 | +0.30 | 25 % |",
    "| sway | 6.580, 3.33 % | 6.606, 2.70 % | 6.606, 3.00 % | +0.63 | +0.30 | 25 % |",
    "| heave | 2.307, 3.39 % | 2.250, 3.30 % | 2.250, 3.36 % | +0.09 | +0.06 | 11 % |",
    "| roll | 3.914, 3.29 % | 3.833, 2.81 % | 3.833, 2.83 % | +0.48 | +0.02 | 13 % |",
    "| pitch | 3.911, 3.22 % | 3.827, 2.75 % | 3.827, 2.77 % | +0.47 | +0.02 | 13 % |",
    "| yaw | 5.525, 3.27 % | 5.724, 2.95 % | 5.725, 3.30 % | +0.32 | +0.35 | 39 % |",
]

# Case 4 of docs/validation.md: the paper's model in three seas, each signal's figures and those in 0.15-0.40 Hz.
CASE4 = "floatdyn run validation/cases/case4-jonswap.yaml"
CASE4_PSD = " --from 20 --segment 60 --band 0.15,0.4"
CASE4_TABLE = [
    "| wave elevation | 0.05914 m | 1.168e-05 m | - | 0.05928 m | 0.0004777 m | - | 0.02957 m | 5.841e-06 m |",
    "| surge | 0.022 m | 0.0007997 m | 0.1486, 2.673e-05 m^2/Hz | 0.02501 m | 0.002377 m | 0.1512, 0.0002091 m^2/Hz | 0.0108 m | 0.000271 m |",
    "| heave | 0.007745 m | 0.0001512 m | (edge) | 0.008355 m | 0.0005743 m | (edge) | 0.003903 m | 4.25e-05 m |",
    "| pitch | 0.0158 rad | 0.001244 rad | 0.2507, 3.064e-05 rad^2/Hz | 0.01664 rad | 0.001715 rad | 0.2508, 5.477e-05 rad^2/Hz | 0.00761 rad | 0.0004221 rad |",
]

# The stick-slip table of docs/validation.md (case 2's decays under both friction laws).
STICK_SLIP_TABLE = [
    "| surge | 3.34 / 3.33 % | 3.51 / 3.39 % | 25 / 16 % | -3.79, -1.57 / none |",
    "| sway | 3.33 / 3.32 % | 3.50 / 3.36 % | 25 / 16 % | -3.97, -2.34 / -0.36 |",
    "| heave | 3.39 / 3.39 % | 3.42 / 3.42 % | 11 / 11 % | none / none |",
    "| roll | 3.29 / 3.36 % | 3.30 / 3.30 % | 13 / 12 % | none / none |",
    "| pitch | 3.22 / 3.30 % | 3.24 / 3.25 % | 13 / 12 % | none / none |",
    "| yaw | 3.27 / 3.28 % | 3.53 / 3.29 % | 39 / 22 % | 4 of 8 / none |",
]

CLAIMS = [
    # README: the default simulation's summary (scripts/run), and the examples.
    Claim(README, "scripts/run",
          run="floatdyn run validation/cases/oc4-semi-regular.yaml -o out/oc4-semi-regular.h5",
          context=["integrator esdirk, rtol 0.001, 600 s simulated, 2401 output rows", "surge [m] 0.0858 1.1388",
                   "heave [m] 0.0000 0.4157", "pitch [deg] -0.0019 0.3431", "line1 1045.4 1165.8",
                   "steps 2401; Newton iterations 14407 (6.00 per step)"],
          numbers=["0.001", "600", "2401", "0.0858", "1.1388", "0.4157", "-0.0019", "0.3431", "1045.4", "1165.8",
                   "14407", "6.00"]),
    Claim(README, "build/floatdyn run validation/cases/oc4-semi.yaml --set 'simulation.initial={offset: "
                  "[0, 0, 1, 0, 0, 0]}' --set simulation.duration=200"),
    Claim(README, "build/floatdyn decay validation/cases/case2-decay.yaml --all --amplitude 0.05,0.05,0.02,3,3,5"),
    Claim(README, "build/floatdyn rao validation/cases/case3-regular.yaml --periods 1.6:0.2:3.0 --height 0.06 "
                  "--mooring quasi-static", heavy=True),
    Claim(README, "build/floatdyn statics validation/cases/oc4-semi-moordyn.yaml"),
    Claim(README, "build/floatdyn check validation/cases/oc4-semi-raft.yaml"),
    Claim(README, "build/floatdyn statics validation/cases/volturnus-s-windio.yaml"),
    Claim(README, "build/floatdyn sweep validation/sweeps/oc4-semi-sweep.yaml -o out/sweep", heavy=True),
    # docs/validation.md, OC4's own mooring against the MoorDyn deck, and the RAFT design's modes.
    # docs/validation.md, OC4's statics and stiffness table (check prints K and the lines; the heave in m).
    Claim(VALIDATION, "floatdyn check", run="floatdyn check validation/cases/oc4-semi.yaml",
          context=["| C33 (waterplane) | 3.821e6 N/m |", "| C44 = C55 (waterplane + buoyancy) | -3.811e8 N m/rad |",
                   "| fairlead tension, each line | 1098.6 kN |", "| line length on the seabed | 245.05 m |",
                   "| mooring K11 = K22 | 7.013e4 N/m |", "| mooring K33 | 1.908e4 N/m |",
                   "| mooring K55 | 8.67e7 N m/rad |", "| static heave | +5.6 mm |"],
          numbers=["3.821e6", "-3.811e8", "1098.6", "245.05", "7.013e4", "1.908e4", "8.67e7"], scaled=[("5.6", 1000)]),
    Claim(VALIDATION, "floatdyn check", run="floatdyn check validation/cases/oc4-semi.yaml --mooring dynamic",
          fragments=["(`--mooring dynamic`, 50 elements per line)"],
          context=["gives 1098.9 kN, heave 5.5 mm and a condensed K11 of 71.0 kN/m"],
          numbers=["1098.9"], scaled=[("5.5", 1000), ("71.0", 1e-3)]),
    # The RAFT and windIO designs' mass properties, as their tests print them.
    Claim(VALIDATION, "test `RaftFile.*`", run="build/tests/test_app --gtest_filter='RaftFile.*'",
          context=["| displaced volume (at rest) | 13,919 m^3 |",
                   "| platform mass with ballast | 1.3443e7 kg (shells and caps 3.851e6, ballast 9.592e6) |",
                   "| centre of gravity z | -13.48 m |", "| roll = pitch inertia about the CoG | 6.54e9 kg m^2 |",
                   "| yaw inertia about the CoG | 1.169e10 kg m^2 |"],
          numbers=["13,919", "1.3443e7", "3.851e6", "9.592e6", "-13.48", "6.54e9", "1.169e10"]),
    Claim(VALIDATION, "tests `WindioFile.*`", run="build/tests/test_app --gtest_filter='WindioFile.*'",
          context=["| displaced volume (at rest) | 20,205.9 m^3 |",
                   "| platform mass with ballast | 1.7676e7 kg (shells, bulkheads and end caps 4.246e6, slurry 2.540e6,",
                   "| centre of gravity z | -14.68 m |", "| roll = pitch inertia about the CoG | 1.294e10 kg m^2 |",
                   "| yaw inertia about the CoG | 2.392e10 kg m^2 |"],
          numbers=["20,205.9", "1.7676e7", "4.246e6", "2.540e6", "-14.68", "1.294e10", "2.392e10"]),
    # OC4 with potential flow: the frequency-domain modes and the coupled time-domain model, as their tests print them.
    Claim(VALIDATION, "`tests/app/test_potential_flow_oc4.cpp`", run="build/tests/test_app --gtest_filter='Oc4PotentialFlow.*'",
          context=["| hydrostatics C_33 / C_44 = C_55 | 3.8207e6 N/m / -3.8109e8 N m/rad (wetted strips) | 3.8203e6 / -3.8072e8 (.hst) |",
                   "| surge (M + A)_11, K_11 | 2.130e7 kg, 7.013e4 N/m | 2.282e7 kg",
                   "| surge period | 109.8 s (+2.6 %) | 113.7 s (+6.3 %) |",
                   "| heave (M + A)_33, K_33 | 2.853e7 kg, 3.840e6 N/m | 2.903e7 kg, 3.839e6 N/m |",
                   "| heave period | 17.13 s (-1.0 %) | 17.28 s (-0.13 %) |",
                   "| pitch (I + A)_55, K_55 | 1.980e10 kg m^2, 1.069e9 N m/rad | 2.041e10 kg m^2, 1.069e9 N m/rad |",
                   "| pitch period (coupled mode) | 25.57 s (-4.6 %) | 25.49 s (-4.9 %) |",
                   "surge 1.2e-5, heave 5.6e-4, pitch 5.9e-6"],
          numbers=["3.8207e6", "-3.8109e8", "3.8203e6", "-3.8072e8", "2.130e7", "7.013e4", "2.282e7", "109.8",
                   "113.7", "2.853e7", "3.840e6", "2.903e7", "3.839e6", "17.13", "17.28", "1.980e10", "1.069e9",
                   "2.041e10", "25.57", "25.49"],
          scaled=[("1.2e-5", 0.01), ("5.6e-4", 0.01), ("5.9e-6", 0.01)]),
    Claim(VALIDATION, "`tests/app/test_potential_flow_oc4.cpp`",
          run="build/tests/test_app --gtest_filter='Oc4PotentialFlow.LinearRadiationDecayHasTheDampingRatioOfB'",
          context=["| heave, T 17.28 s | 5.628e-4 | 5.485e-4 (-2.5 %) | 4.826e-4 (-14 %) |",
                   "| pitch, T 27.44 s | 4.183e-5 | 4.171e-5 (-0.3 %) | -5.4e-4"],
          numbers=["17.28", "27.44"],
          scaled=[("5.628e-4", 0.01), ("5.485e-4", 0.01), ("4.826e-4", 0.01), ("4.183e-5", 0.01), ("4.171e-5", 0.01),
                  ("-5.4e-4", 0.01)]),
    Claim(VALIDATION, "`tests/app/test_potential_flow_coupled.cpp`",
          run="build/tests/test_app --gtest_filter='PotentialFlowCoupled.*'",
          context=["| surge period | 109.8 s (+2.6 %) | 112.85 s (+5.5 %; state-space memory, dt 0.5 s) | 113.70 s (+6.3 %) |",
                   "| heave period | 17.13 s (-1.0 %) | 17.280 s (-0.12 %; convolution, dt 0.1 s) | 17.278 s (-0.13 %) |",
                   "| 25.494 s (-4.9 %; convolution, six periods) | 25.489 s (-4.9 %) |",
                   "| 5.472e-4 | 5.628e-4 (B at the mode) |",
                   "`hydrostatics: wamit` 3.8394e6 / 1.0692e9; `hydrostatics: members` 3.8398e6 / 1.0688e9",
                   "the damping ratio of B at the mode within -2.8 %",
                   "equals the platform's loss of energy within 0.05 %"],
          numbers=["112.85", "113.70", "17.280", "17.278", "25.494", "25.489", "3.8394e6", "1.0692e9", "3.8398e6",
                   "1.0688e9", "-2.8", "0.05"],
          scaled=[("5.472e-4", 0.01), ("5.628e-4", 0.01)]),
    # The MoorDyn deck's table: the heaves (statics prints m), the same length on oc4-semi.yaml, dynamic lines.
    Claim(VALIDATION, "floatdyn statics validation/cases/oc4-semi.yaml",
          context=["| oc4-semi.yaml (835.5 m), catenary | 1098.6 kN | 245.1 m | +5.6 mm |"], scaled=[("5.6", 1000)]),
    Claim(VALIDATION, "floatdyn statics validation/cases/oc4-semi-moordyn.yaml",
          context=["| the MoorDyn deck (835.35 m), catenary | 1105.4 kN | 242.9 m | +3.9 mm |"], scaled=[("3.9", 1000)]),
    Claim(VALIDATION, "floatdyn statics validation/cases/oc4-semi.yaml",
          run="floatdyn statics validation/cases/oc4-semi.yaml" +
              "".join(f" --set mooring.lines[{k}].length=835.35" for k in range(3)),
          context=["| oc4-semi.yaml with `length: 835.35`, catenary | 1105.4 kN (equal to 1e-6) | 242.9 m | +3.9 mm |"],
          numbers=["1105.4", "242.9"], scaled=[("3.9", 1000)]),
    Claim(VALIDATION, "floatdyn statics validation/cases/oc4-semi-moordyn.yaml",
          run="floatdyn statics validation/cases/oc4-semi-moordyn.yaml --mooring dynamic",
          fragments=["(`--mooring dynamic`)"],
          context=["| the MoorDyn deck, dynamic lines of its 20 segments (`--mooring dynamic`) | 1104.3 kN (-0.10 %) | 250.6 m | +4.2 mm |"],
          numbers=["1104.3", "250.6"], scaled=[("4.2", 1000)]),
    Claim(VALIDATION, "floatdyn statics validation/cases/oc4-semi.yaml",
          context=["| oc4-semi.yaml (835.5 m), catenary | 1098.6 kN | 245.1 m | +5.6 mm |"], numbers=["1098.6", "245.1"]),
    Claim(VALIDATION, "floatdyn statics validation/cases/oc4-semi-moordyn.yaml",
          context=["| the MoorDyn deck (835.35 m), catenary | 1105.4 kN | 242.9 m | +3.9 mm |"],
          numbers=["1105.4", "242.9"]),
    Claim(VALIDATION, "floatdyn statics validation/cases/volturnus-s-windio.yaml",
          context=["finds the equilibrium at heave -0.2 mm, surge 0.36 m and pitch -1.33 deg",
                   "fairlead tensions 2427.0, 2440.6 and 2440.6 kN"],
          numbers=["0.36", "-1.33", "2427.0", "2440.6"]),
    Claim(VALIDATION, "floatdyn check validation/cases/oc4-semi-raft.yaml",
          context=["has the coupled modes surge 126.2 s, heave 16.6 s, pitch 24.9 s"], numbers=["126.2", "16.6", "24.9"]),
    # docs/validation.md, OC4 free decay.
    Claim(VALIDATION, "floatdyn decay validation/cases/oc4-semi.yaml --all --amplitude 10,10,1,3,3,5 "
                      "--set simulation.dt=0.1 --set simulation.output_dt=0.5",
          context=["(period [s], damping ratio: surge 109.41, 0.0362; heave 17.13, 0.0408; roll 25.59, 0.0375; "
                   "pitch 25.57, 0.0372; yaw 77.24, 0.0127; sway 109.53, 0.0363)"],
          numbers=["109.41", "0.0362", "17.13", "0.0408", "25.59", "0.0375", "25.57", "0.0372", "77.24", "0.0127",
                   "109.53", "0.0363"]),
    # The OC4 periods table: the decay's periods and damping, check's coupled modes and uncoupled estimates.
    Claim(VALIDATION, OC4_DECAY, context=OC4_PERIODS, numbers=["109.4", "17.13", "25.59", "25.57", "77.2"],
          percent=["3.6", "4.1", "3.8", "3.7", "1.3"]),
    Claim(VALIDATION, "floatdyn check", run="floatdyn check validation/cases/oc4-semi.yaml", context=OC4_PERIODS,
          numbers=["109.8", "109.5", "17.13", "25.59", "27.06", "25.57", "27.04", "77.3"]),
    Claim(VALIDATION, "floatdyn check", run="floatdyn check validation/cases/oc4-semi.yaml",
          context=["The uncoupled estimate 2 pi sqrt((I + A)_55 / K_55) = 27.0 s", "(surge 10.2 m per rad:"],
          numbers=["27.0", "10.2"]),
    # The heave plates' two coefficients, each taken out.
    Claim(VALIDATION, OC4_CHECK + ' --set "platform.members[1].Ca=[1,1,1,1]"',
          context=["the coupled surge\n  mode is 126.4 s (+18 %) and yaw 89.1 s"], numbers=["126.4", "89.1"]),
    Claim(VALIDATION, OC4_CHECK + ' --set "platform.members[1].CaEndRot=[0,0,0,0]"',
          context=["the coupled pitch mode from 25.37 s (-5.3 %;"], numbers=["25.37"]),
    # Froude scaling: the 1/50 deck's decays.
    Claim(VALIDATION, "floatdyn decay validation/cases/oc4-semi-1to50.yaml --all --amplitude 0.2,0.2,0.02,3,3,5",
          context=["| surge | 15.47 x 7.071", "| heave | 2.42 x 7.071", "| pitch | 3.62 x 7.071", "| yaw | 10.92 x 7.071",
                   "the digits printed (3.62 / 4.08 / 3.72 / 1.27 %)"],
          numbers=["15.47", "2.42", "3.62", "10.92"], percent=["3.62", "4.08", "3.72", "1.27"]),
    # Case 2's yaw decay and its seabed friction: as the deck, with a slower regularisation, without friction.
    Claim(VALIDATION, YAW_DECAY, context=["gives 3.27 % with\nfriction 0.5", "instead of 5.52 s"],
          numbers=["5.52"], percent=["3.27"]),
    Claim(VALIDATION, YAW_DECAY, run=YAW_DECAY + ' --set "mooring.seabed={contact: penalty, friction_velocity: 0.001}"',
          fragments=['`--set "mooring.seabed={contact: penalty, friction_velocity: 0.001}"`'],
          context=["2.75 % with 1 mm/s"], percent=["2.75"]),
    Claim(VALIDATION, YAW_DECAY, run=YAW_DECAY + " --set mooring.line_types[0].seabed_friction=0",
          fragments=["`--set mooring.line_types[0].seabed_friction=0`"],
          context=["and 3.94 % without friction", "period 6.06 s instead of 5.52 s"], numbers=["6.06"], percent=["3.94"]),
    # Case 2's energy budget (decay prints each source's share and the total, J; the table has mJ taken out).
    Claim(VALIDATION, CASE2_DECAY, context=ENERGY_TABLE,
          numbers=["75", "25", "13", "12", "89", "11", "9", "2", "87", "61", "39", "17", "23"],
          scaled=[("62.9", -1000), ("60.7", -1000), ("104.5", -1000), ("46.9", -1000), ("56.4", -1000)]),
    Claim(VALIDATION, CASE2_QS_DECAY, context=ENERGY_TABLE, numbers=["100"],
          scaled=[("64.4", -1000), ("62.1", -1000), ("103.1", -1000), ("46.5", -1000), ("56.9", -1000)]),
    # Case 2.2: the text decay's periods; the 5 mm releases (OC4 1/50 in its test, the tank deck by the command).
    Claim(VALIDATION, "floatdyn decay validation/cases/case2-decay-quasi-static.yaml --dof sway --amplitude 0.1 --duration 40 --json",
          run=QS_SWAY + " --duration 40", context=["without `--json` it prints 6.51 / 6.50 s"], numbers=["6.51"]),
    Claim(VALIDATION, "floatdyn decay validation/cases/case2-decay-quasi-static.yaml --dof sway --amplitude 0.1 --duration 40 --json",
          run=RAD_SWAY + " --duration 40", context=["without `--json` it prints 6.51 / 6.50 s"], numbers=["6.50"]),
    Claim(VALIDATION, "test\n`Damping.RadiationDampingRaisesTheSwayDecayDampingAsALinearDamperPredicts`",
          run="build/tests/test_app --gtest_filter='Damping.RadiationDampingRaisesTheSwayDecayDampingAsALinearDamperPredicts'",
          context=["of the 1/50 OC4 deck from 0.17 to 4.02 %"], numbers=["0.17", "4.02"]),
    Claim(VALIDATION, QS_SWAY_5MM, context=["goes from 0.34 to 3.39 %", "drops from 6.52 to 6.18 s"],
          numbers=["6.52"], percent=["0.34"]),
    Claim(VALIDATION, QS_SWAY_5MM, run=QS_SWAY_5MM.replace("case2-decay-quasi-static", "case2-2-radiation"),
          fragments=["the same with `case2-2-radiation.yaml`) goes from"],
          context=["goes from 0.34 to 3.39 %", "drops from 6.52 to 6.18 s"], numbers=["6.18"], percent=["3.39"]),
    # The chain's physical EA: case 2's decays (the text output's digits) and case 3's T1 at 2.0 and 3.0 s.
    Claim(VALIDATION, CASE2_DECAY, context=EA_TABLE, numbers=["6.56", "6.58", "2.31", "3.91", "5.53"]),
    Claim(VALIDATION, CASE2_DECAY, run=CASE2_DECAY + " " + EA, fragments=["(`" + EA + "`, which"], context=EA_TABLE,
          numbers=["6.47", "6.49", "2.31", "3.91", "3.90", "5.49"],
          percent=["3.48", "3.47", "3.39", "3.36", "3.29", "3.28"], heavy=True),
    Claim(VALIDATION, CASE3_RAO, run="floatdyn rao validation/cases/case3-regular.yaml --periods 2.0,3.0 --height 0.06 "
                                     "--json " + EA,
          fragments=["(`" + EA + "`, which"], context=EA_TABLE,
          scaled=[("0.0181", 1.0 / RHO_G_A), ("0.0542", 1.0 / RHO_G_A)], heavy=True),
    # The sway mode's roll, and case 4's coupled pitch mode in Hz, from check.
    Claim(VALIDATION, "floatdyn check", run="floatdyn check validation/cases/case2-2-radiation.yaml",
          context=["the sway mode carries 0.33 rad of roll per m"], numbers=["0.33"]),
    Claim(VALIDATION, "floatdyn check", run="floatdyn check validation/cases/case4-jonswap.yaml",
          context=["(the coupled pitch mode of `check` is at 0.259 Hz)"], reciprocal=["0.259"]),
    # Case 1: T1 by model and EA (fairlead, anchor, on the floor).
    Claim(VALIDATION, CASE1, run=CASE1 + " --json", context=["| dynamic, 50 elements (the deck) | 1.0e4 N (the deck) | none | 4.958 | 3.212 | 4.96 |"], numbers=["4.958", "3.212", "4.96"]),
    Claim(VALIDATION, CASE1, run=CASE1 + " --json --mooring quasi-static", fragments=["`--mooring quasi-static`"],
          context=["| quasi-static catenary | 1.0e4 N | `--mooring quasi-static` | 4.947 | 0.106 | 4.97 |"], numbers=["4.947", "0.106", "4.97"]),
    Claim(VALIDATION, CASE1, run=CASE1 + " --json " + EA, fragments=["`" + EA + "`"],
          context=["| dynamic, 50 elements | 7.65e5 N | `--set mooring.line_types[0].EA=7.65e5` | 5.000 | 3.254 | 4.96 |"], numbers=["5.000", "3.254", "4.96"]),
    Claim(VALIDATION, CASE1, run=CASE1 + " --json --mooring quasi-static " + EA,
          fragments=["`--mooring quasi-static " + EA + "`"], context=["| quasi-static catenary | 7.65e5 N | `--mooring quasi-static --set mooring.line_types[0].EA=7.65e5` | 4.979 | 0.146 | 4.96 |"], numbers=["4.979", "0.146", "4.96"]),
    # Case 2.2: sway decay without and with the radiation damper, 40 s and the decay's own record length.
    Claim(VALIDATION, QS_SWAY + " --duration 40 --json", context=["(period 6.5098 s, damping ratio 0.04294)"] + ["| without radiation damping | T 6.510 s, zeta 4.29 % | 5.35 % | 9.0 % |"],
          numbers=["6.5098", "0.04294", "6.510"], percent=["4.29"]),
    Claim(VALIDATION, QS_SWAY + " --duration 40 --json", run=RAD_SWAY + " --duration 40 --json",
          fragments=["the same with `case2-2-radiation.yaml` (6.5015 s, 0.06237)"],
          context=["(6.5015 s, 0.06237)"] + ["| with 4.1 kg/s (surge, sway) | T 6.501 s, zeta 6.24 % | 9.46 % | 9.0 % |"],
          numbers=["6.5015", "0.06237", "6.501"], percent=["6.24"]),
    Claim(VALIDATION, QS_SWAY + " --duration 40 --json", run=QS_SWAY + " --json", fragments=["Without `--duration`"],
          context=["prints periods 6.531 / 6.490 s (6.5308 / 6.4904 with `--json`) with the same damping ratios"],
          numbers=["6.5308", "6.531"]),
    Claim(VALIDATION, QS_SWAY + " --duration 40 --json", run=RAD_SWAY + " --json", fragments=["Without `--duration`"],
          context=["prints periods 6.531 / 6.490 s (6.5308 / 6.4904 with `--json`) with the same damping ratios"],
          numbers=["6.4904", "6.490"]),
    # Case 2.2 band-passed, 100 s: raw and band-passed cycles, release cycle, first three cycles, the fit.
    Claim(VALIDATION, QS_SWAY + " --duration 100 --json",
          context=["| without radiation damping | 6.79, 1.75, 4.34, 5.65, -0.57, 1.35, 4.99, 0.58 | 6.41, 4.45, 3.40, 2.90, 2.44, 2.10, 1.83, 1.64 |", "| without radiation damping | 11.83 % | 4.29 % | 4.75 % | 0.05 %, 1.53 |"],
          numbers=["1.53"],
          percent=["6.79", "1.75", "4.34", "5.65", "-0.57", "1.35", "4.99", "0.58",
                   "6.41", "4.45", "3.40", "2.90", "2.44", "2.10", "1.83", "1.64",
                   "11.83", "4.29", "4.75", "0.05"]),
    Claim(VALIDATION, QS_SWAY + " --duration 100 --json", run=RAD_SWAY + " --duration 100 --json",
          fragments=["and the same with `case2-2-radiation.yaml`, also print each cycle's"],
          context=["| with 4.1 kg/s | 10.13, 2.84, 5.73, 10.48, -0.20, 1.79, 8.71, 4.41 | 8.35, 6.73, 5.62, 5.10, 4.71, 4.42, 4.22, 4.08 |", "| with 4.1 kg/s | 14.16 % | 6.24 % | 6.90 % | 3.69 %, 1.45 |"],
          numbers=["1.45"],
          percent=["10.13", "2.84", "5.73", "10.48", "-0.20", "1.79", "8.71", "4.41",
                   "8.35", "6.73", "5.62", "5.10", "4.71", "4.42", "4.22", "4.08",
                   "14.16", "6.24", "6.90", "3.69"]),
    # Cases 2.1-2.6 and the energy budget: the dynamic deck's decays.
    Claim(VALIDATION, CASE2_DECAY, run=CASE2_DECAY + " --json", fragments=["`--json` has them"],
          context=CASE2_TABLE,
          numbers=["6.559", "6.580", "2.307", "3.914", "3.911", "5.525"],
          percent=["3.34", "3.33", "3.39", "3.29", "3.22", "3.27"]),
    Claim(VALIDATION, CASE2_QS_DECAY, run=CASE2_QS_DECAY + " --json", fragments=["`--json` has them"],
          context=CASE2_TABLE,
          numbers=["6.529", "6.533", "2.249", "3.830", "3.825", "5.689"],
          percent=["3.11", "3.11", "3.36", "2.94", "2.88", "3.30"]),
    # The controlled comparison: (b) the catenary with the dynamic deck's EA and drag, (c) (b) + C_D^mooring.
    Claim(VALIDATION, "floatdyn decay ... --all --amplitude 0.05,0.05,0.02,3,3,5 --json",
          run="floatdyn decay validation/cases/case2-decay.yaml --mooring quasi-static --all "
              "--amplitude 0.05,0.05,0.02,3,3,5 --json",
          fragments=["(b) `case2-decay.yaml --mooring quasi-static`"],
          context=CONTROLLED_TABLE,
          numbers=["6.602", "6.606", "2.250", "3.833", "3.827", "5.724"],
          percent=["2.71", "2.70", "3.30", "2.81", "2.75", "2.95"]),
    Claim(VALIDATION, "floatdyn decay ... --all --amplitude 0.05,0.05,0.02,3,3,5 --json",
          run="floatdyn decay validation/cases/case2-decay-quasi-static.yaml --set \"mooring.line_types[0].EA=1e4\" "
              "--all --amplitude 0.05,0.05,0.02,3,3,5 --json",
          fragments=["(c) `case2-decay-quasi-static.yaml --set \"mooring.line_types[0].EA=1e4\"`"],
          context=CONTROLLED_TABLE,
          numbers=["6.602", "6.606", "2.250", "3.833", "3.827", "5.725"],
          percent=["3.01", "3.00", "3.36", "2.83", "2.77", "3.30"]),
    # The Rayleigh bracket of the controlled comparison: (a) and (b) with 1 % on heave and pitch.
    Claim(VALIDATION, "floatdyn decay validation/cases/case2-decay.yaml --all --amplitude 0.05,0.05,0.02,3,3,5 --json "
                      "--set \"" + RAYLEIGH + "\"",
          context=["| (a) dynamic: T [s], zeta | 6.574, 4.05 % | 6.594, 4.06 % | 2.307, 4.03 % | 3.917, 3.91 % | "
                   "3.914, 3.84 % | 5.513, 3.88 % |"],
          numbers=["6.574", "6.594", "2.307", "3.917", "3.914", "5.513"],
          percent=["4.05", "4.06", "4.03", "3.91", "3.84", "3.88"]),
    Claim(VALIDATION, "floatdyn decay validation/cases/case2-decay.yaml --mooring quasi-static --all --amplitude "
                      "0.05,0.05,0.02,3,3,5 --json --set \"" + RAYLEIGH + "\"",
          context=["| (b) quasi-static, same EA and drag | 6.605, 3.59 % | 6.609, 3.59 % | 2.250, 3.96 % | 3.843, 3.47 % | "
                   "3.828, 3.42 % | 5.726, 3.75 % |"],
          numbers=["6.605", "6.609", "2.250", "3.843", "3.828", "5.726"],
          percent=["3.59", "3.59", "3.96", "3.47", "3.42", "3.75"]),
    # The yaw decay's drift with the regularised friction, gone with the stick-slip law (issue 12).
    Claim(VALIDATION, YAW_DECAY,
          context=["centre of each three extrema after the release, 0.4772, 0.3921, 0.3888, 0.3488 deg, and half-cycle "
                   "damping ratios alternating 13.41, -2.89, 12.85, -5.09 %", "the lines' share from 38 % to 22 %",
                   "3.27 % and 3.28 %"],
          numbers=["0.4772", "0.3921", "0.3888", "0.3488", "13.41", "-2.89", "12.85", "-5.09", "38"], percent=["3.27"]),
    Claim(VALIDATION, YAW_DECAY + STICK_SLIP,
          context=["centres 0.0380, -0.0145, 0.0164, -0.0042 deg and half-cycle ratios 6.00, 4.84, 4.32, 3.65, 3.46, "
                   "2.92 %", "the lines' share from 38 % to 22 %", "3.27 % and 3.28 %"],
          numbers=["0.0380", "-0.0145", "0.0164", "-0.0042", "6.00", "4.84", "4.32", "3.65", "3.46", "2.92", "22"],
          percent=["3.28"]),
    Claim(VALIDATION, YAW_DECAY, run=YAW_DECAY + " --json", fragments=["(`--json`, `\"line_seabed\"`)"],
          context=["falls from -0.0109 J to -0.00077 J"], numbers=["-0.0109"]),
    Claim(VALIDATION, YAW_DECAY + STICK_SLIP, run=YAW_DECAY + STICK_SLIP + " --json",
          fragments=["(`--json`, `\"line_seabed\"`)"], context=["falls from -0.0109 J to -0.00077 J"],
          numbers=["-0.00077"]),
    Claim(VALIDATION, "floatdyn decay validation/cases/case2-decay.yaml --all --amplitude 0.05,0.05,0.02,3,3,5",
          context=STICK_SLIP_TABLE,
          percent=["3.34", "3.33", "3.39", "3.29", "3.22", "3.27", "3.51", "3.50", "3.42", "3.30", "3.24", "3.53"],
          numbers=["25", "11", "13", "39", "-3.79", "-1.57", "-3.97", "-2.34"]),
    Claim(VALIDATION, "floatdyn decay validation/cases/case2-decay.yaml --all --amplitude 0.05,0.05,0.02,3,3,5"
                      + STICK_SLIP,
          context=STICK_SLIP_TABLE,
          percent=["3.33", "3.32", "3.39", "3.36", "3.30", "3.28", "3.39", "3.36", "3.42", "3.25", "3.29"],
          numbers=["16", "11", "12", "22", "-0.36"]),
    Claim(VALIDATION, CASE4 + " -o out/case4-qs.h5 --quiet --set mooring.model=quasi-static --set simulation.duration=300 "
                      "--set environment.waves.components=100 --set simulation.dt=0.01 && "
                      "floatdyn spectrum out/case4-qs.h5" + CASE4_PSD,
          context=["| wave elevation | 0.05912 m | 1.34 | 1.062e-05 m | - |", "| surge | 0.02299 m | 1.34 | 0.0007713 m | 0.1490 |",
                   "| heave | 0.008373 m | 1.34 | 0.0001522 m | (the band's edge) |",
                   "| pitch | 0.01551 rad | 1.34 | 0.001455 rad | 0.2586 |"],
          numbers=["0.05912", "1.062e-05", "0.02299", "0.0007713", "0.1490", "0.008373", "0.0001522", "0.01551",
                   "0.001455", "0.2586"]),
    Claim(VALIDATION, CASE4 + " -o out/case4.h5 --quiet && floatdyn spectrum out/case4.h5" + CASE4_PSD,
          context=[CASE4_TABLE[0][:CASE4_TABLE[0].index(" | 0.05928")], CASE4_TABLE[1][:CASE4_TABLE[1].index(" | 0.02501")],
                   CASE4_TABLE[2][:CASE4_TABLE[2].index(" | 0.008355")], CASE4_TABLE[3][:CASE4_TABLE[3].index(" | 0.01664")]],
          numbers=["0.05914", "1.168e-05", "0.022", "0.0007997", "0.1486", "2.673e-05", "0.007745", "0.0001512",
                   "0.0158", "0.001244", "0.2507", "3.064e-05"], heavy=True),
    Claim(VALIDATION, "floatdyn run validation/cases/case4-low-frequency.yaml -o out/case4-lf.h5 --quiet && "
                      "floatdyn spectrum out/case4-lf.h5" + CASE4_PSD,
          context=CASE4_TABLE + ["sqrt(S_pitch / S_wave), is 7.296 rad/m"],
          numbers=["0.05928", "0.0004777", "0.02501", "0.002377", "0.1512", "0.0002091", "0.008355", "0.0005743",
                   "0.01664", "0.001715", "0.2508", "5.477e-05", "7.296"], heavy=True),
    Claim(VALIDATION, CASE4 + " -o out/case4-h3.h5 --quiet --set environment.waves.hs=0.03 && "
                      "floatdyn spectrum out/case4-h3.h5" + CASE4_PSD,
          context=CASE4_TABLE, numbers=["0.02957", "5.841e-06", "0.0108", "0.000271", "0.003903", "4.25e-05", "0.00761",
                                        "0.0004221"], heavy=True),
    Claim(VALIDATION, "floatdyn rao validation/cases/case3-regular.yaml --periods 1.6:0.2:3.0 --height 0.06 --json",
          context=CASE3_TABLE,
          numbers=["0.577", "0.182", "0.697", "0.138", "0.814", "0.288", "0.926", "0.861", "1.024", "1.344", "1.149",
                   "1.407", "1.302", "1.279", "1.468", "1.175"],
          scaled=[(v, DEG) for v in ["16.89", "15.47", "13.98", "16.24", "21.35", "19.93", "18.03", "21.17",
                                     "-8", "-32", "-96", "-81", "-48", "-23", "-11", "-7"]], heavy=True),
    Claim(VALIDATION, "floatdyn rao validation/cases/case3-regular.yaml --periods 1.6:0.2:3.0 --height 0.06 --json",
          run="floatdyn rao validation/cases/case3-regular.yaml --periods 1.6:0.2:3.0 --height 0.06 --json --dynpre off",
          fragments=["[--dynpre off]"], context=CASE3_TABLE,
          numbers=["0.182", "0.139", "0.288", "0.860", "1.344", "1.407", "1.278", "1.173"],
          scaled=[(v, DEG) for v in ["15.55", "13.90", "12.38", "15.53", "21.15", "19.55", "18.28", "22.85"]],
          heavy=True),
    # Case 3's tension RAOs (the rao command prints N/m per m of wave amplitude; the table divides by rho g A).
    Claim(VALIDATION, CASE3_RAO, run=CASE3_RAO + " --json", context=TENSION_TABLE,
          scaled=[(v, 1.0 / RHO_G_A) for v in TENSION_DYNAMIC], heavy=True),
    Claim(VALIDATION, CASE3_RAO, run=CASE3_RAO + " --json --set mooring.model=quasi-static",
          fragments=["without `--set mooring.model=quasi-static`"], context=TENSION_TABLE,
          scaled=[(v, 1.0 / RHO_G_A) for v in TENSION_QUASI_STATIC], heavy=True),
    # The lines alone in the same fairlead motion: the two runs and the doc's script, which prints the amplitudes.
    Claim(VALIDATION, PM24, run=PM24 + " && " + PM48 + " && " + PM_SCRIPT,
          context=["T1 0.2626 / 0.3553 N, T2 0.0964 / 0.1287 N, T3 0.3574 / 0.4816 N"],
          numbers=["0.2626", "0.3553", "0.0964", "0.1287", "0.3574", "0.4816"], heavy=True),
    Claim(VALIDATION, PM48, run=PM48.replace("pm48.h5", "pmqs48.h5") + " --mooring quasi-static && " +
                                PM_SCRIPT.replace('("pm24.h5", 2.4), ("pm48.h5", 48)', '("pmqs48.h5", 48),'),
          fragments=["quasi-static`, `-o pmqs48.h5`"], context=["gives 0.3518, 0.1283 and 0.4825 N"],
          numbers=["0.3518", "0.1283", "0.4825"], heavy=True),
]

DOCS = [README, VALIDATION]
COMMAND = re.compile(r"^(?:build/)?floatdyn (?:run|statics|check|decay|rao|study|spectrum|catenary|sweep)\b")
# A synopsis names placeholders instead of files: MODEL.yaml, RESULT.h5, [options], (a | b), ..., or no file.
SYNOPSIS = re.compile(r"\b(?:MODEL|RESULT|FILE|PSD|SWEEP|DIR)\b|\[|\.\.\.|\||\bX\b")
NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


def normalise(text):
    return re.sub(r"\s+", " ", text.replace("\\\n", " ")).strip()


def doc_commands(text):
    """Inline code spans and indented code lines (with their continuations) that start with floatdyn."""
    found = [m.group(1) for m in re.finditer(r"`([^`]+)`", text) if COMMAND.match(normalise(m.group(1)))]
    lines = text.split("\n")
    i = 0
    while i < len(lines):
        if lines[i].startswith("    ") and COMMAND.match(lines[i].strip()):
            command = lines[i].strip()
            while command.endswith("\\") and i + 1 < len(lines):
                i += 1
                command = command[:-1] + " " + lines[i].strip()
            found.append(command)
        i += 1
    return [normalise(c) for c in found]


def is_synopsis(command):
    if SYNOPSIS.search(command):
        return True
    return not re.search(r"\.(?:yaml|h5)\b|--span", command)


def decimals(s):
    mantissa = re.split(r"[eE]", s)[0]
    return len(mantissa.split(".")[1]) if "." in mantissa else 0


def printed(value, output_numbers, scale):
    """value (as the doc quotes it: 0.0158, or 3.064e-05 in exponent form) is some output number rounded to the
    doc's digits; thousands separators (13,919) are dropped."""
    value = value.replace(",", "")
    d = decimals(value)
    if re.search(r"[eE]", value):
        return any(float(f"{x * scale:.{d}e}") == float(value) for x in output_numbers)
    return any(f"{x * scale:.{d}f}" == value for x in output_numbers)


RESULTS = {}  # command -> its completed process: claims that quote the same command run it once


def run_claim(claim, binary, scratch):
    command = claim.run or claim.shown
    if command not in RESULTS:
        env = dict(os.environ, PATH=os.path.join(scratch, "bin") + os.pathsep + os.environ["PATH"])
        RESULTS[command] = subprocess.run(["bash", "-c", command], cwd=scratch, env=env, capture_output=True,
                                          text=True, timeout=1800)
    result = RESULTS[command]
    problems = []
    if result.returncode != 0:
        problems.append(f"exit status {result.returncode}: {result.stderr.strip()[-300:]}")
        return problems
    numbers = []
    for token in NUMBER.findall(result.stdout):
        try:
            numbers.append(float(token))
        except ValueError:
            pass
    for value in claim.numbers:
        if not printed(value, numbers, 1.0):
            problems.append(f"{value} is not printed")
    for value in claim.percent:
        if not printed(value, numbers, 100.0):
            problems.append(f"{value} % is not printed (as a fraction)")
    for value, factor in claim.scaled:
        if not printed(value, numbers, factor):
            problems.append(f"{value} is not printed (as {value} / {factor:g})")
    for value in claim.reciprocal:
        if not printed(value, [1.0 / x for x in numbers if x != 0.0], 1.0):
            problems.append(f"{value} is not printed (as its reciprocal)")
    return problems


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    binary, source = os.path.abspath(argv[1]), os.path.abspath(argv[2])
    heavy_only = "--heavy-only" in argv
    heavy = "--heavy" in argv or heavy_only
    only = argv[argv.index("--only") + 1] if "--only" in argv else None
    texts = {doc: open(os.path.join(source, doc)).read() for doc in DOCS}
    flat = {doc: normalise(text) for doc, text in texts.items()}
    failures = []

    # Every command in the docs has a claim (or is a synopsis).
    shown = {(c.doc, normalise(c.shown)) for c in CLAIMS}
    for doc, text in texts.items():
        for command in doc_commands(text):
            if not is_synopsis(command) and (doc, command) not in shown:
                failures.append(f"{doc}: `{command}` has no claim in tests/docs/doc_claims.py")
    # Every claim's command, fragments and context are in its doc, and its numbers in its context.
    for c in CLAIMS:
        for text in [c.shown] + c.fragments + c.context:
            if normalise(text) not in flat[c.doc]:
                failures.append(f"{c.doc}: `{text}` (claim `{c.shown}`) is not in the doc")
        where = [normalise(t) for t in c.context] or [flat[c.doc]]
        for value in c.numbers + c.percent + [v for v, _ in c.scaled] + c.reciprocal:
            token = re.compile(r"(?<![\d.])" + re.escape(value) + r"(?![\d])")
            if not any(token.search(w) for w in where):
                failures.append(f"{c.doc}: {value} (claim `{c.shown}`) is not in its context in the doc")

    with tempfile.TemporaryDirectory(prefix="doc-claims-") as scratch:
        os.symlink(os.path.join(source, "validation"), os.path.join(scratch, "validation"))
        for d in ("out", "bin", "build"):
            os.mkdir(os.path.join(scratch, d))
        os.symlink(binary, os.path.join(scratch, "bin", "floatdyn"))
        os.symlink(binary, os.path.join(scratch, "build", "floatdyn"))
        # the test binaries (a claim may quote what a test prints: build/tests/test_app --gtest_filter=...)
        os.symlink(os.path.join(os.path.dirname(binary), "tests"), os.path.join(scratch, "build", "tests"))
        ran = skipped = 0
        for c in CLAIMS:
            command = c.run or c.shown
            if (c.heavy and not heavy) or (heavy_only and not c.heavy) or (only and only not in command):
                skipped += 1
                continue
            ran += 1
            for problem in run_claim(c, binary, scratch):
                failures.append(f"{c.doc}: `{command}`: {problem}")
    for f in failures:
        print("FAIL", f)
    print(f"{ran} claims run, {skipped} skipped (heavy or filtered), {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
