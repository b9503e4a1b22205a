# Motions of a floating hemisphere (a = 1 m) on a soft surge mooring in regular waves: surge and
# heave RAOs at ka = 0.4 … 1.4 (heave resonance near ka = 1.07), deep water, by the
# time-domain Rankine panel method coupled with the rigid-body equations (wave ramped over 8
# periods, response fitted over the next 4).
# Sample run:   hydroflex run examples/motions_hemisphere_waves.yaml -o out/motions   (about 30 s)
case: motions
body: {shape: hemisphere, radius: 1.0}
dofs: [surge, heave]                              # pitch held (see docs/user/motions.md)
mass: {mass: 2146.8, cog: [0.0, 0.0, -0.375], radii_of_gyration: [0.509, 0.509, 0.632]}
springs: {surge: 800.0}                           # N/m: surge natural period ≈ 13 s
waves: {amplitude: 0.01, heading_deg: 0.0, ka: [0.4, 0.7, 0.9, 1.1, 1.4]}
water: {density: 1025.0}
