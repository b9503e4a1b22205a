# The seed's Table 1 case 52 on the DTC at full scale (validation/dtc_table1/SOURCE.md):
# T = 13.65 s, H = 9 m, heading 0 deg, 0 kn; stern slamming.
# Written by make_cases.py (edit there). The full-scale hull is made by make_full_scale_hull.py:
#   /usr/bin/python3 validation/dtc_table1/make_full_scale_hull.py
#   hydroflex run validation/dtc_table1/case_52.yaml -o out/dtc_table1/52
case: hydroelastic
hull: {file: ../../out/dtc_full_scale/DTC-full-scale.stl, format: stl}
condition: {draft: 14.5, trim_deg: 0.0, lcg: 174.056, vcg: 19.85}   # design draught; KG assumed (SOURCE.md)
water: {density: 1025.0}
# basis_flow: uniform (Neumann-Kelvin): the double-body basis flow stagnates behind the transom, where
# a refined free surface carries a growing mode (docs/validation.md, "Table 1 on the DTC").
# At zero speed the two basis flows coincide; the key keeps the six cases alike.
basis_flow: uniform
# Set-up data of this mesh (the flow's LU and Dirichlet-to-Neumann matrix, the slamming tables),
# reused by every case of the same mesh and speed:
cache_directory: ../../out/dtc_table1/cache
dofs: [heave, pitch]
panels: {stations: 60, girth: 14}
free_surface: {upstream_lengths: 1.5, downstream_lengths: 1.5, side_lengths: 1.5, damping_lengths: 1.0,
               panels_per_length: 40, num_side: 32, filter_period: 0.38}
time: {time_step: 0.038, duration: 123}   # ramp 3 + 6 encounter periods of 13.650 s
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
waves: {height: 9, period: 13.65, heading_deg: 0, ramp_periods: 3}
sectional_loads: {cuts_x: [88.75, 177.5, 266.25]}   # 0.25, 0.5, 0.75 Lpp
slamming: {model: gwm, sections: 41, x_range: [-6, 14], contact_points: 60}
split_whipping: true
sensors:
  - {name: F1, position: [-4, 12.587, 15.528], size: [2.6, 2.6]}
  - {name: F2, position: [-2, 11.859, 15.256], size: [2.6, 2.6]}
  - {name: F3, position: [0, 11.211, 14.983], size: [2.6, 2.6]}
  - {name: F4, position: [2, 10.606, 14.709], size: [2.6, 2.6]}
  - {name: F5, position: [4, 10.052, 14.435], size: [2.6, 2.6]}
  - {name: F6, position: [6, 9.616, 14.159], size: [2.6, 2.6]}
  - {name: F7, position: [8, 9.030, 13.857], size: [2.6, 2.6]}
  - {name: F8, position: [-4, 19.247, 16.528], size: [2.6, 2.6]}
  - {name: F9, position: [-2, 18.985, 16.256], size: [2.6, 2.6]}
  - {name: F10, position: [0, 18.738, 15.983], size: [2.6, 2.6]}
  - {name: F11, position: [2, 18.517, 15.709], size: [2.6, 2.6]}
  - {name: F12, position: [4, 18.322, 15.435], size: [2.6, 2.6]}
  - {name: F13, position: [6, 18.150, 15.159], size: [2.6, 2.6]}
  - {name: F14, position: [8, 17.826, 14.857], size: [2.6, 2.6]}
  - {name: P1, position: [0, 6.178, 14.683]}
  - {name: P2, position: [0, 16.114, 15.483]}
  - {name: P3, position: [4, 5.302, 14.135]}
  - {name: P4, position: [4, 15.559, 14.935]}
