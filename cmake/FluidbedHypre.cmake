# hypre (Debian libhypre-dev) for the pressure-solve backend of fix fluidbed/cfd
# (src/USER-FLUIDBED/fluidbed_pressure_hypre.cpp, keyword "solver ... precond pfmg|smg").
#
#   FLUIDBED_HYPRE = AUTO (default: use hypre if found) | ON (required) | OFF
#
# fluidbed_use_hypre(<target> <source file>) compiles the backend with hypre
# and links the library. Only that one source file gets the define and the include path, so the compile
# lines of every other object (LAMMPS' own: their ccache hits) stay the same with or without hypre.
set(FLUIDBED_HYPRE AUTO CACHE STRING "hypre pressure-solver backend: AUTO, ON or OFF")
set_property(CACHE FLUIDBED_HYPRE PROPERTY STRINGS AUTO ON OFF)
set(FLUIDBED_HAVE_HYPRE OFF)
if(NOT FLUIDBED_HYPRE STREQUAL "OFF")
  find_path(HYPRE_INCLUDE_DIR HYPRE_struct_ls.h PATH_SUFFIXES hypre)
  find_library(HYPRE_LIBRARY NAMES HYPRE)
  if(HYPRE_INCLUDE_DIR AND HYPRE_LIBRARY)
    set(FLUIDBED_HAVE_HYPRE ON)
    message(STATUS "USER-FLUIDBED: hypre ${HYPRE_LIBRARY} (pressure solve: precond pfmg, smg)")
  elseif(FLUIDBED_HYPRE STREQUAL "ON")
    message(FATAL_ERROR "FLUIDBED_HYPRE=ON but hypre was not found (install Debian's libhypre-dev)")
  else()
    message(STATUS "USER-FLUIDBED: hypre not found, the pressure solve has only the built-in CG")
  endif()
endif()

function(fluidbed_use_hypre target source)
  if(FLUIDBED_HAVE_HYPRE)
    set_property(SOURCE ${source} TARGET_DIRECTORY ${target} APPEND PROPERTY COMPILE_DEFINITIONS FLUIDBED_HAVE_HYPRE=1)
    set_property(SOURCE ${source} TARGET_DIRECTORY ${target} APPEND PROPERTY INCLUDE_DIRECTORIES ${HYPRE_INCLUDE_DIR})
    target_link_libraries(${target} PRIVATE ${HYPRE_LIBRARY})
  endif()
endfunction()
