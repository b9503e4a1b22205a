# ISSC 2021 6750 TEU model (1:65), zero speed, regular head wave lambda = Lpp = 4.41 m, benchmark
# run 118 (H = 0.22928 m measured, steepness 5.2 %): heave, pitch and the vertical bending moment at
# the S4/S5 joint (x = 1.90455 m from AP) with weakly nonlinear Froude–Krylov and restoring.
# The steepness series of the benchmark (Experiments_STABLE.dat; copy this file and change the
# amplitude = H/2):  run 179 A = 0.046297 m (2.1 %), 115 A = 0.083775 (3.8 %), 118 A = 0.11464
# (5.2 %), 140 A = 0.19180 (8.7 %), 142 A = 0.231485 (10.5 %). Issue 10: the sagging peak must grow
# faster than the hogging peak with steepness (measured: sag/hog 1.33 at 2.1 % to 1.8–1.9 at
# 8.7–10.5 %, measured_motions_vbm.csv). The tank's VBM_4 is hogging-positive (SOURCE.md).
# omega below is the linear deep-water value for lambda = 4.41 m; the tank periods are shorter in the
# steep runs (1.6769 s at 2.1 % to 1.5921 s at 10.5 %, Stokes dispersion at fixed lambda).
#
# Run:      hydroflex run validation/issc2021_6750teu/motions_nonlinear_vbm_run118.yaml -o out/issc_118
# Compare:  /usr/bin/python3 validation/scripts/compare_issc2021_6750teu.py out/issc_118/results.nc --run 118
case: motions
hull: {file: ../../../shared/hulls/issc2021_6750teu/surface_mesh_mode_scale.hst}
condition: {mass: 312.61, lcg: 2.13, vcg: 0.0717}
water: {density: 1000.0}
dofs: [surge, heave, pitch]
mass_distribution: ../../../shared/validation/issc2021_6750teu_segment_masses.csv
mass_distribution_offset: {x: 0.0, z: -0.1846}         # the segment file's z is above the keel
springs: {surge: 112.0}
nonlinear: {froude_krylov: true, restoring: true}
sectional_loads: {cuts_x: [1.90455], z_reference: 0.0654}   # m from AP, file frame (issue 10 item 5)
panels: {stations: 60, girth: 14}
free_surface: {upstream_lengths: 3.0, downstream_lengths: 3.0, side_lengths: 3.0, damping_lengths: 1.5,
               panels_per_length: 32, num_side: 32}
waves: {amplitude: 0.11464, heading_deg: 180, frequencies: [3.7389], ramp_periods: 8, fit_periods: 4}
