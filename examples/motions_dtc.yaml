# Heave and pitch of the free DTC container ship model (1:59.407) at zero speed in regular head
# seas, time domain, directly coupled with the Rankine free surface (ship path as
# examples/radiation_dtc.yaml). Mass = displacement, centre of gravity above the centre of
# buoyancy at the model's VCG, radii of gyration from the defaults (0.35 B, 0.25 L, 0.25 L).
#
# Sample run:  hydroflex run examples/motions_dtc.yaml -o out/motions_dtc
case: motions
hull:
  file: /usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz
  format: stl
condition: {draft: 0.244, trim_deg: 0.0, vcg: 0.334}   # KG 19.85 m full scale (assumed; heave and pitch hardly depend on it)
water: {density: 1000.0}
dofs: [heave, pitch]
panels: {stations: 40, girth: 10}
free_surface: {upstream_lengths: 3.0, downstream_lengths: 3.0, side_lengths: 3.0, damping_lengths: 1.5,
               panels_per_length: 16, num_side: 24}
waves: {amplitude: 0.01, heading_deg: 180, wavelength_ratios: [0.75, 1.0, 1.25, 1.5]}
