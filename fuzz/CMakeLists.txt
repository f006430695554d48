# libFuzzer targets for the volume readers (BCCSPLINE_FUZZ=ON, clang only). They need only the
# file code of the library, so they compile those sources themselves, instrumented, rather
# than the whole OpenCL library.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BCCSPLINE_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()
set(_fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

include(${PROJECT_SOURCE_DIR}/cmake/volume_io_deps.cmake)
add_library(bccspline_fuzz_io STATIC
  ${PROJECT_SOURCE_DIR}/lib/src/io/atomic_file.cpp
  ${PROJECT_SOURCE_DIR}/lib/src/io/temporary_file.cpp
  ${PROJECT_SOURCE_DIR}/lib/src/core/volume.cpp
  ${PROJECT_SOURCE_DIR}/lib/src/io/volume_io.cpp
  ${PROJECT_SOURCE_DIR}/lib/src/io/volume_io_nifti.cpp
  ${PROJECT_SOURCE_DIR}/lib/src/io/volume_io_nrrd.cpp
  ${PROJECT_SOURCE_DIR}/lib/src/io/volume_io_raw.cpp)
target_include_directories(bccspline_fuzz_io PUBLIC ${PROJECT_SOURCE_DIR}/lib/include ${BCCSPLINE_GENERATED_INCLUDE_DIR}
                           PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
target_compile_definitions(bccspline_fuzz_io PUBLIC BCCSPLINE_STATIC_DEFINE)
target_include_directories(bccspline_fuzz_io SYSTEM PRIVATE ${BCCSPLINE_VOLUME_IO_INCLUDE_DIRS})
target_compile_options(bccspline_fuzz_io PRIVATE ${_fuzz_flags} -fsanitize=fuzzer-no-link)
target_link_libraries(bccspline_fuzz_io PUBLIC ${BCCSPLINE_VOLUME_IO_LIBRARIES} Threads::Threads)

foreach(name nifti nrrd raw)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE ${_fuzz_flags} -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE ${_fuzz_flags} -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE bccspline_fuzz_io)
endforeach()
