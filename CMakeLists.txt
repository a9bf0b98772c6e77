# USER-FLUIDBED: CFD-DEM of liquid- and gas-fluidized beds for LAMMPS.
#
# This top-level project builds LAMMPS (Debian's "4 Feb 2025" source in .cache/lammps-src-2025 by
# default, or "29 Sep 2021 Update 2" in .cache/lammps-src, both fetched by tools/build/bootstrap.sh)
# with GRANULAR, ASPHERE, KSPACE (FFTW3), MPI (+ PLUGIN on 2025) and the package in src/USER-FLUIDBED
# compiled in, plus the plain C++ core library, the unit tests and the command-line tools.
#
#   cmake -S . -B build -G Ninja            (Release by default)
#   cmake -S . -B build -DFLUIDBED_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug
cmake_minimum_required(VERSION 3.16)
project(fluidbed CXX C)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release, Debug, RelWithDebInfo)" FORCE)
endif()

set(FLUIDBED_LAMMPS_DIR "${CMAKE_SOURCE_DIR}/.cache/lammps-src-2025" CACHE PATH
    "LAMMPS source tree (Debian source package: 4 Feb 2025, or 29 Sep 2021 Update 2)")
option(FLUIDBED_SANITIZE "Build everything with AddressSanitizer and UBSan" OFF)
option(FLUIDBED_WERROR "Treat warnings in USER-FLUIDBED files as errors" OFF)
option(FLUIDBED_TESTS "Build the test suite" ON)

if(NOT EXISTS "${FLUIDBED_LAMMPS_DIR}/cmake/CMakeLists.txt")
  message(FATAL_ERROR
    "LAMMPS source not found in ${FLUIDBED_LAMMPS_DIR}.\n"
    "Run tools/build/bootstrap.sh (or ./fluidbed build) to fetch it, or pass -DFLUIDBED_LAMMPS_DIR=<path>.")
endif()

# ---------------------------------------------------------------- LAMMPS version
# Supported: 4 Feb 2025 (default) and 29 Sep 2021; the package's code differences live in
# src/USER-FLUIDBED/fluidbed_lammps_compat.h. FLUIDBED_LAMMPS_VERSION is read from version.h.
file(STRINGS "${FLUIDBED_LAMMPS_DIR}/src/version.h" _lmp_version_line REGEX "LAMMPS_VERSION \"")
string(REGEX REPLACE ".*LAMMPS_VERSION \"([^\"]*)\".*" "\\1" _lmp_version "${_lmp_version_line}")
set(FLUIDBED_LAMMPS_VERSION "${_lmp_version}" CACHE STRING "LAMMPS version of FLUIDBED_LAMMPS_DIR (read from version.h)" FORCE)
if(FLUIDBED_LAMMPS_VERSION MATCHES "2025$")
  set(FLUIDBED_LAMMPS_YEAR 2025)
elseif(FLUIDBED_LAMMPS_VERSION MATCHES "2021$")
  set(FLUIDBED_LAMMPS_YEAR 2021)
else()
  message(FATAL_ERROR "LAMMPS '${FLUIDBED_LAMMPS_VERSION}' in ${FLUIDBED_LAMMPS_DIR}: supported are 4 Feb 2025 and 29 Sep 2021")
