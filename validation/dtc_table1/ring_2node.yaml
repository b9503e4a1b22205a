# Calm-water ring of the DTC at zero speed: the 2-node mode released from q = 100 kg^0.5 m; the
# period of its modal coordinate gives the wet 2-node frequency (SOURCE.md, wet_frequency.py).
# Written by make_cases.py.
#   hydroflex run validation/dtc_table1/ring_2node.yaml -o out/dtc_table1/ring_2node

case: hydroelastic
hull: {file: ../../out/dtc_full_scale/DTC-full-scale.stl, format: stl}
condition: {draft: 14.5, trim_deg: 0.0, lcg: 174.056, vcg: 19.85}   # design draught; KG assumed (SOURCE.md)
water: {density: 1025.0}
# Set-up data of this mesh (the flow's LU and Dirichlet-to-Neumann matrix, the slamming tables),
# reused by every case of the same mesh and speed:
cache_directory: ../../out/dtc_table1/cache
dofs: [heave, pitch]
panels: {stations: 40, girth: 10}
free_surface: {upstream_lengths: 1.5, downstream_lengths: 1.5, side_lengths: 1.5, damping_lengths: 1.0,
               panels_per_length: 20, num_side: 16, filter_period: 0.38}
time: {time_step: 0.019, duration: 30}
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
initial: {mode: vertical_bending_2node, value: 100.0}
sectional_loads: {cuts_x: [177.5]}
