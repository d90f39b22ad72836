# OC4 DeepCwind semi-submersible with the NREL 5 MW turbine, full scale, still water.
#
# Sources (MODEL.md §6):
#   [R14] Robertson et al. 2014, "Definition of the Semisubmersible Floating System for Phase II of OC4",
#         NREL/TP-5000-60601: geometry, mass properties, mooring, reference natural periods.
#   [HD]  OpenFAST's OC4 HydroDyn strip-theory input (docs/source/user/hydrodyn/appendix.rst): joint positions
#         of the pontoons and braces (ends on the column surfaces), drag coefficients, heave-plate axial drag.
#   [J09] Jonkman et al. 2009, NREL/TP-500-38060: NREL 5 MW tower and rotor-nacelle assembly.
# Values marked "assumed" are not in these sources; the reasoning is given beside them.
# Units: SI; angles in degrees in this file (results are in radians). Frame: origin on the still water
# level at the centre column, z up, x downwind.
name: OC4 DeepCwind semi-submersible, NREL 5 MW (full scale)

environment:
  depth: 200                # m [R14]
  rho: 1025                 # kg/m^3 [R14]
  g: 9.80665                # m/s^2
  waves:
    type: still

platform:
  rigid_masses:
    - name: platform        # incl. ballast [R14]: mass, CoG, inertias about the CoG
      mass: 1.3473e7
      cog: [0, 0, -13.46]
      inertia: [6.827e9, 6.827e9, 1.226e10]
  members:
    # Ca = 1 transversely on every slender member (the 2-D value for a circular cylinder; [HD] uses potential
    # flow for added mass instead), except the heave plates (base columns), see there. Cd from [HD].
    - name: main_column     # D 6.5 m, z -20 to +10 [R14]
      rA: [0, 0, -20]
      rB: [0, 0, 10]
      stations: [0, 1]
      d: 6.5
      Ca: 1.0
      Cd: 0.56
      dlsMax: 1.0
    - name: offset_column   # base column (heave plate) D 24 m z -20..-14, upper column D 12 m z -14..+12 [R14]
      rA: [28.868, 0, -20]
      rB: [28.868, 0, 12]
      stations: [0, 6, 6, 32]
      d: [24, 24, 12, 12]
      # Transverse Ca 0.174 on the base column (heave plate, 6 m tall, 24 m across): the 2-D value 1 holds for
      # long cylinders, not for this squat disk. 0.174 is the closed-form potential-flow coefficient of an oblate
      # spheroid of the same aspect ratio (c/a = 6/24) moving edgewise, k = alpha0 / (2 - alpha0) with alpha0 =
      # a b c int_0^inf dl / ((a^2 + l) Delta(l)) (Lamb, Hydrodynamics, 1932, §373), applied to the column's own
      # volume. With Ca = 1 there the coupled surge mode is 126.4 s against the reference 107 s [R14] (the base
      # columns alone then add 8.3e6 kg of surge added mass); with 0.174 it is 109.8 s (docs/validation.md).
      Ca: [0.174, 0.174, 1.0, 1.0]
      Cd: [0.68, 0.68, 0.61, 0.61]
      # Axial added mass of the heave plate: the thin-disk value rho D^3 / 3 (MODEL §7), i.e. CaEnd = 4/pi on the
      # hemisphere-volume convention of the bottom face; the top annulus carries none (the disk value is for the
      # whole plate). Axial drag 9.6 on the bottom face, as [HD] puts it on the base-column bottom joints.
      CaEnd: [1.2732395, 0, 0, 0]
      # The same thin disk tilting about its diameters: Lamb's added moment of inertia (16/45) rho (D/2)^5
      # (Hydrodynamics §373), CaEndRot = 4/pi; strip theory has none (9.3e7 kg m^2 per plate, +0.8 % on the
      # pitch period).
      CaEndRot: [1.2732395, 0, 0, 0]
      CdEnd: [9.6, 0, 0, 0]
      dlsMax: 1.0
      heading: [60, 180, 300]
    - name: lower_delta_pontoon   # D 1.6 m at z -17 between the base-column surfaces [R14, HD]
      rA: [14.43376, -13, -17]
      rB: [14.43376, 13, -17]
      stations: [0, 1]
      d: 1.6
      Ca: 1.0
      Cd: 0.63
      dlsMax: 1.0
      heading: [0, 120, 240]
    - name: lower_y_pontoon       # D 1.6 m at z -17 from the main column to a base column [R14, HD]
      rA: [3.25, 0, -17]
      rB: [16.868, 0, -17]
      stations: [0, 1]
      d: 1.6
      Ca: 1.0
      Cd: 0.63
      dlsMax: 1.0
      heading: [60, 180, 300]
    - name: cross_brace           # D 1.6 m, main column z -16.2 to upper column z +9.13: crosses the waterline
      rA: [3.25, 0, -16.2]
      rB: [22.868, 0, 9.13]
      stations: [0, 1]
      d: 1.6
      Ca: 1.0
      Cd: 0.63
      dlsMax: 1.0
      heading: [60, 180, 300]
    # The upper delta and Y pontoons at z = +10 are above water: their mass is in the platform mass, and a
    # Morison model gives them no load, so they are not members here.

