# LAMMPS' YAML force-style test harness (unittest/force-styles of the LAMMPS source), compiled
# against Debian's GoogleTest and libyaml instead of LAMMPS' downloaded copies.
#
#   fluidbed_force_style_test(<yaml> [LABEL l])  registers  force-style.<name>  for a YAML file
#   (pair styles: test_pair_style; fix-timestep-*.yaml: test_fix_timestep_granular, below)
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

# test_fix_timestep_granular: LAMMPS' fix harness for granular systems. test_fix_timestep sets up the
# molecular force field of in.fourmol (pair lj/cut on five types, bond and angle harmonic) after
# the input file and skips every test without the MOLECULE package, which this build does not
# have (and a granular system could not take that force field). The copy below is LAMMPS' source
# with exactly those two things left out, found by their text (the same in 2021 and 2025); the
# YAML's input file and post_commands define the system, and every check stays: the run, the
# restart, the respa passes and the fix's global vector against the YAML reference.
file(READ ${LMP_FS}/test_fix_timestep.cpp _fts)
set(_fts_skip "if (!LAMMPS::is_installed_pkg(\"MOLECULE\")) GTEST_SKIP();")
set(_fts_first "command(\"pair_style lj/cut 8.0\");")
set(_fts_last "command(\"group solvent molecule 3:5\");")
string(FIND "${_fts}" "${_fts_skip}" _at_skip)
string(FIND "${_fts}" "${_fts_first}" _at_first)
string(FIND "${_fts}" "${_fts_last}" _at_last)
if(_at_skip LESS 0 OR _at_first LESS 0 OR _at_last LESS _at_first)
  message(FATAL_ERROR "tests/force-styles: ${LMP_FS}/test_fix_timestep.cpp no longer has the molecular set-up "
                      "that test_fix_timestep_granular leaves out; adapt tests/force-styles/CMakeLists.txt")
endif()
string(LENGTH "${_fts_last}" _len_last)
math(EXPR _after_last "${_at_last} + ${_len_last}")
string(SUBSTRING "${_fts}" 0 ${_at_first} _fts_head)
string(SUBSTRING "${_fts}" ${_after_last} -1 _fts_tail)
set(_fts "${_fts_head}// (USER-FLUIDBED: the molecular force field of in.fourmol is left out here)${_fts_tail}")
string(REPLACE "${_fts_skip}" "// (USER-FLUIDBED: runs without the MOLECULE package)" _fts "${_fts}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_fix_timestep_granular.cpp.new "${_fts}")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/test_fix_timestep_granular.cpp.new
               ${CMAKE_CURRENT_BINARY_DIR}/test_fix_timestep_granular.cpp COPYONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${LMP_FS}/test_fix_timestep.cpp)
add_executable(test_fix_timestep_granular ${CMAKE_CURRENT_BINARY_DIR}/test_fix_timestep_granular.cpp)
target_link_libraries(test_fix_timestep_granular PRIVATE fluidbed_style_tests)
set_target_properties(test_pair_style test_fix_timestep test_fix_timestep_granular PROPERTIES CXX_STANDARD 17)

function(fluidbed_force_style_test yaml)
  cmake_parse_arguments(F "" "LABEL" "" ${ARGN})
  get_filename_component(_name ${yaml} NAME_WE)
  if(_name MATCHES "^fix-timestep-")
    set(_exe test_fix_timestep_granular)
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
