find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(bccspline_tests
  test_context.cpp
  test_derivatives.cpp
  test_exact.cpp
  test_exact_data.cpp
  test_exact_pointfold.cpp
  test_filters.cpp
  test_filter_registry.cpp
  test_frequency_response.cpp
  test_precise.cpp
  test_prefilter.cpp
  test_prefilter_boundary.cpp
  test_reconstruct.cpp
  test_render.cpp
  test_render_exact.cpp
  test_render_gradient_volume.cpp
  test_render_raycast.cpp
  test_render_blocks.cpp
  test_render_parts.cpp
  test_resample.cpp
  test_signals.cpp
  test_method_choice.cpp
  test_table_cache.cpp
  test_tables.cpp
  test_truncated_octahedron.cpp
  test_volume_io.cpp
)
# The tests reach internals (the OpenCL layer, build options, the table cache) through the static
# bccspline_internal, not through exported symbols of the shared library.
target_link_libraries(bccspline_tests PRIVATE bccspline_internal Catch2::Catch2WithMain)
target_compile_options(bccspline_tests PRIVATE -Wall -Wextra)
# Golden images and transfer functions of the render tests (tests/data/README.md).
target_compile_definitions(bccspline_tests PRIVATE BCCSPLINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# The volume file tests write their NIfTI and gzip input with niftilib's header struct and zlib.
include(${PROJECT_SOURCE_DIR}/cmake/volume_io_deps.cmake)
target_include_directories(bccspline_tests SYSTEM PRIVATE ${BCCSPLINE_VOLUME_IO_INCLUDE_DIRS})
target_link_libraries(bccspline_tests PRIVATE ${BCCSPLINE_VOLUME_IO_LIBRARIES})
# The on-disk table cache is off for every test: a test must exercise the tabulation of this
# build, not read a table a user's earlier run (or an older build) left in ~/.cache. The cache
# tests point BCCSPLINE_CACHE_DIR at a temporary folder of their own.
set(BCCSPLINE_TEST_ENVIRONMENT "BCCSPLINE_CACHE_DIR=off")
catch_discover_tests(bccspline_tests PROPERTIES TIMEOUT 600 ENVIRONMENT "${BCCSPLINE_TEST_ENVIRONMENT}")

# The command-line program: output format and clear failures.
set(cli $<TARGET_FILE:bccspline_cli>)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
# The Colin27 brain (Debian's mricron-data, from scripts/install-deps.sh). The downsample case
# puts it on BCC in {build}/colin27_bcc.nrrd (fixture colin_bcc), which other cases read.
set(colin /usr/share/mricron/templates/ch2.nii.gz)

# The command cases: each [name] of a file in tests/cli/cases/ is a test, a command with what it
# must print or how it must fail; tests/cli/run_case.py runs one and, when it fails, prints the
# command, what was expected and what came. A case's labels, timeout and fixture lines become its
# test's properties here. In the cases {tests} and {build} are this folder and its build folder,
# {colin} the brain, {version} the project's version.
set(cli_case_files program kernel reconstruct error filters spectrum volumes render)
# A case file missing from the list would be no test at all.
file(GLOB _case_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/cli/cases ${CMAKE_CURRENT_SOURCE_DIR}/cli/cases/*.cases)
foreach(_found IN LISTS _case_files)
  string(REGEX REPLACE "\\.cases$" "" _found ${_found})
  if(NOT _found IN_LIST cli_case_files)
    message(FATAL_ERROR "tests/cli/cases/${_found}.cases is not in cli_case_files")
  endif()
endforeach()
set(run_case ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_case.py --set cli=${cli}
    --set tests=${CMAKE_CURRENT_SOURCE_DIR} --set build=${CMAKE_CURRENT_BINARY_DIR} --set colin=${colin}
    --set version=${PROJECT_VERSION})
# What the render cases read and write: a raw volume of a single sample (one byte), and a folder
# for their images.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/one_sample.raw "A")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/render)
foreach(group IN LISTS cli_case_files)
  set(file ${CMAKE_CURRENT_SOURCE_DIR}/cli/cases/${group}.cases)
  # A case added or renamed configures the tests again.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(STRINGS ${file} lines REGEX "^(\\[.*\\]|(labels|timeout|fixture-setup|fixture-required): .*)$")
  foreach(line IN LISTS lines)
    if(line MATCHES "^\\[(.+)\\]$")
      set(name ${CMAKE_MATCH_1})
      add_test(NAME ${name} COMMAND ${run_case} ${file} ${name})
    elseif(line MATCHES "^labels: (.+)$")
      set_tests_properties(${name} PROPERTIES LABELS "${CMAKE_MATCH_1}")
    elseif(line MATCHES "^timeout: (.+)$")
      set_tests_properties(${name} PROPERTIES TIMEOUT "${CMAKE_MATCH_1}")
    elseif(line MATCHES "^fixture-setup: (.+)$")
      set_tests_properties(${name} PROPERTIES FIXTURES_SETUP "${CMAKE_MATCH_1}")
    elseif(line MATCHES "^fixture-required: (.+)$")
      set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "${CMAKE_MATCH_1}")
    endif()
  endforeach()
endforeach()
# The case runner fails, readably, where a case's expectation does not hold.
add_test(NAME cli.cases.wrong_expectation_fails COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_case_fails.sh
         ${cli} ${run_case})

# The commands whose checks are scripts of tests/cli/ (each says what it checks).
# What calibrate says it recorded, and a cache folder that holds what it cannot read.
foreach(case cache_is_file name_is_folder indicator table_folder read_only)
  add_test(NAME cli.cache.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cache_files.sh ${case} ${cli})
  set_tests_properties(cli.cache.${case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
# The filter report, run once and checked table by table; --table 32 is --table-size 32.
add_test(NAME cli.filters COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/filters.sh ${cli})

# Volume files: exact info output, NRRD round trip, and no partial output after a failed convert.
foreach(case info_raw convert_roundtrip no_partial_input no_partial_rename no_partial_write onto_input output_name
        fifo_inputs)
  add_test(NAME cli.volume.${case} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/volume_files.sh ${case} ${cli})
endforeach()

# A render in bands of rows (--band-rows) writes the same files, byte for byte, as in one piece.
foreach(case iso dvr_jitter devices_all)
  add_test(NAME cli.render.bands.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bands.sh ${case} ${cli})
endforeach()

# All outputs or none, no temporary file left (a failure, a signal, a file-size limit; one a
# killed run left is removed by the next), a long name's temporary name within NAME_MAX, two
# outputs never one file.
foreach(case render_failed_output render_same_output long_name figures_write_failure figures_rename_failure interrupted
        figures_interrupted interrupt_ignored killed file_size_limit)
  add_test(NAME cli.outputs.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/outputs.sh ${case} ${cli})
endforeach()

# info reads piece by piece (a 2 GiB file under a 600 MB limit); out of memory says how much.
# Label memory-limit: under AddressSanitizer, whose shadow memory needs terabytes of address
# space, a `ulimit -v` run cannot start, so the sanitizer stage leaves them out.
foreach(case info_raw_sparse info_nrrd_sparse out_of_memory out_of_memory_render render_bands driver_out_of_memory)
  add_test(NAME cli.memory.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/memory.sh ${case} ${cli})
  set_tests_properties(cli.memory.${case} PROPERTIES LABELS memory-limit)
endforeach()

# A render's progress on a terminal, none with --quiet or off a terminal.
add_test(NAME cli.render.progress COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/progress.sh ${cli})

# Tiling over two unequal devices (PoCL's pthread and basic drivers side by side).
foreach(mode iso dvr)
  add_test(NAME cli.render.two_devices_${mode} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/two_devices.sh ${cli} ${mode})
  set_tests_properties(cli.render.two_devices_${mode} PROPERTIES
    ENVIRONMENT "TRANSFER_FUNCTION=${CMAKE_CURRENT_SOURCE_DIR}/data/golden_dvr.tf")
endforeach()

# Successful commands leave stderr empty, cold kernel cache included.
add_test(NAME cli.quiet.reconstruct_bcc4 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/quiet_stderr.sh ${cli}
         reconstruct --signal gauss --resolution 8 --filter bcc4 --table-size 32 0,0,0)
# bcc3's exact programs (cl/exact/, generated) draw "4 warnings generated.".
add_test(NAME cli.quiet.kernel_bcc3_exact COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/quiet_stderr.sh ${cli}
         kernel --filter bcc3 --method exact 0,0,0)
add_test(NAME cli.quiet.downsample COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/quiet_stderr.sh ${cli}
         downsample ${colin} --to bcc --factor 4 -o out.nrrd --quiet)

# Points far outside the volume (and outside the kernel's support) keep their meaning.
add_test(NAME cli.far_points COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/far_points.sh ${cli})
add_test(NAME cli.reconstruct.prefilter_faces COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/prefilter_faces.sh ${cli}
         ${CMAKE_CURRENT_BINARY_DIR}/prefilter_faces)

# docs/cli.md's table lists every command's declared options, each described in the docs; the
# check fails where the table falls behind.
add_test(NAME cli.help.options_documented COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/options_documented.sh ${cli}
         ${PROJECT_SOURCE_DIR}/docs)
add_test(NAME cli.help.options_documented_fails COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/options_documented_fails.sh ${cli}
         ${PROJECT_SOURCE_DIR}/docs)
# Every option a --help lists is taken, and the usage lines name only those.
add_test(NAME cli.help.options_accepted COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/options_accepted.sh ${cli})

# Every command test of this folder: no user table cache (see catch_discover_tests).
get_property(_cli_tests DIRECTORY PROPERTY TESTS)
set_property(TEST ${_cli_tests} APPEND PROPERTY ENVIRONMENT "${BCCSPLINE_TEST_ENVIRONMENT}")
add_subdirectory(install)

# scripts/exact: the exact piecewise forms regenerated and compared byte for byte with the
# committed pieces and cl/exact/ (bcc2 written again from its pieces), then checked exactly
# (known values, symmetries, partition of unity, integral, continuity, the headers compiled).
# bcc3's checks need python-flint: scripts/build.sh installs it into build/exact-venv/ and passes
# that Python as Python3_EXECUTABLE.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME exact.generator COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/exact/check.py --quick)
  # Label generator: pure Python, which the sanitizer stage has nothing to instrument in. The
  # longest test of the suite (about 2 min, bcc3's re-derived cells): a high COST makes ctest -j
  # start it first, beside the others, instead of last and alone.
  set_tests_properties(exact.generator PROPERTIES TIMEOUT 900 PASS_REGULAR_EXPRESSION "all checks passed"
                       LABELS generator COST 1000)
  # docs/benchmarks.md: every measured table as scripts/bench_tables.py writes it from the
  # committed bench JSON (docs/bench-*.json). Label docs: no compiled code.
  add_test(NAME docs.bench_tables COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/bench_tables.py --check)
  set_tests_properties(docs.bench_tables PROPERTIES LABELS docs)
endif()

# The README's C++ example is examples/cpp/reconstruct.cpp, which install.examples builds and runs.
add_test(NAME docs.readme_example COMMAND bash -c
  "diff <(sed -n '/^```cpp$/,/^```$/p' '${PROJECT_SOURCE_DIR}/README.md' | sed '1d;/^```$/,$d') '${PROJECT_SOURCE_DIR}/examples/cpp/reconstruct.cpp'")
set_tests_properties(docs.readme_example PROPERTIES LABELS docs)
# The README stays an overview: at most 200 lines, its opening paragraph at most ten.
add_test(NAME docs.readme_length COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_readme.sh ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(docs.readme_length PROPERTIES LABELS docs)

# The shared libraries export their public API only (symbols are hidden by default).
if(BUILD_SHARED_LIBS)
  add_test(NAME symbols.core COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.sh
           $<TARGET_FILE:bccspline> "bccspline::reference::" "ErrorFigures|contact_sheet" "[Ss]ignal" "angular_error|ErrorStatistics")
  add_test(NAME symbols.study COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.sh $<TARGET_FILE:bccspline_study>)
endif()

# Label long: the slowest whole-command runs, which the sanitizer stage leaves out (their code
# paths run under it in the unit tests and the shorter CLI tests); also the cases with the line
# `labels: long` (cli.calibrate, cli.figures.small).
set_tests_properties(cli.quiet.downsample cli.outputs.render_failed_output cli.outputs.figures_rename_failure
                     PROPERTIES LABELS long)
