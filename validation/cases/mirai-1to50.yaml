# The paper's tank model: 1/50 Froude-scale model of the 2 MW Fukushima MIRAI semi-submersible FOWT
# (Zhang & Ishihara, "Prediction of dynamic response of semi-submersible floating offshore wind turbine using
# Morison based theory", MODEL.md §5), still water. Base deck of the paper's cases (Table 3): case1-statics,
# case2-decay (and case2-decay-quasi-static), case2-2-radiation, case3-regular, case4-jonswap extend it.
#
# Sources:
#   [ZI]  the paper: tank and water (§3.2), Fig. 2 dimensions (mm), Table 2 (chain), Table 4 (coefficients),
#         §3.1 projected areas in the YZ plane (centre column 0.0469 m^2, three side columns with heave plates
#         0.1896, two downstream pontoons 0.0463, three braces 0.0388), §4.2 (50 truss elements per line),
#         Table 1 (Newmark-beta).
#   [M5]  MODEL.md §5, the reading of Fig. 2 used here.
# Everything the text does not give is marked "assumed:" with the reasoning. Masses, inertias, line lengths,
# anchors and fairleads are all assumed: the paper gives none of them.
# Units SI, angles in degrees. Origin on the still water level above the centre column, z up, waves along +x.
#
# Reading of Fig. 2 used here: side columns phi136 on a circle of radius 580 mm (1005 mm apart = sqrt(3) x 580;
# 870 = 1.5 x 580 from a side column to the opposite side); heave plates phi280, 5 mm thick, under them; centre
# column phi100 (the "phi100x8t" of Fig. 2: 0.0469 m^2 / 0.100 m = 0.469 m of projected length, the draft;
# phi136 would give 0.345 m, shallower than the side columns); square 45 x 45 mm pontoons from the centre
# column to the side columns; phi45 braces.
# assumed: draft 0.464 m, read from Fig. 2 as side-column height 580 mm minus freeboard 116 mm; it matches the
#   projected areas to 1 % (centre column 0.100 x 0.464 = 0.0464 m^2 vs 0.0469; side columns
#   3 (0.136 x 0.459 + 0.280 x 0.005) = 0.1915 vs 0.1896) and is inside MODEL §5's 0.46-0.47 m.
name: MIRAI 2 MW semi-submersible, 1/50 tank model (Zhang & Ishihara)

environment:
  depth: 1.7                # m, tank water depth [ZI §3.2]
  rho: 1000                 # kg/m^3, fresh water (specific weight 9807 N/m^3 [ZI]) [M5]
  g: 9.80665
  waves:
    type: still

hydro:
  axial_froude_krylov: true   # "with DynPre", the paper's final model [ZI §4.4]
  # No radiation damping here: case2-2-radiation.yaml adds the paper's 4.1 kg/s in surge and sway (MODEL §2.6).
  # assumed: no Rayleigh damping. The paper's Rayleigh damping acts on its finite-element structure (ratios not
  #   given); a rigid body has no structural modes to damp.

