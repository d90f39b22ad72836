# Paper cases 2.1-2.6 (Table 3): free decay in still water in surge, sway, heave, roll, pitch and yaw:
# natural periods and damping ratios (the paper's Fig. 5 and 6).
# Run all six: floatdyn decay case2-decay-quasi-static.yaml --all --amplitude A   (one A for every DOF, in m and in deg for
#   the rotations; the default 1 m / 1 deg fails on this 1/50 model: 1 m of heave lifts it out of the water),
#   better one at a time with its own amplitude: --dof surge --amplitude 0.1, --dof sway --amplitude 0.1,
#   --dof heave --amplitude 0.03, --dof roll --amplitude 3, --dof pitch --amplitude 3, --dof yaw --amplitude 5.
#   `decay` chooses its own duration (ten estimated natural periods) and overrides initial.offset below.
# `floatdyn run case2-decay-quasi-static.yaml` is case 2.1, the surge decay, as a time series.
#
# The quasi-static variant of case2-decay.yaml: the QUASI-STATIC mooring model, with the physical chain EA and
# the platform drag C_d^Q = 1.05 that goes with it [ZI Table 4] (the lines' drag lumped into the platform,
# Eq. 10-11). The paper finds "negligible difference in natural period between quasi-static and dynamic
# model" [ZI §4.2]; the damping ratios, above all yaw, are where the two differ (Fig. 6).
# The paper includes its radiation damping (4.1 kg/s in surge and sway) in all cases 2.x [ZI §4.2]; this deck
# does not, case2-2-radiation.yaml (which extends this one) does.
extends: mirai-1to50.yaml
name: MIRAI 1/50 tank model, case 2 (still water, free decay, quasi-static mooring)
mooring:
  model: quasi-static
  line_types:
    - name: chain           # as mirai-1to50.yaml, with the physical EA (the quasi-static catenary takes it)
      diameter: 0.004918
      mass_per_length: 0.146
      EA: 7.65e5            # assumed: 0.85e11 d^2 N, d = 0.003 m nominal (see mirai-1to50.yaml)
      seabed_friction: 0.5  # assumed (see mirai-1to50.yaml)
platform:
  # As mirai-1to50.yaml with Cd = C_d^Q = 1.05 [ZI Table 4], which lumps the lines' drag (0.19) into the
  # platform's 0.86 when the lines are quasi-static (Eq. 10-11); pontoon Cd 1.05 x 0.886 = 0.930 (equal-area
  # circle, see mirai-1to50.yaml).
  members:
    - name: centre_column
      rA: [0, 0, -0.464]
      rB: [0, 0, 0.116]
      stations: [0, 1]
      d: 0.100
      Ca: 0.835
      Cd: 1.05
      dlsMax: 0.01
    - name: side_column
      rA: [0.58, 0, -0.464]
      rB: [0.58, 0, 0.116]
      stations: [0, 0.005, 0.005, 0.580]
      d: [0.280, 0.280, 0.136, 0.136]
      Ca: 0.835
      Cd: 1.05
      heave_plate: {Cdz: 4.8}
      dlsMax: 0.01
      heading: [60, 180, 300]
    - name: pontoon
      rA: [0.050, 0, -0.4415]
      rB: [0.512, 0, -0.4415]
      stations: [0, 1]
      d: 0.05078
      Ca: 0.835
      Cd: 0.930
      dlsMax: 0.01
      heading: [60, 180, 300]
    - name: brace
      rA: [0.290, -0.434, -0.25]
      rB: [0.290, 0.434, -0.25]
      stations: [0, 1]
      d: 0.045
      Ca: 0.835
      Cd: 1.05
      dlsMax: 0.01
      heading: [0, 120, 240]
simulation:
  duration: 150             # s: about ten surge/sway periods (13 s), 60 heave periods
  output_dt: 0.02           # s: 100 samples per heave period (2.3 s)
  initial:
    from_equilibrium: true
    # assumed: 0.1 m of surge, the order of the sway release of the paper's Fig. 7 (about 0.1 m)
    offset: [0.1, 0, 0, 0, 0, 0]
