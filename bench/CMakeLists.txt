# bccspline-bench: the benchmark harness (see bench/README.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_library(FFTW3F_THREADS_LIBRARY NAMES fftw3f_threads REQUIRED)

# The bench's own kernels (raw lookups, the old reconstruction loop), embedded like the
# library's: bccspline::bench_kernels::<name> (cmake/kernel_sources.cmake).
include(${PROJECT_SOURCE_DIR}/cmake/kernel_sources.cmake)
bccspline_kernel_sources(bccspline_bench_kernels
  NAMESPACE bccspline::bench_kernels
  HEADER bench_kernel_sources.hpp
  FILES lookup_raw.cl box_loop.cl)

# The baselines are built for this machine (-O3 -march=native, OpenMP), so that the comparison
# is with the best plain C++ the compiler makes of the same loop; the library stays portable.
add_library(bccspline_bench_baselines STATIC cpu_reconstruct.cpp closed_form.cpp fftw_baseline.cpp)
target_compile_options(bccspline_bench_baselines PRIVATE -O3 -march=native -Wall -Wextra)
# The bench reaches internals (filter_program.hpp, the OpenCL layer) through bccspline_internal.
target_link_libraries(bccspline_bench_baselines PUBLIC bccspline_internal OpenMP::OpenMP_CXX
                      PkgConfig::FFTW3F ${FFTW3F_THREADS_LIBRARY})

add_executable(bccspline_bench
  main.cpp
  options.cpp
  report.cpp
  workloads.cpp
  device_runs.cpp
  suites.cpp
  render_rows.cpp
  startup.cpp)
set_target_properties(bccspline_bench PROPERTIES OUTPUT_NAME bccspline-bench)
target_link_libraries(bccspline_bench PRIVATE bccspline_bench_baselines bccspline_bench_kernels)
target_compile_options(bccspline_bench PRIVATE -Wall -Wextra)
# Where the bench finds vtk_peer.py, the VTK peer of the render-brain rows (render_rows.cpp).
target_compile_definitions(bccspline_bench PRIVATE BCCSPLINE_BENCH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

if(BCCSPLINE_BUILD_TESTS)
  # The smoke run: every row family at toy sizes, then the JSON is checked for its keys.
  add_test(NAME bench.smoke
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:bccspline_bench>
            -DJSON=${CMAKE_CURRENT_BINARY_DIR}/smoke.json
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_smoke.cmake)
  # COST: started early by ctest -j, beside the short tests. On 2 cores with other builds running
  # it took 46 s, and 233 s on a cold PoCL kernel cache (most of a run is program builds): the
  # limit is the test binary's cases' own, with room for a slower machine.
  set_tests_properties(bench.smoke PROPERTIES TIMEOUT 600 COST 100 LABELS bench
                       ENVIRONMENT "BCCSPLINE_CACHE_DIR=off")
  # The VTK peer rows: left out cleanly without VTK, parsed when a peer runs (a stand-in for VTK).
  add_test(NAME bench.peer
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:bccspline_bench>
            -DJSON=${CMAKE_CURRENT_BINARY_DIR}/peer.json -DFAKE=${CMAKE_CURRENT_SOURCE_DIR}/fake_vtk_peer.sh
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_peer.cmake)
  set_tests_properties(bench.peer PROPERTIES TIMEOUT 600 LABELS bench
                       ENVIRONMENT "BCCSPLINE_CACHE_DIR=off")
endif()
