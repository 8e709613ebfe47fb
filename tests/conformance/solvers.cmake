# Solver conformance suite (solver_conformance_test.cpp). Included from
# tests/conformance/CMakeLists.txt:   include(${CMAKE_CURRENT_SOURCE_DIR}/solvers.cmake)
#
# The test loads every plugin library of the build tree's plugin folder through the real registry
# and runs every solver it finds, so a new solver plugin is covered without an edit here. The
# solver plugins built in this tree (the MODULE libraries of the plugins/solvers/<name> folders)
# are built before the test, and their folder names are passed to it: it fails when one of them
# does not load as a solver of that name.
set(_hanav_solvers_dir ${CMAKE_CURRENT_LIST_DIR})
set(_hanav_solver_targets "")
set(_hanav_solver_names "")
get_property(_hanav_plugin_dirs DIRECTORY ${hanav_SOURCE_DIR}/plugins PROPERTY SUBDIRECTORIES)
foreach(_dir IN LISTS _hanav_plugin_dirs)
  if(NOT _dir MATCHES "/plugins/solvers/")
    continue()
  endif()
  get_property(_targets DIRECTORY ${_dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(_target IN LISTS _targets)
    get_target_property(_type ${_target} TYPE)
    if(_type STREQUAL "MODULE_LIBRARY")
      list(APPEND _hanav_solver_targets ${_target})
      get_filename_component(_name ${_dir} NAME)
      list(APPEND _hanav_solver_names ${_name})
    endif()
  endforeach()
endforeach()
list(JOIN _hanav_solver_names "," _hanav_solver_name_list)

add_executable(solver_conformance_test ${_hanav_solvers_dir}/solver_conformance_test.cpp)
target_include_directories(solver_conformance_test PRIVATE ${_hanav_solvers_dir})
target_link_libraries(solver_conformance_test PRIVATE hanav_framework hanav_plugin_testing GTest::gtest_main)
target_compile_definitions(solver_conformance_test PRIVATE
  HANAV_BUILD_PLUGIN_DIR="${HANAV_BUILD_PLUGIN_DIR}"
  HANAV_EXPECTED_SOLVERS="${_hanav_solver_name_list}")
if(_hanav_solver_targets)
  add_dependencies(solver_conformance_test ${_hanav_solver_targets})
endif()
add_test(NAME solver_conformance_test COMMAND solver_conformance_test)
set_tests_properties(solver_conformance_test PROPERTIES LABELS unit)

# The closed-loop half of the suite (solver_closed_loop_test.cpp): every solver drives a simulated
# robot cycle after cycle with a warm band. Needs the teb_baseline term plugins too.
add_executable(solver_closed_loop_test ${_hanav_solvers_dir}/solver_closed_loop_test.cpp)
target_link_libraries(solver_closed_loop_test PRIVATE hanav_framework GTest::gtest_main)
target_compile_definitions(solver_closed_loop_test PRIVATE HANAV_BUILD_PLUGIN_DIR="${HANAV_BUILD_PLUGIN_DIR}")
add_dependencies(solver_closed_loop_test ${_hanav_solver_targets} ${term_plugins})
add_test(NAME solver_closed_loop_test COMMAND solver_closed_loop_test)
set_tests_properties(solver_closed_loop_test PROPERTIES LABELS unit)

# Joint problems (issue #8): robot + 1 and + 3 human bands with every human and social term; every
# solver must reach lm's minimum.
add_executable(solver_joint_test ${_hanav_solvers_dir}/solver_joint_test.cpp)
target_link_libraries(solver_joint_test PRIVATE hanav_framework GTest::gtest_main)
target_compile_definitions(solver_joint_test PRIVATE HANAV_BUILD_PLUGIN_DIR="${HANAV_BUILD_PLUGIN_DIR}")
add_dependencies(solver_joint_test ${_hanav_solver_targets} ${term_plugins})
add_test(NAME solver_joint_test COMMAND solver_joint_test)
set_tests_properties(solver_joint_test PROPERTIES LABELS unit)