turbine:
  rigid_masses:
    - name: tower           # 249,718 kg, CoG z 43.4 m [R14]
      mass: 249718
      cog: [0, 0, 43.4]
      # assumed: a uniform tube of length 77.6 m (z 10 to 87.6) gives m L^2 / 12 about horizontal axes;
      # about its axis m r^2 with a mean radius of 2.9 m.
      inertia: [1.2531e8, 1.2531e8, 2.1e6]
    - name: rna             # 350,000 kg at hub height 90 m [R14]
      mass: 350000
      cog: [0, 0, 90]
      # assumed: about the shaft (x) the rotor and hub inertia 3.88e7 kg m^2 [J09] plus the nacelle; about the
      # other two axes half the rotor's polar inertia plus the nacelle yaw inertia 2.6e6 kg m^2 [J09].
      inertia: [4.37e7, 2.35e7, 2.35e7]

mooring:
  model: quasi-static
  line_types:
    - name: chain           # [R14]: diameter 0.0766 m, 113.35 kg/m in air, EA 7.536e8 N
      diameter: 0.0766
      mass_per_length: 113.35
      EA: 7.536e8
      seabed_friction: 0    # [R14] gives none; MODEL §7's reference catenary has none either
      # Dynamic lines only: critical damping of each element's axial mode, BA = (L/N) sqrt(EA w) (-1 = MoorDyn's
      # -zeta), as OpenFAST's OC4 MoorDyn deck (validation/data/moordyn, r-test, BA/-zeta = -1.0). [R14] gives no
      # line damping; undamped, the elements' axial modes (about 50 Hz at 50 elements) ring for the whole run and
      # set the step of the adaptive integrators (issue 11: IDA 5499 steps in 10 s of the JONSWAP sea instead of
      # 621). The quasi-static mooring ignores it.
      axial_damping: -1.0
  points:
    - {name: anchor1, type: fixed, position: [-837.6, 0, -200]}
    - {name: anchor2, type: fixed, position: [418.8, 725.383, -200]}
    - {name: anchor3, type: fixed, position: [418.8, -725.383, -200]}
    - {name: fairlead1, type: body, position: [-40.868, 0, -14]}
    - {name: fairlead2, type: body, position: [20.434, 35.393, -14]}
    - {name: fairlead3, type: body, position: [20.434, -35.393, -14]}
  lines:
    - {name: line1, type: chain, length: 835.5, anchor: anchor1, fairlead: fairlead1}
    - {name: line2, type: chain, length: 835.5, anchor: anchor2, fairlead: fairlead2}
    - {name: line3, type: chain, length: 835.5, anchor: anchor3, fairlead: fairlead3}

simulation:
  integrator: newmark
  dt: 0.05                  # s: 280 steps per period at T = 14.1 s
  duration: 600             # s
  output_dt: 0.25           # s
  newmark:
    beta: 0.25
    gamma: 0.5
    newton_tolerance: 1.0e-10
    max_newton_iterations: 25
