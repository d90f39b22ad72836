# Paper case 4 with a sea that has the tank's low-frequency energy (Fig. 10a: the measured sea has energy
# below 0.4 Hz, and in Fig. 10d it excites the pitch resonance, 0.26 Hz). This is case4-jonswap.yaml with one
# change, the spectrum: the same JONSWAP as a table plus an ASSUMED band of 1e-3 x its peak density over
# 0.05-0.40 Hz (0.16 % of m0; the paper gives no measured level), written by case4-low-frequency-spectrum.py.
# Components, band, jitter, seed, ramp and duration are case4-jonswap.yaml's, so every component keeps its
# frequency and phase and only the amplitudes below 0.45 Hz change. (Repeated here rather than extended:
# `extends` cannot remove case4-jonswap.yaml's hs, tp and gamma, which a table spectrum does not take.)
# Run: floatdyn run case4-low-frequency.yaml -o case4-lf.h5 && floatdyn spectrum case4-lf.h5 --from 20 --segment 60
extends: mirai-1to50.yaml
name: MIRAI 1/50 tank model, case 4 with an assumed low-frequency band
environment:
  waves:
    type: irregular
    spectrum: table
    file: case4-low-frequency.spectrum
    components: 200
    f_min: 0.05
    f_max: 2.0
    spacing: equal
    jitter: 0.5
    seed: 1
    ramp_time: 10           # s
simulation:
  duration: 600             # s
  output_dt: 0.05           # s
