# Radiation of a floating hemisphere (a = 1 m) in deep water: added mass A(ω), damping B(ω), A∞ for
# surge and heave by the time-domain Rankine panel method (forced impulsive motion per dof).
# Sample run:   hydroflex run examples/radiation_hemisphere.yaml -o out/radiation
# Every other key has a documented default (docs/user/radiation.md) that meets the Hulme (1982)
# comparison of docs/validation.md (bi-quadratic B-splines); the run takes about 12 s on 2 cores.
case: radiation
body: {shape: hemisphere, radius: 1.0}            # built-in body (hulls: examples/radiation_dtc.yaml)
dofs: [surge, heave]
water: {density: 1025.0}                          # deep water
