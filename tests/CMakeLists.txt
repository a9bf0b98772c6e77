# USER-FLUIDBED test suite: run with ./fluidbed test (ctest underneath).
find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# ---- unit tests of the plain C++ core
file(GLOB FLUIDBED_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
add_executable(fluidbed_unit_tests ${FLUIDBED_UNIT_TESTS})
target_link_libraries(fluidbed_unit_tests PRIVATE fluidbed_core GTest::gtest GTest::gtest_main)
target_compile_options(fluidbed_unit_tests PRIVATE ${FLUIDBED_WARNINGS})
target_compile_definitions(fluidbed_unit_tests PRIVATE FLUIDBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
include(GoogleTest)
# a regression that hangs fails after TIMEOUT seconds instead of blocking the suite (the slowest
# unit test takes a few seconds in Release; sanitizer builds are several times slower)
gtest_discover_tests(fluidbed_unit_tests TEST_PREFIX "unit." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 120 LABELS unit)

# ---- LAMMPS-deck integration tests: each tests/decks/<name>/check.py runs its deck(s) and checks
#      the outputs numerically; NP lists the MPI rank counts to run it with.
set(FLUIDBED_MPIEXEC ${CMAKE_SOURCE_DIR}/tools/build/mpirun.sh)
function(fluidbed_deck_test name)
  cmake_parse_arguments(D "" "TIMEOUT" "NP" ${ARGN})
  if(NOT D_NP)
    set(D_NP 1)
  endif()
  if(NOT D_TIMEOUT)
    set(D_TIMEOUT 600)
  endif()
  foreach(np ${D_NP})
    add_test(NAME deck.${name}.np${np}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/decks/${name}/check.py
                     --lmp $<TARGET_FILE:lmp> --np ${np} --mpirun ${FLUIDBED_MPIEXEC}
                     --workdir ${CMAKE_CURRENT_BINARY_DIR}/decks/${name}.np${np})
    set_tests_properties(deck.${name}.np${np} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/lib;FLUIDBED_TOOL=$<TARGET_FILE:fluidbed-tool>"
      PROCESSORS ${np} TIMEOUT ${D_TIMEOUT} LABELS deck)
  endforeach()
endfunction()

# every tests/decks/<name>/check.py is a test; an optional decks/<name>/np.txt lists its rank counts,
# an optional decks/<name>/timeout.txt its ctest timeout in seconds (default 600; the CI-sized studies)
file(GLOB FLUIDBED_DECK_CHECKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/decks/*/check.py)
foreach(check ${FLUIDBED_DECK_CHECKS})
  get_filename_component(deckdir ${check} DIRECTORY)
  get_filename_component(deckname ${deckdir} NAME)
  set(nps 1)
  if(EXISTS ${deckdir}/np.txt)
    file(STRINGS ${deckdir}/np.txt nps)
    separate_arguments(nps)
  endif()
  set(timeout 600)
  if(EXISTS ${deckdir}/timeout.txt)
    file(STRINGS ${deckdir}/timeout.txt timeout)
  endif()
  fluidbed_deck_test(${deckname} NP ${nps} TIMEOUT ${timeout})
endforeach()

# ---- documentation completeness (one LAMMPS-style page per command, README style table)
add_test(NAME docs.pages COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py)

# ---- command-line tools
# every tests/tools/check_<name>.py is a test, called with the fluidbed-tool path
file(GLOB FLUIDBED_TOOL_CHECKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_*.py)
foreach(check ${FLUIDBED_TOOL_CHECKS})
  get_filename_component(tname ${check} NAME_WE)
  string(REPLACE "check_" "" tname ${tname})
  add_test(NAME tools.${tname} COMMAND ${Python3_EXECUTABLE} ${check} $<TARGET_FILE:fluidbed-tool>)
  set_tests_properties(tools.${tname} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/lib;FLUIDBED_SOURCE_DIR=${CMAKE_SOURCE_DIR}" LABELS tools)
endforeach()

# ---- the build itself: a missing LAMMPS source is reported clearly, not as a wall of CMake output
add_test(NAME build.missing-lammps-source
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/missing-lammps
                 -DFLUIDBED_LAMMPS_DIR=${CMAKE_CURRENT_BINARY_DIR}/no-such-dir)
set_tests_properties(build.missing-lammps-source PROPERTIES
  WILL_FAIL FALSE PASS_REGULAR_EXPRESSION "LAMMPS source not found in .*no-such-dir.*Run tools/build/bootstrap.sh")

# ---- the build itself: -Wall -Wextra (and -Werror with FLUIDBED_WERROR) reach every package file,
#      the LAMMPS adapters of the lammps target included (checked in compile_commands.json)
add_test(NAME build.warning-flags
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/build/check_warning_flags.py
                 ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${FLUIDBED_WERROR})
set_tests_properties(build.warning-flags PROPERTIES LABELS build)

# ---- LAMMPS' YAML force-style harness (pair and fix styles)
add_subdirectory(force-styles)

# ---- the other two ways to get the package (tests/routes): as a plugin (LAMMPS 2025 build, which has
#      PLUGIN; builds a LAMMPS without the package next to this build tree, <build>-plugin-host, whose
#      objects come from ccache, and the plugin), and copied into a LAMMPS tree (a full LAMMPS compile:
#      with -DFLUIDBED_TEST_LAMMPS_TREE=ON, which CI sets). Both compare in.coupled with the built-in lmp.
option(FLUIDBED_TEST_LAMMPS_TREE "Test the copy-into-a-LAMMPS-tree route (compiles LAMMPS once more)" OFF)
set(_routes_env "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/lib;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
if(FLUIDBED_LAMMPS_YEAR EQUAL 2025)
  add_test(NAME routes.plugin
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/routes/check_plugin.py
                   --lmp $<TARGET_FILE:lmp> --lammps-dir ${FLUIDBED_LAMMPS_DIR} --build-type ${CMAKE_BUILD_TYPE}
                   --host-build ${CMAKE_BINARY_DIR}-plugin-host --plugin-build ${CMAKE_CURRENT_BINARY_DIR}/routes/plugin
                   --werror ${FLUIDBED_WERROR}
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/routes/plugin-run)
  set_tests_properties(routes.plugin PROPERTIES ENVIRONMENT "${_routes_env}" RUN_SERIAL TRUE TIMEOUT 3600
                       LABELS "routes")
endif()
add_test(NAME routes.lammps-tree
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/routes/check_lammps_tree.py
                 --lmp $<TARGET_FILE:lmp> --lammps-dir ${FLUIDBED_LAMMPS_DIR} --build-type ${CMAKE_BUILD_TYPE}
                 --workdir ${CMAKE_CURRENT_BINARY_DIR}/routes/lammps-tree)
set_tests_properties(routes.lammps-tree PROPERTIES ENVIRONMENT "${_routes_env}" RUN_SERIAL TRUE TIMEOUT 7200
                     LABELS "routes;slow")
if(NOT FLUIDBED_TEST_LAMMPS_TREE)
  set_tests_properties(routes.lammps-tree PROPERTIES DISABLED TRUE)
endif()
