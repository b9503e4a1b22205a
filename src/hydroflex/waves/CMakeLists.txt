# waves module: incident wave fields (IncidentWave interface, AiryWave). Depends on: core.
hydroflex_add_sources(airy_wave.cpp ramped_wave.cpp)
hydroflex_add_test(airy_wave_test LABELS unit waves)