platform:
  rigid_masses:
    # assumed: platform (hull and ballast) mass 27.45 kg = displaced mass (31.52 kg at the 0.464 m draft) -
    #   mooring vertical pull at the fairleads (6 x 3.78 N / g = 2.31 kg, floatdyn statics) - turbine
    #   (1.76 kg), so that the model floats at the draft with the lines attached (floatdyn check: heave
    #   equilibrium within 0.1 mm). Full scale 3430 t.
    # assumed: CoG z = -0.164 m (full scale -8.2 m), chosen so that the pitch free decay (case2-decay.yaml)
    #   has a period of about 3.85 s, the pitch peak at about 0.26 Hz of the paper's Fig. 10(d) PSD. The whole
    #   model's CoG is then at z -0.098, above the centre of buoyancy (z -0.258) as in most semi-submersibles:
    #   stability comes from the waterplane of the side columns.
    # assumed: radii of gyration about the platform CoG 0.42 m in roll and pitch and 0.48 m in yaw: most of the
    #   hull mass is in the side columns at 0.58 m from the axis (a ring of point masses there gives 0.41 m
    #   in roll/pitch and 0.58 m in yaw), less in the centre column and the pontoons; vertical spread adds a
    #   little to roll/pitch.
    - name: platform
      mass: 27.45
      cog: [0, 0, -0.164]
      inertia: [4.842, 4.842, 6.325]   # kg m^2: 27.45 x 0.42^2, 27.45 x 0.48^2
  members:
    # Coefficients [ZI Table 4]: C_M = 1.835 normal (Ca = 0.835, from AQWA surge added mass; "C_M in vertical
    # direction is same as that in horizontal direction except for heave plate"), C_d^D = 0.86 (the dynamic-
    # mooring value; with mooring.model quasi-static use C_d^Q = 1.05, which lumps the line drag into the
    # platform, MODEL §2.7). Both are the paper's equivalent whole-platform values, applied to every member.
    - name: centre_column   # phi100 [ZI Fig. 2], keel at the draft, top at the freeboard 0.116 m
      rA: [0, 0, -0.464]
      rB: [0, 0, 0.116]
      stations: [0, 1]
      d: 0.100
      Ca: 0.835
      Cd: 0.86
      dlsMax: 0.01
    - name: side_column     # phi136 on radius 0.58, heave plate phi280 x 5 mm under it [ZI Fig. 2, M5]
      rA: [0.58, 0, -0.464]
      rB: [0.58, 0, 0.116]
      stations: [0, 0.005, 0.005, 0.580]
      d: [0.280, 0.280, 0.136, 0.136]
      Ca: 0.835
      Cd: 0.86
      # Paper's Eq. 3 on the plate: C_dz = 4.8 [ZI Table 4]; C_Mz left to Table 4's default 4 pi (D/2)^3 / (3 V_z).
      heave_plate: {Cdz: 4.8}
      dlsMax: 0.01
      heading: [60, 180, 300]   # columns at (0.29, +-0.502) downstream and (-0.58, 0) upstream
    - name: pontoon
      # Square 45 x 45 mm [ZI Fig. 2] modelled as a circular member of EQUAL AREA, d = 0.045 sqrt(4/pi) =
      # 0.05078 m, so that its displaced volume (buoyancy, Froude-Krylov) and its Ca rho V added mass are the
      # box's. Drag acts on d L, so Cd is scaled by 0.045 / 0.05078 = 0.886: 0.86 x 0.886 = 0.762 keeps the drag
      # force per length of the 45 mm projected width that the paper's C_d^D (0.86 on S, which counts the
      # pontoons at 45 mm) refers to. (Equal width instead would lose 21 % of the pontoon volume, 0.6 kg.)
      # assumed: pontoon bottom flush with the keel (centre line z = -0.464 + 0.0225 = -0.4415), from the centre
      #   column surface (r 0.05) to the side column surface (r 0.512).
      rA: [0.050, 0, -0.4415]
      rB: [0.512, 0, -0.4415]
      stations: [0, 1]
      d: 0.05078
      Ca: 0.835
      Cd: 0.762
      dlsMax: 0.01
      heading: [60, 180, 300]
    - name: brace
      # phi45 [ZI Fig. 2]. assumed: horizontal braces between neighbouring side columns (a triangle), from
      #   column surface to column surface (1.005 - 0.136 = 0.869 m long; 0.868 to stay inside the surfaces):
      #   seen along x, the downstream brace covers 0.045 x 0.869 = 0.0391 m^2 and hides the other two, which
      #   matches the paper's 0.0388 m^2 for "three braces"; radial braces centre-to-column would give 0.036.
      # assumed: at z = -0.25 m, about mid-draft (Fig. 2 gives no elevation the text can resolve).
      rA: [0.290, -0.434, -0.25]
      rB: [0.290, 0.434, -0.25]
      stations: [0, 1]
      d: 0.045
      Ca: 0.835
      Cd: 0.86
      dlsMax: 0.01
      heading: [0, 120, 240]

