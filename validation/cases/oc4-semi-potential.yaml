# OC4 DeepCwind semi-submersible with potential-flow hydrodynamics (issue 14), in OpenFAST HydroDyn's
# "potential flow + strip-theory drag" configuration: WAMIT added mass A_inf in the mass matrix, the radiation
# memory from B(w), first-order excitation from the .3, hydrostatics from the .hst, and every member a hybrid
# (potential_flow) member whose strips add only viscous drag (HydroDyn's PropPot). Mass, mooring and drag
# coefficients are those of the Morison deck oc4-semi.yaml; the regular wave of oc4-semi-regular.yaml.
#
# Needs validation/data/oc4-wamit/marin_semi.3 (OpenFAST r-test glue-codes/openfast/5MW_Baseline/HydroData/,
# Apache-2.0, about 10 MB), which is not in the tree (validation/data/oc4-wamit/README.md): without it every
# command on this deck stops with "platform.potential_flow.wamit_3: expected a WAMIT .3 (first-order
# excitation) file, not found: ..." and exit status 2. Put the file there and the deck runs; the tests of
# tests/app/test_potential_flow_coupled.cpp that use it skip with that reason until then.
extends: oc4-semi.yaml
name: OC4 DeepCwind semi-submersible, potential flow (WAMIT) with strip-theory drag, regular wave H 3 m, T 14.1 s
environment:
  waves:
    type: regular
    height: 3.0         # m
    period: 14.1        # s
    heading: 0          # deg, towards +x
    ramp_time: 30       # s
platform:
  potential_flow:
    wamit_1: ../data/oc4-wamit/marin_semi.1
    wamit_3: ../data/oc4-wamit/marin_semi.3
    wamit_hst: ../data/oc4-wamit/marin_semi.hst
    length_scale: 1       # WAMITULEN of the r-test HydroDyn input
    all_members: true     # PropPot on every member, as the r-test HydroDyn deck
    hydrostatics: wamit   # C from the .hst, V_0 from the members at rest (13,917 m^3 [R14])
    memory: state_space   # the radiation memory as states of the one residual (convolution: the alternative)
simulation:
  duration: 600         # s
