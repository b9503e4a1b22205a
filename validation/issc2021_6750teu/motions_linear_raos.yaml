# Heave and pitch RAOs of the ISSC 2021 6750 TEU model (1:65) at zero speed in regular head waves,
# linear, at the benchmark's optional wave lengths lambda/Lpp = 0.75, 1.0, 1.25, 1.5, 1.75
# (lambda = 3.3069 ... 7.7161 m, Lpp = 4.41 m; deep-water omega = sqrt(2 pi g / lambda)). Needs the
# hull-motions kind with `mass_distribution` and `springs` (already on main; no speed key); the
# soft mooring of the tank (4 x 56 N/m at 45 deg) is a surge spring of 112 N/m.
# Reference: measured_motions_vbm.csv (runs 123, 118, 124, 125, 145 at 5.2 % steepness; derived
# from the public tank time series, SOURCE.md). Linear runs: the amplitude is small on purpose.
#
# Run:      hydroflex run validation/issc2021_6750teu/motions_linear_raos.yaml -o out/issc_raos
# Compare:  /usr/bin/python3 validation/scripts/compare_issc2021_6750teu.py out/issc_raos/results.nc
case: motions
hull: {file: ../../../shared/hulls/issc2021_6750teu/surface_mesh_mode_scale.hst}   # half hull to the deck, x from AP, z = 0 at the waterline
condition: {mass: 312.61, lcg: 2.13, vcg: 0.0717}     # file frame; z_G = 0.256 m above the keel minus T 0.1843 m
water: {density: 1000.0}
dofs: [surge, heave, pitch]
mass_distribution: ../../../shared/validation/issc2021_6750teu_segment_masses.csv
mass_distribution_offset: {x: 0.0, z: -0.1846}        # the segment file's z is above the keel, the hull's z = 0 the waterline
springs: {surge: 112.0}
panels: {stations: 60, girth: 14}
free_surface: {upstream_lengths: 3.0, downstream_lengths: 3.0, side_lengths: 3.0, damping_lengths: 1.5,
               panels_per_length: 32, num_side: 32}
waves: {amplitude: 0.01, heading_deg: 180, frequencies: [4.3173, 3.7389, 3.3442, 3.0528, 2.8263]}   # rad/s