turbine:
  rigid_masses:
    # assumed: the MIRAI turbine is a 2 MW downwind machine with an 80 m rotor and its hub about 66 m above the
    #   sea (public descriptions of the Fukushima project, not in the paper): at 1/50 a 1.6 m rotor, hub at
    #   z 1.32 m. Masses: Froude-scaled guesses for a 2 MW turbine (tower 120 t, RNA 100 t full scale).
    # assumed: tower 0.96 kg from the deck (z 0.116) to 1.30 m, CoG at 0.62 m (0.43 of its height: a tapered
    #   tower's CoG is below mid-height); m L^2 / 12 = 0.96 x 1.18^2 / 12 about horizontal axes, m r^2 (r 0.03 m)
    #   about its axis.
    - name: tower
      mass: 0.96
      cog: [0, 0, 0.62]
      inertia: [0.111, 0.111, 0.0009]
    # assumed: rotor-nacelle assembly 0.80 kg at the hub, of which 0.35 kg rotor: three blades as rods of length
    #   R = 0.8 m give m R^2 / 3 = 0.075 kg m^2 about the shaft (x), half that about y and z, plus a little for
    #   the nacelle.
    - name: rna
      mass: 0.80
      cog: [0, 0, 1.32]
      inertia: [0.075, 0.04, 0.04]

