# The seed's Table 1 case 17 on the DTC at MODEL scale 1:59.407 (Froude scaling of case_17.yaml,
# sea-water density kept; SOURCE.md): the same run as a tank test would make it, on the unscaled
# STL of openfoam-examples. Written by make_cases.py (edit there).
# basis_flow: uniform (Neumann-Kelvin): the double-body basis flow stagnates behind the transom, where
# a refined free surface carries a growing mode (docs/validation.md, "Table 1 on the DTC").
#   hydroflex run validation/dtc_table1/case_17_model_scale.yaml -o out/dtc_table1/17_model_scale
case: hydroelastic
hull: {file: /usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz, format: stl}
condition: {draft: 0.244079, trim_deg: 0.0, lcg: 2.9298904, vcg: 0.3341357}
water: {density: 1025.0}
speed: 1.201413
basis_flow: uniform
cache_directory: ../../out/dtc_table1/cache
dofs: [heave, pitch]
panels: {stations: 60, girth: 14}
free_surface: {upstream_lengths: 1.5, downstream_lengths: 1.5, side_lengths: 1.5, damping_lengths: 1.0, panels_per_length: 40,
  num_side: 32, filter_period: 0.049302}
time: {time_step: 0.0049302, duration: 13.104}
structure:
  model: modes
  beam:
    x_aft: -0.112781
    length: 6.273671
    elements: 40
    ends: free
    sections:
    - {x: -0.112781, mass_per_length: 0.141676, bending_stiffness_vertical: 94604.09, shear_stiffness_vertical: 953931.4,
      neutral_axis_z: 0.228929, mass_centre_z: 0.334136}
    point_masses_file: dtc_segment_masses_model_scale.csv
    target_two_node_frequency: 4.52436
  beam_offset: {x: 0.0, z: 0.0}
  elastic_modes: 3
  damping_ratio: 0.02
waves: {height: 0.151497, period: 1.99803, heading_deg: 180, ramp_periods: 3}
sectional_loads:
  cuts_x: [1.493932, 2.987863, 4.481795]
slamming:
  model: gwm
  sections: 41
  x_range: [4.965745, 5.975727]
  contact_points: 60
split_whipping: true
sensors:
- name: F1
  position: [5.453903, 0.201037, 0.302995]
  size: [0.043766, 0.043766]
- name: F2
  position: [5.521235, 0.176999, 0.302995]
  size: [0.043766, 0.043766]
- name: F3
  position: [5.588567, 0.152086, 0.302995]
  size: [0.043766, 0.043766]
- name: F4
  position: [5.655899, 0.125709, 0.302995]
  size: [0.043766, 0.043766]
- name: F5
  position: [5.723231, 0.09881, 0.302995]
  size: [0.043766, 0.043766]
- name: F6
  position: [5.790563, 0.072197, 0.302995]
  size: [0.043766, 0.043766]
- name: F7
  position: [5.857896, 0.047015, 0.302995]
  size: [0.043766, 0.043766]
- name: F8
  position: [5.453903, 0.26714, 0.370327]
  size: [0.043766, 0.043766]
- name: F9
  position: [5.521235, 0.243305, 0.370327]
  size: [0.043766, 0.043766]
- name: F10
  position: [5.588567, 0.217988, 0.370327]
  size: [0.043766, 0.043766]
- name: F11
  position: [5.655899, 0.191173, 0.370327]
  size: [0.043766, 0.043766]
- name: F12
  position: [5.723231, 0.162809, 0.370327]
  size: [0.043766, 0.043766]
- name: F13
  position: [5.790563, 0.132594, 0.370327]
  size: [0.043766, 0.043766]
- name: F14
  position: [5.857896, 0.100948, 0.370327]
  size: [0.043766, 0.043766]
- name: P1
  position: [5.655899, 0.102833, 0.269329]
- name: P2
  position: [5.655899, 0.155184, 0.336661]
- name: P3
  position: [5.790563, 0.05533, 0.269329]
- name: P4
  position: [5.790563, 0.098709, 0.336661]
