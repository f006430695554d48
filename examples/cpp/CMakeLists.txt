# The C++ examples, a project of their own built against an installed bccspline:
#   cmake -S examples/cpp -B build-examples -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-examples
# The test suite builds and runs them the same way (tests/install, install.examples).
cmake_minimum_required(VERSION 3.20)
project(bccspline_examples LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(bccspline CONFIG REQUIRED)

foreach(example reconstruct render_isosurface resample_cc_to_bcc)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE bccspline::bccspline)
endforeach()
