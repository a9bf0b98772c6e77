# USER-FLUIDBED in a LAMMPS source tree (LAMMPS' CMake build, -D PKG_USER-FLUIDBED=on).
# Installed into <lammps>/cmake/Modules/Packages/ by tools/lammps-tree/install-into-lammps.sh, which
# also copies src/USER-FLUIDBED and lists the package in <lammps>/cmake/CMakeLists.txt. LAMMPS itself
# compiles the style files (src/USER-FLUIDBED/*.cpp); this module adds the package's plain C++
# physics core (src/USER-FLUIDBED/core, no LAMMPS headers) and its one dependency, Eigen3.
find_package(Eigen3 3.3 NO_MODULE)
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR "USER-FLUIDBED needs Eigen3 >= 3.3 (Debian/Ubuntu: libeigen3-dev); "
                      "help CMake find it with -D Eigen3_DIR=<dir with Eigen3Config.cmake>")
endif()
if(CMAKE_CXX_STANDARD LESS 17)
  message(FATAL_ERROR "USER-FLUIDBED needs C++17 (CMAKE_CXX_STANDARD is ${CMAKE_CXX_STANDARD})")
endif()
if(CMAKE_VERSION VERSION_LESS 3.24)
  message(FATAL_ERROR "USER-FLUIDBED needs CMake >= 3.24 (whole-archive link of the drag-law registry)")
endif()
# The drag laws (core/drag) register themselves with one static object each in their own file and are
# referenced by nothing else: as members of a static liblammps they would be dropped by the linker
# ("unknown drag law"). They are their own static library, linked whole, as in the package's own build.
file(GLOB USER-FLUIDBED_DRAG_SOURCES CONFIGURE_DEPENDS ${LAMMPS_SOURCE_DIR}/USER-FLUIDBED/core/drag/*.cpp)
file(GLOB_RECURSE USER-FLUIDBED_CORE_SOURCES CONFIGURE_DEPENDS ${LAMMPS_SOURCE_DIR}/USER-FLUIDBED/core/*.cpp)
list(REMOVE_ITEM USER-FLUIDBED_CORE_SOURCES ${USER-FLUIDBED_DRAG_SOURCES})
add_library(fluidbed_drag STATIC ${USER-FLUIDBED_DRAG_SOURCES})
target_include_directories(fluidbed_drag PRIVATE ${LAMMPS_SOURCE_DIR}/USER-FLUIDBED/core)
set_target_properties(fluidbed_drag PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON
                                               OUTPUT_NAME lammps_fluidbed_drag${LAMMPS_MACHINE})
target_sources(lammps PRIVATE ${USER-FLUIDBED_CORE_SOURCES})
target_include_directories(lammps PRIVATE ${LAMMPS_SOURCE_DIR}/USER-FLUIDBED/core)
target_link_libraries(lammps PRIVATE Eigen3::Eigen "$<LINK_LIBRARY:WHOLE_ARCHIVE,fluidbed_drag>")
# Optional: hypre (Debian libhypre-dev) for fix fluidbed/cfd "solver ... precond pfmg|smg" (the
# backend src/USER-FLUIDBED/fluidbed_pressure_hypre.cpp; only that file sees hypre's headers).
find_path(FLUIDBED_HYPRE_INCLUDE_DIR HYPRE_struct_ls.h PATH_SUFFIXES hypre)
find_library(FLUIDBED_HYPRE_LIBRARY NAMES HYPRE)
if(FLUIDBED_HYPRE_INCLUDE_DIR AND FLUIDBED_HYPRE_LIBRARY)
  set_property(SOURCE ${LAMMPS_SOURCE_DIR}/USER-FLUIDBED/fluidbed_pressure_hypre.cpp APPEND PROPERTY
               COMPILE_DEFINITIONS FLUIDBED_HAVE_HYPRE=1)
  set_property(SOURCE ${LAMMPS_SOURCE_DIR}/USER-FLUIDBED/fluidbed_pressure_hypre.cpp APPEND PROPERTY
               INCLUDE_DIRECTORIES ${FLUIDBED_HYPRE_INCLUDE_DIR})
  target_link_libraries(lammps PRIVATE ${FLUIDBED_HYPRE_LIBRARY})
  message(STATUS "USER-FLUIDBED: hypre ${FLUIDBED_HYPRE_LIBRARY} (pressure solve: precond pfmg, smg)")
endif()