endif()
message(STATUS "USER-FLUIDBED: LAMMPS ${FLUIDBED_LAMMPS_VERSION} from ${FLUIDBED_LAMMPS_DIR}")
# OFF: LAMMPS without the package's styles (with PLUGIN), the host for tools/plugin's fluidbedplugin.so
# (tests/routes/check_plugin.py builds it next to the main build tree, <build>-plugin-host)
option(FLUIDBED_BUILTIN "Compile the package's styles into lmp" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(FLUIDBED_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(FLUIDBED_WARNINGS -Wall -Wextra)
if(FLUIDBED_WERROR)
  list(APPEND FLUIDBED_WARNINGS -Werror)
endif()

set(FLUIDBED_PKG_DIR "${CMAKE_SOURCE_DIR}/src/USER-FLUIDBED")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)   # build/compile_commands.json: tests/CMakeLists.txt checks the flags

# ---------------------------------------------------------------- core library (no LAMMPS headers)
add_subdirectory(src/USER-FLUIDBED/core)

# ---------------------------------------------------------------- LAMMPS with the package
# Styles of an out-of-tree directory are picked up by LAMMPS' style-header generator if they are
# registered before LAMMPS' own CMakeLists runs (the registry is a set of global properties).
list(APPEND CMAKE_MODULE_PATH "${FLUIDBED_LAMMPS_DIR}/cmake/Modules")
include(StyleHeaderUtils)
if(FLUIDBED_BUILTIN)
  RegisterStyles(${FLUIDBED_PKG_DIR})
endif()

set(PKG_GRANULAR ON CACHE BOOL "" FORCE)
set(PKG_ASPHERE  ON CACHE BOOL "" FORCE)
set(PKG_KSPACE   ON CACHE BOOL "" FORCE)
set(FFT FFTW3 CACHE STRING "" FORCE)
set(BUILD_MPI ON CACHE BOOL "" FORCE)
set(LAMMPS_EXCEPTIONS ON CACHE BOOL "" FORCE)
set(BUILD_SHARED_LIBS OFF CACHE BOOL "" FORCE)
set(ENABLE_TESTING OFF CACHE BOOL "" FORCE)   # LAMMPS' own test tree downloads googletest
set(BUILD_OMP OFF CACHE BOOL "" FORCE)
set(LAMMPS_MACHINE "" CACHE STRING "" FORCE)
if(FLUIDBED_LAMMPS_YEAR EQUAL 2025)
  # plugin loading (tools/plugin); 2021 stays without it so that its objects keep their ccache hits
  set(PKG_PLUGIN ON CACHE BOOL "" FORCE)
endif()
add_subdirectory(${FLUIDBED_LAMMPS_DIR}/cmake ${CMAKE_BINARY_DIR}/lammps EXCLUDE_FROM_ALL)

file(GLOB FLUIDBED_STYLE_SOURCES CONFIGURE_DEPENDS ${FLUIDBED_PKG_DIR}/*.cpp)
file(GLOB FLUIDBED_STYLE_HEADERS CONFIGURE_DEPENDS ${FLUIDBED_PKG_DIR}/*.h)
if(FLUIDBED_BUILTIN)
  target_sources(lammps PRIVATE ${FLUIDBED_STYLE_SOURCES})
endif()
# (also without the styles: identical compile lines keep the LAMMPS objects' ccache hits)
target_include_directories(lammps PRIVATE ${FLUIDBED_PKG_DIR})
target_link_libraries(lammps PUBLIC fluidbed_core)
set_target_properties(lammps PROPERTIES CXX_STANDARD 17)
set_target_properties(lmp PROPERTIES CXX_STANDARD 17 RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# the project's main program instead of LAMMPS' src/main.cpp: flushes the screen, log and stdout before
# the MPI_Abort of an error->one(), so that its message is not lost when stdout is redirected or piped
set_property(TARGET lmp PROPERTY SOURCES ${CMAKE_SOURCE_DIR}/src/lmp_main/fluidbed_lmp_main.cpp)
# source properties are directory-scoped: TARGET_DIRECTORY (CMake >= 3.18) puts them where the
# lammps target is defined (the LAMMPS subdirectory), else they would never reach the adapters
set_source_files_properties(${FLUIDBED_STYLE_SOURCES} TARGET_DIRECTORY lammps
                            PROPERTIES COMPILE_OPTIONS "${FLUIDBED_WARNINGS}")
# hypre for the pressure solve (cmake/FluidbedHypre.cmake): only the backend's source sees it
include(${CMAKE_SOURCE_DIR}/cmake/FluidbedHypre.cmake)
if(FLUIDBED_BUILTIN)
  fluidbed_use_hypre(lammps ${FLUIDBED_PKG_DIR}/fluidbed_pressure_hypre.cpp)
endif()
# build lmp as part of "all" (the LAMMPS subdirectory itself is EXCLUDE_FROM_ALL: no install rules)
add_custom_target(fluidbed_lmp ALL DEPENDS lmp)

# "Installed packages:" in lmp -h comes from a generated header that only knows LAMMPS' own
# packages; add ours to it (rewritten on every configure, copied only if it changed).
set(_pkgs_h "${CMAKE_BINARY_DIR}/lammps/styles/lmpinstalledpkgs.h")
file(READ "${_pkgs_h}" _pkgs)
if(FLUIDBED_BUILTIN AND NOT _pkgs MATCHES "USER-FLUIDBED")
  string(REPLACE "  NULL\n" "  \"USER-FLUIDBED\",\n  NULL\n" _pkgs "${_pkgs}")
  file(WRITE "${_pkgs_h}.fluidbed" "${_pkgs}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${_pkgs_h}.fluidbed" "${_pkgs_h}")
endif()

# ---------------------------------------------------------------- tools and tests
add_subdirectory(tools)
if(FLUIDBED_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
