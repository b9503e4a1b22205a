# The seed's Table 1 case 18 on the DTC at full scale (validation/dtc_table1/SOURCE.md):
# T = 15.4 s, H = 12 m, heading 180 deg, 18 kn; bow slamming.
# Written by make_cases.py (edit there). The full-scale hull is made by make_full_scale_hull.py:
#   /usr/bin/python3 validation/dtc_table1/make_full_scale_hull.py
#   hydroflex run validation/dtc_table1/case_18.yaml -o out/dtc_table1/18
case: hydroelastic
hull: {file: ../../out/dtc_full_scale/DTC-full-scale.stl, format: stl}
condition: {draft: 14.5, trim_deg: 0.0, lcg: 174.056, vcg: 19.85}   # design draught; KG assumed (SOURCE.md)
water: {density: 1025.0}
speed: 9.260   # 18 kn
# basis_flow: uniform (Neumann-Kelvin): the double-body basis flow stagnates behind the transom, where
# a refined free surface carries a growing mode (docs/validation.md, "Table 1 on the DTC").
basis_flow: uniform
# Set-up data of this mesh (the flow's LU and Dirichlet-to-Neumann matrix, the slamming tables),
# reused by every case of the same mesh and speed:
cache_directory: ../../out/dtc_table1/cache
dofs: [heave, pitch]
panels: {stations: 60, girth: 14}
free_surface: {upstream_lengths: 1.5, downstream_lengths: 1.5, side_lengths: 1.5, damping_lengths: 1.0,
               panels_per_length: 40, num_side: 32, filter_period: 0.38}
time: {time_step: 0.038, duration: 101}   # ramp 3 + 6 encounter periods of 11.118 s
structure:
  model: modes
  beam:
    x_aft: -6.7
    length: 372.7
    elements: 40
    ends: free
    sections:   # light uniform backbone (SOURCE.md); EI and kGA scaled together by the target
      - {x: -6.7, mass_per_length: 500.0, bending_stiffness_vertical: 7.0e13, shear_stiffness_vertical: 2.0e11,
         neutral_axis_z: 13.6, mass_centre_z: 19.85}
    point_masses_file: dtc_segment_masses.csv
    target_two_node_frequency: 0.587   # Hz dry: 0.43 Hz wet (ring_2node.yaml, SOURCE.md)
  beam_offset: {x: 0.0, z: 0.0}   # the hull file's frame: x from the AP, z above the keel
  elastic_modes: 3
  damping_ratio: 0.02
waves: {height: 12, period: 15.4, heading_deg: 180, ramp_periods: 3}
sectional_loads: {cuts_x: [88.75, 177.5, 266.25]}   # 0.25, 0.5, 0.75 Lpp
slamming: {model: gwm, sections: 41, x_range: [295, 355], contact_points: 60}
split_whipping: true
sensors:
  - {name: F1, position: [324, 11.943, 18.000], size: [2.6, 2.6]}
  - {name: F2, position: [328, 10.515, 18.000], size: [2.6, 2.6]}
  - {name: F3, position: [332, 9.035, 18.000], size: [2.6, 2.6]}
  - {name: F4, position: [336, 7.468, 18.000], size: [2.6, 2.6]}
  - {name: F5, position: [340, 5.870, 18.000], size: [2.6, 2.6]}
  - {name: F6, position: [344, 4.289, 18.000], size: [2.6, 2.6]}
  - {name: F7, position: [348, 2.793, 18.000], size: [2.6, 2.6]}
  - {name: F8, position: [324, 15.870, 22.000], size: [2.6, 2.6]}
  - {name: F9, position: [328, 14.454, 22.000], size: [2.6, 2.6]}
  - {name: F10, position: [332, 12.950, 22.000], size: [2.6, 2.6]}
  - {name: F11, position: [336, 11.357, 22.000], size: [2.6, 2.6]}
  - {name: F12, position: [340, 9.672, 22.000], size: [2.6, 2.6]}
  - {name: F13, position: [344, 7.877, 22.000], size: [2.6, 2.6]}
  - {name: F14, position: [348, 5.997, 22.000], size: [2.6, 2.6]}
  - {name: P1, position: [336, 6.109, 16.000]}
  - {name: P2, position: [336, 9.219, 20.000]}
  - {name: P3, position: [344, 3.287, 16.000]}
  - {name: P4, position: [344, 5.864, 20.000]}
