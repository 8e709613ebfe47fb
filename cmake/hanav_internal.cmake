# hanav_plugin(<name> SOURCES <impl>... ENTRY <registration source> [LIBRARIES <libs>...]
#              [TESTS <test sources>...])
#
# In-tree plugins: the implementation builds once as a static library `hanav_<name>_impl` (linked
# into unit tests), and as the MODULE library `libhanav_<name>.so` in <build>/plugins (loaded by the
# host). Tests become `<name>_test` in ctest, label `unit`.
function(hanav_plugin name)
  cmake_parse_arguments(ARG "" "ENTRY" "SOURCES;LIBRARIES;TESTS" ${ARGN})
  set(impl hanav_${name}_impl)
  add_library(${impl} STATIC ${ARG_SOURCES})
  target_link_libraries(${impl} PUBLIC hanav::interfaces ${ARG_LIBRARIES})
  target_include_directories(${impl} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${impl} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

  hanav_add_plugin(hanav_${name} SOURCES ${ARG_ENTRY} LIBRARIES ${impl})
  set_target_properties(hanav_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${HANAV_BUILD_PLUGIN_DIR})
  install(TARGETS hanav_${name} LIBRARY DESTINATION ${HANAV_PLUGIN_INSTALL_DIR})

  if(HANAV_BUILD_TESTS AND ARG_TESTS)
    add_executable(${name}_test ${ARG_TESTS})
    target_link_libraries(${name}_test PRIVATE ${impl} hanav_plugin_testing GTest::gtest_main)
    target_compile_definitions(${name}_test PRIVATE HANAV_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test")
    add_test(NAME ${name}_test COMMAND ${name}_test)
    set_tests_properties(${name}_test PROPERTIES LABELS unit)
  endif()
endfunction()
