# Paper case 3 (Table 3): regular waves along +x, H = 0.06 m, T = 1.6 to 3.0 s: RAOs and phases of surge,
# heave and pitch (Fig. 8) and tension RAOs of T1-T3 (Fig. 12). This deck is one representative period,
# T = 2.0 s (Fig. 9's case).
# Run one period: floatdyn run case3-regular.yaml
# RAOs:           floatdyn rao case3-regular.yaml --periods 1.6:0.2:3.0 --height 0.06
#   (`rao` replaces the wave, ramp and duration per period: 3 ramp + 12 transient + 10 fitted periods).
# Fig. 12 normalises tension by rho g A^2 (denominator partly garbled, MODEL §5); `rao` reports tension
# amplitude per unit wave amplitude (N/m): divide by rho g A = 9807 x 0.03 = 294 N/m for T / (rho g A^2).
extends: mirai-1to50.yaml
name: MIRAI 1/50 tank model, case 3 (regular wave H 0.06 m, T 2.0 s)
environment:
  waves:
    type: regular
    height: 0.06            # m [ZI Table 3]
    period: 2.0             # s
    heading: 0              # deg, along +x [ZI §3.2]
    ramp_time: 6            # s, three periods
simulation:
  duration: 100             # s: the paper's Fig. 9 shows t = 96-100 s
  output_dt: 0.02           # s: 100 samples per wave period
