# coupling module: generic time integrators for structural models with an external-force callback
# (Newmark-β + fixed point + Aitken, ABM4 PECE). Depends on: core, structure (see
# docs/developer/overview.md); the coupled ship case builds on these.
hydroflex_add_sources(newmark_integrator.cpp aitken_relaxation.cpp fixed_point_coupler.cpp abm4_integrator.cpp)
hydroflex_add_sources(ship_section_loads.cpp)
hydroflex_add_test(newmark_integrator_test LABELS unit coupling)
hydroflex_add_test(fixed_point_coupler_test LABELS unit coupling)
hydroflex_add_test(abm4_integrator_test LABELS unit coupling)
hydroflex_add_benchmark(newmark_integrator_benchmark)
hydroflex_add_test(ship_section_loads_test LABELS unit validation coupling)
