# ISSC 2021 6750 TEU model (1:65), zero speed, regular head waves lambda/Lpp = 0.75, 1.25, 1.5, 1.75
# and last (the stored time series) lambda = Lpp = 4.41 m at the amplitude of benchmark run 179
# (H = 0.09259 m measured, steepness 2.1 %, the most linear of the series): heave, pitch and
# the wave-induced vertical bending moment at the S4/S5 joint (x = 1.90455 m from AP) of the RIGID
# ship by force summation (issue 10 item 5), linear flow. The tank's model is segmented with an
# elastic backbone (dry 2-node mode about 4.4 Hz, far above the 0.6 Hz wave); at the wave frequency it
# responds quasi-statically, so the rigid ship's VBM is the comparison (docs/validation.md).
# The same mesh, wave and masses as examples/hydroelastic_6750teu.yaml (there with 3 elastic modes).
# The segment file's z is above the keel, the hull file's z = 0 the waterline: offset by -T.
# The VBM reference height: the backbone of the hydroelastic example (0.25 m above the keel).
#
# Run:      hydroflex run validation/issc2021_6750teu/motions_linear_vbm.yaml -o out/issc_vbm
# Compare:  /usr/bin/python3 validation/scripts/compare_issc2021_6750teu.py out/issc_vbm/results.nc --run 179
# (the VBM time series of the last frequency; heave and pitch of every frequency); the VBM RAO per
# frequency: vertical_bending_moment_rao_magnitude(omega, cut) in results.nc.
case: motions
hull: {file: ../../../shared/hulls/issc2021_6750teu/surface_mesh_mode_scale.hst}
condition: {mass: 312.61, lcg: 2.13, vcg: 0.0717}
water: {density: 1000.0}
dofs: [heave, pitch]
mass_distribution: ../../../shared/validation/issc2021_6750teu_segment_masses.csv
mass_distribution_offset: {x: 0.0, z: -0.1846}
sectional_loads: {cuts_x: [1.90455], z_reference: 0.0654}   # m from AP; z above the waterline (file frame)
panels: {stations: 40, girth: 10}
free_surface: {upstream_lengths: 1.5, downstream_lengths: 1.5, side_lengths: 1.5, damping_lengths: 1.0,
               panels_per_length: 16, num_side: 16}
time: {time_step: 0.003}
waves: {amplitude: 0.046297, heading_deg: 180, frequencies: [4.3173, 3.3442, 3.0528, 2.8263, 3.7389], ramp_periods: 3, fit_periods: 6}
