# Exciting forces on a fixed floating hemisphere (a = 1 m) in regular head-on waves, deep water, by
# the time-domain Rankine panel method (incident Airy wave ramped over 3 periods, disturbance
# marched in time, force fitted over 4 periods).
# Sample run:   hydroflex run examples/diffraction_hemisphere.yaml -o out/diffraction
# Every other key has a documented default (docs/user/diffraction.md); 7 frequencies ka = 0.25 … 3
# take about 30 s on 2 cores.
case: diffraction
body: {shape: hemisphere, radius: 1.0}            # built-in body (hull files: not yet)
dofs: [surge, heave]
waves: {amplitude: 0.01, heading_deg: 0.0, ka: [0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0]}
water: {density: 1025.0}                          # deep water
