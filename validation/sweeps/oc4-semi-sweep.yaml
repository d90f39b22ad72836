# A sweep (`floatdyn sweep`, docs/model-file.md "Sweep files") of the OC4 semi in JONSWAP seas: 2 significant
# heights x 2 peak periods x 2 seeds = 8 runs, each 200 s (shortened so that the example runs in seconds; a
# design-load table would run 3600 s per sea state and more seeds).
# Run: floatdyn sweep validation/sweeps/oc4-semi-sweep.yaml -o out/sweep
model: ../cases/oc4-semi-jonswap.yaml
set:
  simulation.duration: 200      # s
  simulation.output_dt: 0.5     # s
  environment.waves.ramp_time: 30
grid:
  environment.waves.hs: [2, 4]      # m
  environment.waves.tp: [8, 10]     # s
  environment.waves.seed: [1, 2]
statistics:
  channels: [surge, heave, pitch, line1.fairlead_tension, line2.fairlead_tension]
  from: 50                      # s: after the ramp and the start-up transient
  sn_slope: 3                   # S-N slope m (DNV-OS-E301 chain and wire curves)
  equivalent_frequency: 1       # Hz: 1-Hz DEL, N_eq = analysed seconds
  extreme_duration: 3600        # s: the expected 1-hour maximum
