cmake_minimum_required(VERSION 3.18)
# PCL's CMake config needs C as well as C++ (DESIGN.md, platform facts).
project(bathbench VERSION 0.1.0 LANGUAGES C CXX)

# Release when no build type is given; never override the user's choice.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BATHBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BATHBENCH_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(BATHBENCH_WERROR "Treat warnings in bathbench's own code as errors" OFF)
# `bathbench import --realsense FILE.bag` (issue 18) needs Debian's ROS 1 bag and message
# libraries (scripts/setup.sh installs them); OFF builds without it and the command says so.
option(BATHBENCH_ROSBAG "RealSense .bag import with Debian's ROS 1 libraries" ON)
option(BATHBENCH_ROS2BAG "ROS 2 bag (sqlite3 storage) import with Debian's libsqlite3" ON)
# Hardening builds (issue 16; fuzz/README.md), each in a build folder of its own.
option(BATHBENCH_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer, stop at the first error"
       OFF)
option(BATHBENCH_FUZZ "The libFuzzer targets of fuzz/ (clang only), with ASan and UBSan" OFF)

if(BATHBENCH_SANITIZE OR BATHBENCH_FUZZ)
  # Everything built in such a tree is instrumented, so a bad access inside the readers is seen.
  set(bathbench_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all
                           -fno-omit-frame-pointer)
  add_compile_options(${bathbench_sanitizers})
  add_link_options(${bathbench_sanitizers})
endif()
if(BATHBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BATHBENCH_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Coverage feedback for every library; only the fuzz targets link libFuzzer's main().
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PCL 1.12 REQUIRED COMPONENTS common io kdtree search filters features keypoints registration)
find_package(nlohmann_json 3 REQUIRED)
# Open3D variants (issue 8); found here so that its imported target is visible in every folder.
find_package(Open3D REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Threads REQUIRED)

# Strict warnings on the project's own targets only; third-party headers are SYSTEM.
add_library(bathbench_warnings INTERFACE)
target_compile_options(bathbench_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                    -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual)
if(BATHBENCH_WERROR)
  target_compile_options(bathbench_warnings INTERFACE -Werror)
endif()

# PCL's exported include dirs are added as SYSTEM so its warnings stay out of ours.
add_library(bathbench_pcl INTERFACE)
target_include_directories(bathbench_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(bathbench_pcl INTERFACE ${PCL_LIBRARIES})
target_compile_definitions(bathbench_pcl INTERFACE ${PCL_DEFINITIONS})

add_subdirectory(datasets)
add_subdirectory(algorithms)
add_subdirectory(reports)
add_subdirectory(bench)

if(BATHBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BATHBENCH_FUZZ)
  add_subdirectory(fuzz)
endif()
