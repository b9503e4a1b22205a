# The ISSC 2021 6750 TEU segmented model (1:65) in the benchmark's steepest regular head wave (run 142,
# H = 0.463 m, H/lambda = 10.5 %, lambda = Lpp) at zero speed with bow-flare slamming (GWM, 21 sections)
# and split_whipping: the linear flow, rigid heave and pitch plus
# the backbone's lowest vertical bending modes, coupled in time with the Rankine flow.
#   hydroflex run examples/hydroelastic_6750teu_slamming.yaml -o out/hydroelastic_6750teu_slamming
# Mass: the nine segment masses (../shared/validation, z above the keel: beam_offset.z = -T puts
# them in the hull file frame, z = 0 at the waterline) on a light uniform backbone. Stiffness: EI
# scaled to a dry 2-node frequency of 4.43 Hz, an ASSUMPTION (examples/beam_modes_6750teu.yaml).
# Output: modal coordinates, heave and pitch, and the VBM at the S4/S5 joint (x = 1.90455 m from AP,
# the tank's VBM_4) by force summation (and by modal superposition); measured in
# validation/issc2021_6750teu/measured_motions_vbm.csv (runs 179 and 142).
# Sensors on the bow flare (like the seed's force sensors near the FP, Fig. 10): eight force panels
# of 0.04 m x 0.04 m (2.6 m x 2.6 m full scale) at x = 3.95 ... 4.25 m from AP, z = 0.05 and 0.10 m
# above the calm waterline, and two pressure gauges; y is the port half-breadth of the hull file at
# (x, z), read from its panels (the cut of the mesh). Output: sensor_force(time, sensor) with its
# impact, added-mass and hydrostatic parts, sensor_pressure, and sensor_peak_mean3 (the mean of the
# three largest peaks, the seed's Fig. 19); reported in docs/validation.md.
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
waves: {height: 0.463, period: 1.6805, heading_deg: 180, ramp_periods: 3}   # lambda = Lpp: omega = 3.7389 rad/s
sectional_loads: {cuts_x: [1.90455]}
slamming: {model: gwm, sections: 21, x_range: [3.7, 4.3], contact_points: 60}   # bow flare, x from AP
split_whipping: true
sensors:
  - {name: F1, position: [3.95, 0.150612, 0.05], size: [0.04, 0.04]}
  - {name: F2, position: [4.05, 0.125499, 0.05], size: [0.04, 0.04]}
  - {name: F3, position: [4.15, 0.100024, 0.05], size: [0.04, 0.04]}
  - {name: F4, position: [4.25, 0.074134, 0.05], size: [0.04, 0.04]}
  - {name: F5, position: [3.95, 0.203171, 0.10], size: [0.04, 0.04]}
  - {name: F6, position: [4.05, 0.180332, 0.10], size: [0.04, 0.04]}
  - {name: F7, position: [4.15, 0.156532, 0.10], size: [0.04, 0.04]}
  - {name: F8, position: [4.25, 0.130175, 0.10], size: [0.04, 0.04]}
  - {name: P1, position: [4.05, 0.097935, 0.02]}
  - {name: P2, position: [4.05, 0.152633, 0.075]}
