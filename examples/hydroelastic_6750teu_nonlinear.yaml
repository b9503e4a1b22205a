# The ISSC 2021 6750 TEU segmented model (1:65) as a flexible ship in a regular head wave at zero
# speed, lambda = Lpp, with the weakly nonlinear Froude-Krylov and restoring pressure integrated over
# the deformed hull up to the deck (docs/theory/hydroelastic.md §6): the linear example
# examples/hydroelastic_6750teu.yaml plus the `nonlinear:` block. Wave height of the benchmark's
# run 179 (H/lambda 2.1 %); the steepness series of validation/issc2021_6750teu/SOURCE.md is run by
# changing `waves.height` (runs 115, 118, 140, 142: 0.16755, 0.22928, 0.38360, 0.46297 m), at
# lambda = Lpp (period 1.6805 s; docs/validation.md, hydroelastic section).
#   hydroflex run examples/hydroelastic_6750teu_nonlinear.yaml -o out/hydroelastic_6750teu_nonlinear
#   /usr/bin/python3 validation/scripts/compare_issc2021_6750teu_hydroelastic.py \
#       out/hydroelastic_6750teu_nonlinear/results.nc --run 179
case: hydroelastic
hull: {file: ../../shared/hulls/issc2021_6750teu/surface_mesh_mode_scale.hst}
condition: {mass: 313.07, lcg: 2.13, vcg: 0.0717}
water: {density: 1000.0}
dofs: [heave, pitch]
panels: {stations: 40, girth: 10}
free_surface: {upstream_lengths: 1.5, downstream_lengths: 1.5, side_lengths: 1.5, damping_lengths: 1.0,
               panels_per_length: 16, num_side: 16}
time: {time_step: 0.003}   # 20 steps per period of the 4-node mode (15.9 Hz wet)
structure:
  model: modes
  beam:
    x_aft: -0.10
    length: 4.55
    elements: 40
    ends: free
    sections:
      - {x: -0.10, mass_per_length: 0.1, bending_stiffness_vertical: 1.0e4, neutral_axis_z: 0.25}
    point_masses_file: ../../shared/validation/issc2021_6750teu_segment_masses.csv
    target_two_node_frequency: 4.43   # Hz (assumed)
  beam_offset: {x: 0.0, z: -0.1846}   # the segment masses' z is above the keel; T = 0.1846 m
  elastic_modes: 3
  damping_ratio: 0.02
waves: {height: 0.0926, period: 1.6805, heading_deg: 180, ramp_periods: 3}   # lambda = Lpp: omega = 3.7389 rad/s
sectional_loads: {cuts_x: [1.90455]}
nonlinear: {froude_krylov: true, restoring: true, stretching: linear}
