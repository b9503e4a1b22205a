# Cross-module integration tests: the CLI end to end (exit codes, messages), the Python post-processor.
hydroflex_add_test(cli_test LABELS integration cli)
target_compile_definitions(cli_test PRIVATE HYDROFLEX_CLI="$<TARGET_FILE:hydroflex_cli>")
add_dependencies(cli_test hydroflex_cli)
# The bad-input catalogue: malformed case and hull files through the CLI (exit code + message).
hydroflex_add_test(bad_inputs_test LABELS integration cli)
target_compile_definitions(bad_inputs_test PRIVATE HYDROFLEX_CLI="$<TARGET_FILE:hydroflex_cli>")
add_dependencies(bad_inputs_test hydroflex_cli)

add_test(NAME python_post COMMAND ${HYDROFLEX_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
set_tests_properties(python_post PROPERTIES LABELS "integration;python" TIMEOUT 300
  ENVIRONMENT "HYDROFLEX_CLI=$<TARGET_FILE:hydroflex_cli>;MPLBACKEND=Agg")

# SIGKILL at random moments of `hydroflex run` and two runs into one folder (tests/kill_test.py).
add_test(NAME cli_kill COMMAND ${HYDROFLEX_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/kill_test.py)
set_tests_properties(cli_kill PROPERTIES LABELS "integration;cli" TIMEOUT 300
  ENVIRONMENT "HYDROFLEX_CLI=$<TARGET_FILE:hydroflex_cli>")
