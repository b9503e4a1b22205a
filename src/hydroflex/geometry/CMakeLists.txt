# geometry module: hull readers, meshes, hydrostatics, section cuts, wetted-surface clipping,
# mean wetted surface panels and the free-surface grid. Depends on: core.
hydroflex_add_sources(
  hull_mesh.cpp
  mesh_readers.cpp
  wigley_hull.cpp
  wetted_surface.cpp
  hydrostatics.cpp
  section_cut.cpp
  hull_input.cpp
  mean_wetted_surface.cpp
  free_surface_grid.cpp
  mass_distribution.cpp)
hydroflex_add_test(hull_mesh_test LABELS unit geometry)
hydroflex_add_test(mesh_readers_test LABELS unit geometry)
hydroflex_add_test(hydrostatics_test LABELS unit geometry)
hydroflex_add_test(wetted_surface_test LABELS unit geometry)
hydroflex_add_test(section_cut_test LABELS unit geometry)
hydroflex_add_test(mean_wetted_surface_test LABELS unit geometry)
hydroflex_add_benchmark(geometry_benchmark)
hydroflex_add_test(hull_input_test LABELS unit geometry)
hydroflex_add_test(mass_distribution_test LABELS unit geometry)
