# Paper case 4 (Table 3) at full scale on the public OC4 DeepCwind semi-submersible (oc4-semi.yaml): the tank
# sea state JONSWAP Hs 0.06 m, Tp 1.34 s Froude-scaled x50 (MODEL §5): Hs 3 m, Tp 1.34 x sqrt(50) = 9.48 s.
# Run: floatdyn run oc4-semi-jonswap.yaml -o oc4-jonswap.h5 && floatdyn spectrum oc4-jonswap.h5 --from 200
extends: oc4-semi.yaml
name: OC4 DeepCwind semi-submersible, JONSWAP Hs 3 m, Tp 9.48 s
environment:
  waves:
    type: irregular
    spectrum: jonswap
    hs: 3.0                 # m
    tp: 9.48                # s
    gamma: 3.3              # assumed: the paper gives none; 3.3 is the usual value (MODEL §3)
    components: 200
    # assumed: 0.007-0.28 Hz (the tank deck's 0.05-2.0 Hz / sqrt(50)), covering the surge (0.008 Hz) and
    #   pitch (0.037 Hz) resonances
    f_min: 0.007
    f_max: 0.28
    jitter: 0.5
    seed: 1
    ramp_time: 60           # s
simulation:
  duration: 3600            # s (the tank's 600 s would be 4243 s)
  output_dt: 0.5            # s
