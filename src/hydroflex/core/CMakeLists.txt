# core: error types, constants, logging, version, run summary and progress, CSV number tables. Depends on: nothing.
hydroflex_add_sources(error.cpp log.cpp run_summary.cpp number_table.cpp input_file.cpp run_estimate.cpp cache_file.cpp)
hydroflex_add_test(error_test LABELS unit core)
hydroflex_add_test(number_table_test LABELS unit core)
hydroflex_add_test(input_file_test LABELS unit core)
hydroflex_add_test(dense_product_test LABELS unit core)
hydroflex_add_test(cache_file_test LABELS unit core)
