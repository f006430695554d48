# A project outside the bccspline tree that uses an installed libbccspline through its CMake
# package. Configured by ../run_consumer.sh with CMAKE_PREFIX_PATH set to the install prefix.
cmake_minimum_required(VERSION 3.20)
project(bccspline_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Optional: a version to ask for, which exercises bccsplineConfigVersion.cmake.
set(BCCSPLINE_REQUIRED_VERSION "" CACHE STRING "Version to pass to find_package(bccspline)")
find_package(bccspline ${BCCSPLINE_REQUIRED_VERSION} CONFIG REQUIRED)
message(STATUS "Using bccspline ${bccspline_VERSION} from ${bccspline_DIR}")

add_executable(bccspline_consumer main.cpp)
target_link_libraries(bccspline_consumer PRIVATE bccspline::bccspline)
