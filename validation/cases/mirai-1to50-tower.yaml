# The 1/50 MIRAI tank model (mirai-1to50.yaml) with its tower as a flexible beam (issue 13), as the paper's CAsT
# models it ("tower (11 elements)" [ZI §4.2]): the rigid deck's tower and rotor-nacelle assembly (RNA) moved from
# `turbine.rigid_masses` into a `structure` clamped to the platform's deck.
#
# The paper gives no tower properties, so everything below is assumed, and marked so. The tower is a Froude-scaled
# steel tube (scale 1/50: lengths x 1/50, density x 1, elastic moduli x 1/50, so mass per length x 1/50^2 and
# EI x 1/50^5, and every frequency x sqrt(50)):
# assumed: full-scale tower of a 2 MW turbine, outer diameter 4.0 m at the base to 2.6 m at the top, wall 28.5 mm to
#   17 mm, both linear, steel E 210 GPa, G 80.8 GPa, effective density 8500 kg/m^3 (as the NREL 5 MW tower's,
#   OC4 Phase II); at 1/50: D 0.080 -> 0.052 m, t 0.57 -> 0.34 mm, E 4.2 GPa, G 1.616 GPa.
#   The wall thickness was chosen so that the tube's mass is the rigid deck's (assumed) tower mass, 0.96 kg (120 t
#   at full scale); its centre of gravity then falls at z 0.619 m, the rigid deck's (assumed) 0.62 m. The base EI
#   is 437 N m^2 (1.37e11 N m^2 at full scale), the top's 87 N m^2.
# assumed: the RNA is the rigid deck's, 0.80 kg at the hub (z 1.32 m), 0.02 m above the tower-top node, with the
#   rigid deck's inertias.
# So the total mass and centre of gravity are the rigid deck's (tests/app/test_structure_coupled.cpp compares
# them). The tower carries no hydrodynamic or wind load: it is above water, and floatdyn has no aerodynamics.
extends: mirai-1to50.yaml
name: MIRAI 2 MW semi-submersible, 1/50 tank model, with a flexible tower (Froude-scaled, assumed)

turbine:
  rigid_masses: []          # the tower and the RNA are in `structure`

structure:
  mass: lumped
  # assumed: stiffness-proportional damping beta = 2 zeta / w with zeta 1 % at the first tower mode, as the OC4
  #   deck (oc4-semi-tower.yaml); it also damps the beam's high shear and axial modes.
  damping: {alpha: 0, beta: 0.00082}   # 2 x 0.01 / (2 pi 3.887 Hz)
  nodes:
    - {name: tower_base, position: [0, 0, 0.116]}  # the deck, mirai-1to50.yaml's tower base
    - {name: tower_top, position: [0, 0, 1.30]}
  sections:
    - name: tower_tube                              # assumed (above), linear taper from base to top
      D: [0.080, 0.052]
      t: [0.00057, 0.00034]
      E: 4.2e9
      G: 1.616e9
      rho: 8500
  elements:
    - {name: tower, nodes: [tower_base, tower_top], section: tower_tube, divisions: 11}  # [ZI §4.2]: 11 elements
  point_masses:
    - name: rna
      node: tower_top
      mass: 0.80
      offset: [0, 0, 0.02]                          # hub at z 1.32 m
      inertia: [0.075, 0.04, 0.04]                  # assumed, as in mirai-1to50.yaml
  clamp: {node: tower_base, to: platform}
