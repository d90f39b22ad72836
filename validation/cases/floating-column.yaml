# A floating column formed by beams (issue 13): no rigid member at all. The platform's rigid body is a 1 t hub at
# the column's top; the column (D 10 m, steel wall 0.05 m, z +10 to -40 m at rest) is a flexible structure of ten
# beam elements clamped to it, every one a surface-piercing element (cut at the instantaneous surface: buoyancy,
# Froude-Krylov, added mass and drag on its wetted part, the waterplane moment; models/structure/
# surface_piercing_element.hpp), with a ballast mass at its foot. It floats, and its periods follow from the
# closed forms of a free-floating cylinder: heave 2 pi sqrt(d / g) for the draft d = m / (rho pi D^2 / 4), since the
# elements have no axial added mass (test StructureCoupled.APlatformFormedByAColumnOfBeamsHeavesAtTheClosedForm).
#
# All values are assumed (an example, not a published design). Units SI. No mooring: surge, sway and yaw are free.
name: floating column formed by beams (example, assumed values)

environment:
  depth: 200                # m
  rho: 1025                 # kg/m^3
  g: 9.80665                # m/s^2
  waves:
    type: still

platform:
  rigid_masses:
    - {name: hub, mass: 1000, cog: [0, 0, 10], inertia: [100, 100, 100]}   # the clamp's node
  members: []               # the column is the structure's

structure:
  mass: lumped
  # Stiffness-proportional damping beta = 2 zeta / w: about 1 % of critical at the first bending mode (~8 Hz), as
  # the tower deck damps its tower's; undamped, Newmark does not hold the column's unresolved bending modes at 0.05 s.
  damping: {alpha: 0, beta: 0.0004}
  nodes:
    - {name: top, position: [0, 0, 10]}
    - {name: foot, position: [0, 0, -40]}
  sections:
    - {name: shell, D: 10, t: 0.05, E: 2.1e11, G: 8.08e10, rho: 7850}
  elements:
    - {name: column, nodes: [top, foot], section: shell, divisions: 10, Ca: 1, Cd: 0.6}
  point_masses:
    - {name: ballast, node: foot, mass: 2.604e6}   # kg: with the shell (613 t) a draft of 40 m
  clamp: {node: top, to: platform}

simulation:
  integrator: newmark
  dt: 0.05                  # s
  duration: 120             # s
  output_dt: 0.25           # s
