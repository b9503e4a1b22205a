# rankine module: time-domain 3-D Rankine panel method (panels, influence integrals, boundary
# problem, free-surface time marching, radiation, the ship path's meshes and the steppable ship flow).
# Depends on: core, geometry, waves.
hydroflex_add_sources(panel.cpp panel_integrals.cpp symmetry.cpp hemisphere_mesh.cpp dense_lu.cpp
                      boundary_problem.cpp surface_basis.cpp rigid_modes.cpp free_surface_filter.cpp
                      free_surface_marcher.cpp radiation_solver.cpp hemisphere_radiation.cpp
                      local_vertical_derivative.cpp)
hydroflex_add_sources(diffraction_solver.cpp motion_solver.cpp basis_flow.cpp sea_diffraction.cpp)
hydroflex_add_sources(nonlinear_froude_krylov.cpp surface_gradient.cpp ship_flow.cpp ship_mesh.cpp load_modes.cpp
                      flow_estimate.cpp flow_operator_cache.cpp)
hydroflex_add_test(panel_integrals_test LABELS unit rankine)
hydroflex_add_test(boundary_problem_test LABELS unit rankine)
hydroflex_add_test(dense_lu_test LABELS unit rankine)
hydroflex_add_test(body_checks_test LABELS unit rankine)
hydroflex_add_test(surface_basis_test LABELS unit rankine)
hydroflex_add_test(free_surface_marcher_test LABELS unit rankine)
hydroflex_add_test(basis_flow_test LABELS unit rankine)
hydroflex_add_test(surface_gradient_test LABELS unit rankine)
hydroflex_add_test(radiation_solver_test LABELS validation rankine)
hydroflex_add_test(diffraction_solver_test LABELS validation rankine)
hydroflex_add_test(motion_solver_test LABELS validation rankine)
hydroflex_add_test(sea_diffraction_test LABELS validation rankine)
hydroflex_add_test(ship_flow_test LABELS unit rankine)
hydroflex_add_test(flow_operator_cache_test LABELS unit rankine)
hydroflex_add_test(local_vertical_derivative_test LABELS unit rankine)
hydroflex_add_test(rankine_slow_test LABELS validation slow rankine)
hydroflex_add_benchmark(rankine_benchmark)
hydroflex_add_test(nonlinear_froude_krylov_test LABELS unit validation rankine)
hydroflex_add_benchmark(nonlinear_froude_krylov_benchmark)
