# Forced heave and pitch of Journée's Wigley hull I at forward speed: A33, B33, A55, B55, A35, A53
# against Tables 2-I and 3-I of Delft report 0909 (validation/wigley_journee/SOURCE.md). The
# oscillation frequencies are the report's omega' = omega_e sqrt(L/g) = 1.66 ... 6.64, i.e.
# omega_e = 3 ... 12 rad/s (the frequencies below are encounter frequencies). Fn 0.2 and 0.4: change
# `froude_number`; the report uses the same omega' at every speed.
#
# Run:      hydroflex run validation/wigley_journee/cases/radiation_hull_I.yaml -o out/wigley_I_rad_fn03
# Compare:  /usr/bin/python3 validation/scripts/compare_wigley_journee.py out/wigley_I_rad_fn03/results.nc --hull I --fn 0.3
# Mesh: waves above omega_e ≈ 5 rad/s (lambda ≈ 2.5 m at zero speed) are short for 32 panels per L;
# refine or expect the warning of docs/user/diffraction.md.
case: radiation
hull: {wigley: {form: journee_1, freeboard: 0.1875, stations: 80, rows: 16}}
condition: {draft: 0.1875, vcg: -0.0175}        # KG 0.170 m (report p. 2); origin midship on the waterline
water: {density: 1000.0}                         # fresh water
froude_number: 0.3                               # U = 1.627 m/s: radiation by forced oscillation
basis_flow: double_body                          # or uniform (Neumann–Kelvin)
dofs: [heave, pitch]
panels: {stations: 60, girth: 12}
free_surface: {upstream_lengths: 3.0, downstream_lengths: 4.0, side_lengths: 3.0, damping_lengths: 1.5,
               panels_per_length: 32, num_side: 32}
frequencies: [3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0]   # rad/s, encounter frequency
