cmake_minimum_required(VERSION 3.25)
project(femesh VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ccache, where installed, makes rebuilds and the builds of other work trees cheap.
find_program(FEMESH_CCACHE ccache)
if(FEMESH_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${FEMESH_CCACHE})
endif()

option(FEMESH_BUILD_TESTS "Build the test suite" ON)
option(FEMESH_BUILD_BENCH "Build the Google Benchmark programs" ON)
# `make sanitize` and `make fuzz` (build-sanitize/, clang): AddressSanitizer and
# UndefinedBehaviorSanitizer on everything, the first UB aborting; with
# FEMESH_FUZZ the code is also instrumented for libFuzzer and fuzz/ is built.
option(FEMESH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(FEMESH_FUZZ "Build the libFuzzer targets of fuzz/ (clang)" OFF)
if(FEMESH_SANITIZE OR FEMESH_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FEMESH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# `import femesh`: the pybind11 module in python/, for Debian's /usr/bin/python3.
option(FEMESH_BUILD_PYTHON "Build the Python module (python/, pybind11)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(CGAL REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel IOGeometry IOImage IOLegacy IOPLY IOXML FiltersCore FiltersVerdict)
# DICOM series (any transfer syntax, compressed ones too) are read with GDCM.
find_package(GDCM 3 REQUIRED)
# `femesh serve`'s HTTP server: cpp-httplib. Debian 12 ships it as a compiled
# library with a pkg-config file (no CMake package); other installs may have
# httplibConfig.cmake. Either way the target is httplib::httplib, linked only
# by femesh_http (src/femesh/server) and what uses it.
find_package(httplib CONFIG QUIET)
if(NOT TARGET httplib::httplib)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
  add_library(httplib::httplib ALIAS PkgConfig::CPP_HTTPLIB)
endif()

add_subdirectory(src/femesh)
add_subdirectory(apps/femesh)
if(FEMESH_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(FEMESH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FEMESH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FEMESH_FUZZ)
  add_subdirectory(fuzz)
endif()
# The editor page, built into ${CMAKE_BINARY_DIR}/web (its CMake files in web-build/).
add_subdirectory(web ${CMAKE_BINARY_DIR}/web-build)
