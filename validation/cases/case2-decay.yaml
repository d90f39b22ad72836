# Paper cases 2.1-2.6 (Table 3): free decay in still water in surge, sway, heave, roll, pitch and yaw:
# natural periods and damping ratios (the paper's Fig. 5 and 6), with the paper's final model: dynamic
# mooring (50 elements per line, C_d^D = 0.86, seabed contact and friction), DynPre (mirai-1to50.yaml).
# Run all six, each with its own offset (m, m, m, deg, deg, deg):
#   floatdyn decay case2-decay.yaml --all --amplitude 0.05,0.05,0.02,3,3,5
# `decay` chooses its own duration (ten estimated natural periods) and overrides initial.offset below; it holds
# the platform at the offset while the lines settle, then releases it, as in the tank.
# The quasi-static comparison of Fig. 5 and 6 is case2-decay-quasi-static.yaml (its drag coefficient C_d^Q
# differs too, so it is a deck rather than one flag).
# `floatdyn run case2-decay.yaml` is case 2.1, the surge decay, as a time series.
extends: mirai-1to50.yaml
name: MIRAI 1/50 tank model, case 2 (still water, free decay, dynamic mooring)
simulation:
  duration: 60              # s: about ten surge/sway periods (6.5 s), 25 heave periods
  output_dt: 0.02           # s: 100 samples per heave period (2.25 s)
  initial:
    from_equilibrium: true
    offset: [0.05, 0, 0, 0, 0, 0]   # assumed: 5 cm of surge
