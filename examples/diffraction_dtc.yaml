# Exciting forces on the DTC post-Panamax container ship model (1:59.407) at its design draught,
# zero speed, deep fresh water, in regular head seas: surge, heave and pitch by the time-domain
# Rankine panel method through the ship path (section-cut mean wetted surface, free-surface
# patches with a damping zone, half body with images about y = 0; constant panels), the mesh and
# free-surface extents of examples/radiation_dtc.yaml, with 32 free-surface panels per L (the mesh
# study in docs/validation.md: about 15 panels per wavelength keep the forces within 5 % of NEMOH, so
# this mesh resolves omega up to about 4.7 rad/s, kL 13). Reference: NEMOH v3 in
# ../shared/validation/dtc_nemoh_zero_speed.csv (docs/validation.md).
# Hull: Debian's openfoam-examples (installed by scripts/install-deps).
#
# Sample run:  hydroflex run examples/diffraction_dtc.yaml -o out/diffraction_dtc
# Phases refer to the wave crest at the hydrostatic reference point (results: reference_x).
case: diffraction
hull:
  file: /usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz
  format: stl
condition: {draft: 0.244, trim_deg: 0.0}
water: {density: 1000.0}
dofs: [surge, heave, pitch]
panels: {stations: 60, girth: 14}
free_surface: {upstream_lengths: 3.0, downstream_lengths: 3.0, side_lengths: 3.0, damping_lengths: 1.5,
               panels_per_length: 32, num_side: 32}
waves: {amplitude: 0.01, heading_deg: 180, frequencies: [2.5, 3.0, 3.5, 4.0, 4.5]}   # rad/s
reference: ../../shared/validation/dtc_nemoh_zero_speed.csv   # NEMOH v3 (code-to-code), drawn by hydroflex plot
