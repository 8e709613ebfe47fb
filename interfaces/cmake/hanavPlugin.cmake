# hanav_add_plugin(<target> SOURCES <files>... [LIBRARIES <libs>...])
#
# Builds a hanav plugin library: a MODULE library linked against hanav::interfaces, with hidden
# visibility and a version script (only the two hanav aliases are exported, not even libstdc++
# template instances), C++20 (the ABI check compares the standard), BOOST_DLL_USE_STD_FS, and
# -z defs so a missing symbol fails at link time rather than at load time.
set(_HANAV_PLUGIN_VERSION_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/hanav_plugin.map")

function(hanav_add_plugin target)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "hanav_add_plugin(${target}): SOURCES is required")
  endif()
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE hanav::interfaces ${ARG_LIBRARIES})
  target_compile_definitions(${target} PRIVATE BOOST_DLL_USE_STD_FS)
  set_target_properties(${target} PROPERTIES
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    PREFIX "lib"
    CXX_STANDARD 20
    CXX_STANDARD_REQUIRED ON
    CXX_EXTENSIONS OFF
    LINK_DEPENDS "${_HANAV_PLUGIN_VERSION_SCRIPT}")
  target_link_options(${target} PRIVATE "LINKER:-z,defs" "LINKER:--version-script=${_HANAV_PLUGIN_VERSION_SCRIPT}")
endfunction()
