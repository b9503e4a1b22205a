# structure module: hull-girder beam FE, dry modes, Rayleigh damping, 3-D FE modes from CalculiX,
# sectional loads. Depends on: core (see docs/developer/overview.md).
hydroflex_add_sources(section_table.cpp timoshenko_beam.cpp dry_modes.cpp sectional_loads.cpp calculix_modes.cpp)
hydroflex_add_sources(rigid_body_section_loads.cpp)
hydroflex_add_test(calculix_modes_test LABELS unit structure)
hydroflex_add_test(sectional_loads_test LABELS unit structure)
hydroflex_add_test(timoshenko_beam_test LABELS unit structure)
hydroflex_add_benchmark(dry_modes_benchmark)
hydroflex_add_test(rigid_body_section_loads_test LABELS unit structure)
