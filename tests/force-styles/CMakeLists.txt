# LAMMPS' YAML force-style test harness (unittest/force-styles of the LAMMPS source), compiled
# against Debian's GoogleTest and libyaml instead of LAMMPS' downloaded copies.
#
#   fluidbed_force_style_test(<yaml> [LABEL l])  registers  force-style.<name>  for a YAML file
#
# The harness checks a pair style's forces, energies and virial against the YAML reference, with
# newton on and off, after write_restart/read_restart, after write_data/read_data, and over a
# short run. Its input folder merges LAMMPS' test inputs and ours (tests/force-styles/in.*, data.*)
# so that YAML files of either kind work unchanged.
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
find_package(MPI REQUIRED COMPONENTS CXX)

set(LMP_FS ${FLUIDBED_LAMMPS_DIR}/unittest/force-styles)
set(FS_INPUTS ${CMAKE_CURRENT_BINARY_DIR}/inputs)
file(MAKE_DIRECTORY ${FS_INPUTS})
file(GLOB _lmp_inputs ${LMP_FS}/tests/in.* ${LMP_FS}/tests/data.* ${LMP_FS}/tests/dump.*)
file(GLOB _our_inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/in.* ${CMAKE_CURRENT_SOURCE_DIR}/data.*)
foreach(_f ${_lmp_inputs} ${_our_inputs})
  get_filename_component(_n ${_f} NAME)
  file(CREATE_LINK ${_f} ${FS_INPUTS}/${_n} SYMBOLIC)
endforeach()

add_library(fluidbed_style_tests STATIC
  ${LMP_FS}/yaml_writer.cpp ${LMP_FS}/error_stats.cpp ${LMP_FS}/test_config_reader.cpp ${LMP_FS}/test_main.cpp)
target_compile_definitions(fluidbed_style_tests PRIVATE -DTEST_INPUT_FOLDER=${FS_INPUTS})
target_include_directories(fluidbed_style_tests PUBLIC ${LMP_FS})
target_link_libraries(fluidbed_style_tests PUBLIC GTest::gtest GTest::gmock PkgConfig::YAML MPI::MPI_CXX lammps)
set_target_properties(fluidbed_style_tests PROPERTIES CXX_STANDARD 17)

add_executable(test_pair_style ${LMP_FS}/test_pair_style.cpp)
target_link_libraries(test_pair_style PRIVATE fluidbed_style_tests)
add_executable(test_fix_timestep ${LMP_FS}/test_fix_timestep.cpp)
target_link_libraries(test_fix_timestep PRIVATE fluidbed_style_tests)
set_target_properties(test_pair_style test_fix_timestep PROPERTIES CXX_STANDARD 17)

function(fluidbed_force_style_test yaml)
  cmake_parse_arguments(F "" "LABEL" "" ${ARGN})
  get_filename_component(_name ${yaml} NAME_WE)
  if(_name MATCHES "^fix-timestep-")
    set(_exe test_fix_timestep)
  else()
    set(_exe test_pair_style)
  endif()
  add_test(NAME force-style.${_name} COMMAND ${_exe} ${yaml} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(force-style.${_name} PROPERTIES
    ENVIRONMENT "LAMMPS_POTENTIALS=${FLUIDBED_LAMMPS_DIR}/potentials;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    SKIP_RETURN_CODE 77 LABELS "force-style;${F_LABEL}" TIMEOUT 300)
endfunction()

# Harness self-check on styles of the LAMMPS core with LAMMPS' own references (generated upstream,
# independent of this build): proves that the harness, our compiler flags and the package's
# additions to LAMMPS leave LAMMPS' forces, restarts and data files intact.
foreach(_y atomic-pair-born)
  fluidbed_force_style_test(${LMP_FS}/tests/${_y}.yaml LABEL harness)
endforeach()

# The package's own YAML files: tests/force-styles/*.yaml
file(GLOB _our_yaml CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
foreach(_y ${_our_yaml})
  fluidbed_force_style_test(${_y} LABEL fluidbed)
endforeach()
