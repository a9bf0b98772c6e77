# fluidbed_core: the plain C++17 physics core of USER-FLUIDBED (no LAMMPS headers).
# Linked into LAMMPS (the style classes are thin adapters over it), the unit tests and the tools.
file(GLOB_RECURSE FLUIDBED_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fluidbed_core STATIC ${FLUIDBED_CORE_SOURCES})
target_include_directories(fluidbed_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(fluidbed_core PUBLIC cxx_std_17)
set_target_properties(fluidbed_core PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
target_compile_options(fluidbed_core PRIVATE ${FLUIDBED_WARNINGS})
target_link_libraries(fluidbed_core PUBLIC Eigen3::Eigen)
