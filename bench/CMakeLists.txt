# bccspline-bench: the benchmark harness (see bench/README.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_library(FFTW3F_THREADS_LIBRARY NAMES fftw3f_threads REQUIRED)

# The bench's own kernels (raw lookups, the old reconstruction loop), embedded like the
# library's (cmake/embed_kernel.cmake).
set(_bench_kernels "")
foreach(name lookup_raw box_loop)
  set(_out "${CMAKE_CURRENT_BINARY_DIR}/${name}_cl.cpp")
  add_custom_command(
    OUTPUT "${_out}"
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/${name}.cl -DOUT=${_out} -DNAME=${name}_cl
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_kernel.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cl ${PROJECT_SOURCE_DIR}/cmake/embed_kernel.cmake
    COMMENT "Embedding OpenCL source ${name}.cl"
    VERBATIM)
  list(APPEND _bench_kernels "${_out}")
endforeach()

# The baselines are built for this machine (-O3 -march=native, OpenMP), so that the comparison
# is with the best plain C++ the compiler makes of the same loop; the library stays portable.
add_library(bccspline_bench_baselines STATIC cpu_reconstruct.cpp fftw_baseline.cpp)
target_compile_options(bccspline_bench_baselines PRIVATE -O3 -march=native -Wall -Wextra)
target_include_directories(bccspline_bench_baselines PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)  # filter_program.hpp
target_link_libraries(bccspline_bench_baselines PUBLIC bccspline::bccspline OpenMP::OpenMP_CXX
                      PkgConfig::FFTW3F ${FFTW3F_THREADS_LIBRARY})

add_executable(bccspline_bench
  main.cpp
  options.cpp
  report.cpp
  workloads.cpp
  device_runs.cpp
  suites.cpp
  render_rows.cpp
  startup.cpp
  ${_bench_kernels})
set_target_properties(bccspline_bench PROPERTIES OUTPUT_NAME bccspline-bench)
# The device timings reach the library's OpenCL layer (resident buffers, the clFFT plan).
target_include_directories(bccspline_bench PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
target_link_libraries(bccspline_bench PRIVATE bccspline_bench_baselines OpenCL::OpenCL clFFT
                      nlohmann_json::nlohmann_json)
target_compile_options(bccspline_bench PRIVATE -Wall -Wextra)

if(BCCSPLINE_BUILD_TESTS)
  # The smoke run: every row family at toy sizes, then the JSON is checked for its keys.
  add_test(NAME bench.smoke
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:bccspline_bench>
            -DJSON=${CMAKE_CURRENT_BINARY_DIR}/smoke.json
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_smoke.cmake)
  set_tests_properties(bench.smoke PROPERTIES TIMEOUT 120 LABELS bench
                       ENVIRONMENT "BCCSPLINE_CACHE_DIR=off")
endif()
