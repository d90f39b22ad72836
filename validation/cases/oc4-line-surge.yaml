# One OC4 mooring line (835.5 m chain, MODEL §6) driven at its fairlead: the platform translates in surge with
# amplitude 10 m and period 50 s (ramped in over one period) and the line follows, as in MoorDyn's stand-alone
# driver. The issue-4 mooring benchmark (scripts/bench mooring) runs it with 20 to 400 elements.
extends: oc4-semi.yaml
name: OC4 line 1, prescribed fairlead surge 10 m, 50 s
mooring:
  model: dynamic
  mass: lumped
  seabed: {contact: penalty}
  line_types:
    - name: chain
      diameter: 0.0766
      mass_per_length: 113.35
      EA: 7.536e8
      Can: 1.0            # normal added mass and drag of the OC4 line (MODEL §6: C_a 0.8-1.0, C_d 1.1-2.0)
      Cdn: 1.1
      Cat: 0.0
      Cdt: 0.0
  lines:
    - {name: line1, type: chain, length: 835.5, anchor: anchor1, fairlead: fairlead1, elements: 50}
simulation:
  integrator: newmark
  dt: 0.05
  duration: 300
  output_dt: 0.5
  prescribed_motion: {type: harmonic, amplitude: [10, 0, 0], period: 50, ramp_time: 50}
  # BDF order 5 (measured, 200 s, N = 50): without axial damping IDA at rtol 1e-8 takes 117k steps with order 5
  # (tension error 7.5e-6), 229k with order 2 (4.9e-4), 391k with 4 and 1.1M with 3; with BA = -1 at rtol 1e-6,
  # 15.8k steps (6.4e-6) against 33k (4.4e-5). Orders 3-5 are not A-stable: the lightly damped element axial
  # modes bound their steps (~ 1/N), but order 5 still wins.
  ida: {rtol: 1.0e-6, max_order: 5}
  cvode: {rtol: 1.0e-6, max_order: 5}
