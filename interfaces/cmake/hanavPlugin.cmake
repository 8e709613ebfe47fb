# hanav_add_plugin(<target> SOURCES <files>... [LIBRARIES <libs>...])
#
# Builds a hanav plugin library: a MODULE library linked against hanav::interfaces, with hidden
# visibility (only the two hanav aliases are exported), BOOST_DLL_USE_STD_FS, and -z defs so a
# missing symbol fails at link time rather than at load time.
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
    PREFIX "lib")
  target_link_options(${target} PRIVATE "LINKER:-z,defs")
endfunction()
