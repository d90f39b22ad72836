# OC4 DeepCwind semi-submersible (oc4-semi.yaml) Froude-scaled to 1/50 with the same water (rho 1025, g 9.80665):
# lengths / 50, masses / 50^3, inertias / 50^5, forces and EA / 50^3, mass per length / 50^2, times / sqrt(50).
# Coefficients are unchanged (no Reynolds-number correction), so every result is the full-scale one scaled:
# tests/app/test_froude_scaling.cpp checks the natural periods. Sources and assumptions as in oc4-semi.yaml.
name: OC4 DeepCwind semi-submersible, NREL 5 MW (Froude scale 1/50)

environment:
  depth: 4                  # m (200 / 50)
  rho: 1025
  g: 9.80665
  waves:
    type: still

platform:
  rigid_masses:
    - name: platform
      mass: 107.784           # kg (1.3473e7 / 50^3)
      cog: [0, 0, -0.2692]
      inertia: [21.8464, 21.8464, 39.232]   # kg m^2 (/ 50^5)
  members:
    - name: main_column
      rA: [0, 0, -0.4]
      rB: [0, 0, 0.2]
      stations: [0, 1]
      d: 0.13
      Ca: 1.0
      Cd: 0.56
      dlsMax: 0.02
    - name: offset_column
      rA: [0.57736, 0, -0.4]
      rB: [0.57736, 0, 0.24]
      stations: [0, 6, 6, 32]
      d: [0.48, 0.48, 0.24, 0.24]
      Ca: [0.174, 0.174, 1.0, 1.0]   # heave plate: oblate-spheroid value, see oc4-semi.yaml
      Cd: [0.68, 0.68, 0.61, 0.61]
      CaEnd: [1.2732395, 0, 0, 0]
      CaEndRot: [1.2732395, 0, 0, 0]   # Lamb's tilting-disk added inertia, see oc4-semi.yaml
      CdEnd: [9.6, 0, 0, 0]
      dlsMax: 0.02
      heading: [60, 180, 300]
    - name: lower_delta_pontoon
      rA: [0.2886752, -0.26, -0.34]
      rB: [0.2886752, 0.26, -0.34]
      stations: [0, 1]
      d: 0.032
      Ca: 1.0
      Cd: 0.63
      dlsMax: 0.02
      heading: [0, 120, 240]
    - name: lower_y_pontoon
      rA: [0.065, 0, -0.34]
      rB: [0.33736, 0, -0.34]
      stations: [0, 1]
      d: 0.032
      Ca: 1.0
      Cd: 0.63
      dlsMax: 0.02
      heading: [60, 180, 300]
    - name: cross_brace
      rA: [0.065, 0, -0.324]
      rB: [0.45736, 0, 0.1826]
      stations: [0, 1]
      d: 0.032
      Ca: 1.0
      Cd: 0.63
      dlsMax: 0.02
      heading: [60, 180, 300]

turbine:
  rigid_masses:
    - name: tower
      mass: 1.997744
      cog: [0, 0, 0.868]
      inertia: [0.400992, 0.400992, 0.00672]
    - name: rna
      mass: 2.8
      cog: [0, 0, 1.8]
      inertia: [0.13984, 0.0752, 0.0752]

mooring:
  model: quasi-static
  line_types:
    - name: chain
      diameter: 0.001532      # m
      mass_per_length: 0.04534  # kg/m (/ 50^2)
      EA: 6028.8              # N (/ 50^3)
      seabed_friction: 0
  points:
    - {name: anchor1, type: fixed, position: [-16.752, 0, -4]}
    - {name: anchor2, type: fixed, position: [8.376, 14.50766, -4]}
    - {name: anchor3, type: fixed, position: [8.376, -14.50766, -4]}
    - {name: fairlead1, type: body, position: [-0.81736, 0, -0.28]}
    - {name: fairlead2, type: body, position: [0.40868, 0.70786, -0.28]}
    - {name: fairlead3, type: body, position: [0.40868, -0.70786, -0.28]}
  lines:
    - {name: line1, type: chain, length: 16.71, anchor: anchor1, fairlead: fairlead1}
    - {name: line2, type: chain, length: 16.71, anchor: anchor2, fairlead: fairlead2}
    - {name: line3, type: chain, length: 16.71, anchor: anchor3, fairlead: fairlead3}

simulation:
  integrator: newmark
  dt: 0.007                 # s (about 0.05 / sqrt(50))
  duration: 84.0            # s (about 600 / sqrt(50))
  output_dt: 0.035
