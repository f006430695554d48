find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(bccspline_tests
  test_context.cpp
  test_filters.cpp
  test_reconstruct.cpp
  test_tables.cpp
  test_truncated_octahedron.cpp
)
target_link_libraries(bccspline_tests PRIVATE bccspline::bccspline Catch2::Catch2WithMain OpenCL::OpenCL)
# The context tests reach the internal OpenCL layer (build failures, refused allocations).
target_include_directories(bccspline_tests PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
target_compile_options(bccspline_tests PRIVATE -Wall -Wextra)
catch_discover_tests(bccspline_tests PROPERTIES TIMEOUT 600)

# The command-line program: output format and clear failures.
set(cli $<TARGET_FILE:bccspline_cli>)
set(fails ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.sh)
add_test(NAME cli.kernel.values COMMAND ${cli} kernel --filter bcc1 0,0,0 0.5,0.5,0.5 0.25,0,0)
set_tests_properties(cli.kernel.values PROPERTIES
  PASS_REGULAR_EXPRESSION "^0 0 0 1\n0.5 0.5 0.5 0\n0.25 0 0 0.[0-9]+\n$")
add_test(NAME cli.devices COMMAND ${cli} devices)
set_tests_properties(cli.devices PROPERTIES PASS_REGULAR_EXPRESSION "Portable Computing Language")
add_test(NAME cli.version COMMAND ${cli} version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^bccspline ${PROJECT_VERSION}\n$")
add_test(NAME cli.filters COMMAND ${cli} filters --table 32 --quiet)
set_tests_properties(cli.filters PROPERTIES PASS_REGULAR_EXPRESSION "\\| box-cubic \\| bcc \\| \\[−2, 2\\]³ \\| 32 \\|")

foreach(case
    "unknown_filter|unknown filter 'bcc-x'|kernel --filter bcc-x 0,0,0"
    "order_out_of_range|order out of range|kernel --filter bcc9 0,0,0"
    "bad_point|bad point '0,0'|kernel --filter bcc1 0,0"
    "bad_number|bad point '1,a,2'|kernel --filter bcc1 1,a,2"
    "no_points|at least one point|kernel --filter bcc1"
    "bad_resolution|resolution 7 is out of range|kernel --filter bcc1 --table 7 0,0,0"
    "not_a_number|--table expects a whole number|kernel --filter bcc1 --table many 0,0,0"
    "no_exact_form|no exact spatial form|kernel --filter bcc3 --method exact 0,0,0"
    "unknown_device|no OpenCL device matches 'nosuch'|kernel --device nosuch --filter bcc1 0,0,0"
    "unknown_option|unknown option --colour|filters --colour"
    "unknown_command|unknown command 'render-all'|render-all")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 pattern)
  list(GET parts 2 arguments)
  separate_arguments(arguments UNIX_COMMAND "${arguments}")
  add_test(NAME cli.fails.${name} COMMAND ${fails} "${pattern}" ${cli} ${arguments})
endforeach()
add_subdirectory(install)
