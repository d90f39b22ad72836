# Paper case 4 (Table 3): irregular waves along +x, JONSWAP Hs = 0.06 m, Tp = 1.34 s: PSDs of the wave and
# of surge, heave and pitch (Fig. 10, 0-1.4 Hz).
# Run: floatdyn run case4-jonswap.yaml -o case4.h5 && floatdyn spectrum case4.h5 --from 30 --segment 100
extends: mirai-1to50.yaml
name: MIRAI 1/50 tank model, case 4 (JONSWAP Hs 0.06 m, Tp 1.34 s)
environment:
  waves:
    type: irregular
    spectrum: jonswap
    hs: 0.06                # m [ZI Table 3]
    tp: 1.34                # s [ZI Table 3]
    gamma: 3.3              # assumed: the paper gives none; 3.3 is the usual JONSWAP value (MODEL §3)
    normalisation: hm0      # m0 = Hs^2 / 16 exactly
    components: 200
    # assumed: band 0.05-2.0 Hz, wider than the default energy quantiles (about 0.5-1.6 Hz here) so that the
    #   low-frequency tail that excites pitch (0.26 Hz) and surge (0.07 Hz) and the 0-1.4 Hz axis of Fig. 10 are
    #   covered; equal bins of 9.75 mHz repeat after 1/df = 103 s, longer than the PSD segments used.
    f_min: 0.05
    f_max: 2.0
    spacing: equal
    jitter: 0.5             # assumed: random shift of each component in its bin, to break the 103 s repeat
    seed: 1
    ramp_time: 10           # s
simulation:
  duration: 600             # s model scale (71 min full scale), enough for Welch PSDs of 100 s segments
  output_dt: 0.05           # s: 20 Hz, Nyquist 10 Hz