mooring:
  # The paper's dynamic model (C_d^D = 0.86 above goes with it): 50 truss elements per line [ZI §4.2], lumped
  # mass, seabed penalty contact. These are floatdyn's defaults (mass: lumped, seabed: {contact: penalty},
  # lines[].elements: 50, Can 1.0, Cdn 1.2, Cat 0, Cdt 0) and are deliberately NOT written out: the
  # quasi-static model rejects those keys, and without them `--set mooring.model=quasi-static` works on this
  # deck and on every case that extends it.
  model: dynamic
  line_types:
    - name: chain
      # Table 2 [ZI]: studless steel chain, nominal d 3 mm, 0.146 kg/m in air, 0.127 kg/m in water. The
      # difference 0.019 kg/m is the displaced water (rho 1000): volume 1.9e-5 m^3/m, volume-equivalent
      # diameter sqrt(4 x 1.9e-5 / pi) = 4.918 mm (steel density 0.146 / 1.9e-5 = 7680 kg/m^3, consistent).
      diameter: 0.004918
      mass_per_length: 0.146
      # EA. Physical value: 0.85e11 d^2 N with d the nominal diameter in m (a common rule of thumb for studless
      #   steel chain) = 0.85e11 x 0.003^2 = 7.65e5 N: the model chain is not elastically Froude-scaled and is
      #   practically inextensible at these ~3 N tensions (strain 4e-6).
      # assumed: EA = 1.0e4 N, about the Froude-scaled stiffness of the full-scale chain this one stands for
      #   (0.146 kg/m x 50^2 = 365 kg/m, a 135 mm studless chain, EA 0.85e11 x 0.135^2 = 1.55e9 N, / 50^3 =
      #   1.24e4 N). It was first chosen because floatdyn's dynamic statics could not start this chain at its
      #   physical EA (a singular first Jacobian: the catenary first guess left the elements near touchdown
      #   slack); that is fixed (the line now starts on a more compliant catenary, test
      #   DynamicMooring.StiffChainStaticsAgreesWithTheCatenary), and `--set mooring.line_types[0].EA=7.65e5`
      #   runs: statics 5.000 N per fairlead, surge decay 6.47 s instead of 6.56 s. The tables of
      #   docs/validation.md were made with 1.0e4; switching to the physical value means re-running
      #   notebooks/paper_cases.ipynb and updating them. At 1e4 N the line stretches 0.05 % (4 mm) at its 5 N
      #   pretension: surge mooring stiffness 47.0 N/m against 51.1 N/m for the inextensible chain.
      EA: 1.0e4
      # assumed: seabed friction 0.5: the paper names chain-seabed friction as a source of yaw damping but
      #   gives no coefficient; 0.5 is below DNV's 0.7 (axial) / 1.0 (lateral) for chain on soil, since the
      #   tank floor is smooth.
      seabed_friction: 0.5
      # [ZI Table 4]: C_M^m = 2.0, i.e. Can = 1.0 normal; C_d^m = 1.2 normal (the defaults, see above), on the
      # line's diameter, here the volume-equivalent one. Note: the paper derives 1.2 from DNV's 2.4 on the
      # nominal diameter for a "cylindrical member", i.e. a cylinder of 2 x 3 mm; on 4.918 mm the same drag
      # force would need Cdn = 1.46. Table 4's value is used as written.
  # Six lines symmetric about the XZ plane [ZI Fig. 2]: T1 = T6, T2 = T5, T3 = T4 by symmetry.
  # assumed: two lines per side column, at the column's radial heading +-15 deg (T1 45, T2 75 at the column at
  #   60 deg; T3 165, T4 195 at the upstream column; T5 285, T6 315 at the column at 300 deg), numbered
  #   counter-clockwise from +x so that the mirror pairs are T1/T6, T2/T5, T3/T4 as the paper says.
  # assumed: fairleads on the column surface facing the line (0.068 m from the column axis) at z = -0.30 m
  #   (15 m below the sea full scale), 1.40 m above the tank floor.
  # assumed: anchors 7.55 m (horizontally) from the fairleads along the line heading, lines 8.0 m long (400 m
  #   full scale): 3.0 m hangs, 5.0 m lies on the floor; pretension 4.96 N per line (H 3.21 N, V 3.78 N;
  #   620 kN full scale). Chosen for a sway natural period of about 6.6 s (47 s full scale), which is what
  #   the paper's own numbers imply: its 4.1 kg/s radiation damping raises the sway damping ratio by
  #   9.46 - 5.35 = 4.1 points [ZI §4.3], and zeta = C / (2 (M + A) w) with M + A = 52.7 kg (floatdyn check)
  #   gives w = 0.95 rad/s, T = 6.6 s. Such a mooring also gives T1 tension swings of some 0.1-0.5 N in
  #   case 3, the scale of Fig. 11's +-1 N axis, where a soft (13 s) mooring gave 0.03 N. Anchors stay inside
  #   the 40 m x 27 m tank (|x| < 8 m, |y| < 7.9 m).
  points:
    - {name: fairlead1, type: body, position: [0.3381, 0.5504, -0.30]}    # T1: column 60 deg, heading 45
    - {name: fairlead2, type: body, position: [0.3076, 0.5680, -0.30]}    # T2: column 60 deg, heading 75
    - {name: fairlead3, type: body, position: [-0.6457, 0.0176, -0.30]}   # T3: column 180 deg, heading 165
    - {name: fairlead4, type: body, position: [-0.6457, -0.0176, -0.30]}  # T4: column 180 deg, heading 195
    - {name: fairlead5, type: body, position: [0.3076, -0.5680, -0.30]}   # T5: column 300 deg, heading 285
    - {name: fairlead6, type: body, position: [0.3381, -0.5504, -0.30]}   # T6: column 300 deg, heading 315
    - {name: anchor1, type: fixed, position: [5.6767, 5.8890, -1.7]}
    - {name: anchor2, type: fixed, position: [2.2617, 7.8607, -1.7]}
    - {name: anchor3, type: fixed, position: [-7.9384, 1.9717, -1.7]}
    - {name: anchor4, type: fixed, position: [-7.9384, -1.9717, -1.7]}
    - {name: anchor5, type: fixed, position: [2.2617, -7.8607, -1.7]}
    - {name: anchor6, type: fixed, position: [5.6767, -5.8890, -1.7]}
  lines:
    - {name: T1, type: chain, length: 8.0, anchor: anchor1, fairlead: fairlead1}
    - {name: T2, type: chain, length: 8.0, anchor: anchor2, fairlead: fairlead2}
    - {name: T3, type: chain, length: 8.0, anchor: anchor3, fairlead: fairlead3}
    - {name: T4, type: chain, length: 8.0, anchor: anchor4, fairlead: fairlead4}
    - {name: T5, type: chain, length: 8.0, anchor: anchor5, fairlead: fairlead5}
    - {name: T6, type: chain, length: 8.0, anchor: anchor6, fairlead: fairlead6}

simulation:
  integrator: newmark       # Newmark-beta, the paper's scheme [ZI Table 1]
  dt: 0.005                 # s: 320 steps in the shortest wave period of case 3 (1.6 s)
  duration: 60              # s
  output_dt: 0.05           # s
  newmark:
    beta: 0.25
    gamma: 0.5
