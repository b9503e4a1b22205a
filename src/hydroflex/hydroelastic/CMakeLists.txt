# hydroelastic module: the flexible ship coupled in time with the Rankine flow and slamming (issue
# 12): the hull girder's modes on the hull surface, their generalised restoring, the modal ship
# (Variant B) and the beam ship (Variant A: the beam's nodal DOFs).
# Depends on: core, geometry, waves, rankine, slamming, structure, coupling.
hydroflex_add_sources(girder_modes.cpp generalized_restoring.cpp modal_ship.cpp modal_slamming.cpp
                      modal_nonlinear_loads.cpp cut_loads.cpp beam_ship.cpp)
hydroflex_add_test(hydroelastic_test LABELS unit hydroelastic)
hydroflex_add_test(cut_loads_test LABELS unit hydroelastic)
hydroflex_add_test(beam_ship_test LABELS unit hydroelastic TIMEOUT 600)  # about 290 s under ASan on 2 cores
hydroflex_add_benchmark(hydroelastic_benchmark)
