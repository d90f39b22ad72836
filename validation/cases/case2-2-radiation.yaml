# Paper case 2.2 with radiation damping (MODEL §2.6, the paper's §4.3 and Fig. 7): free sway decay in still
# water with the quasi-static mooring model (Fig. 7 is "in condition of quasi-static model", C_d^Q = 1.05) and
# the linear radiation damping C_rdtn = 4.1 kg/s in surge and sway (Eq. 12 over [0.33, 0.625] Hz; the other
# DOFs negligible). Paper: measured damping ratio 9.0 %; CAsT 5.35 % without and 9.46 % with it.
# Run: floatdyn decay case2-2-radiation.yaml --dof sway --amplitude 0.1
#      floatdyn decay case2-2-radiation.yaml --dof sway --amplitude 0.1 --set hydro.radiation_damping.sway=0
#      floatdyn run case2-2-radiation.yaml   (the time series of Fig. 7, 0-40 s; the run goes to 60 s)
# Extends case2-decay-quasi-static.yaml (itself mirai-1to50.yaml with the quasi-static mooring, physical EA and C_d^Q,
# see there) rather than mirai-1to50.yaml directly, so that only the radiation damping and the sway release
# differ here instead of repeating the whole members list.
extends: case2-decay-quasi-static.yaml
name: MIRAI 1/50 tank model, case 2.2 (free sway decay, quasi-static mooring, radiation damping)
hydro:
  radiation_damping:
    surge: 4.1              # kg/s [ZI §4.3]
    sway: 4.1
simulation:
  duration: 60              # s
  initial:
    offset: [0, 0.1, 0, 0, 0, 0]   # assumed: 0.1 m sway release, as read off the paper's Fig. 7
