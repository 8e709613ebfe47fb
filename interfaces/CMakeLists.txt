# hanav::interfaces — the header-only SDK: every plugin interface, value types, ABI, SDK helpers.
add_library(hanav_interfaces INTERFACE)
add_library(hanav::interfaces ALIAS hanav_interfaces)
set_target_properties(hanav_interfaces PROPERTIES EXPORT_NAME interfaces)
target_include_directories(hanav_interfaces INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(hanav_interfaces INTERFACE cxx_std_20)
target_compile_definitions(hanav_interfaces INTERFACE BOOST_DLL_USE_STD_FS)
target_link_libraries(hanav_interfaces INTERFACE Boost::headers ${CMAKE_DL_LIBS})

install(DIRECTORY include/hanav DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hanav_interfaces EXPORT hanavTargets)
install(EXPORT hanavTargets NAMESPACE hanav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hanav)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/hanavConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/hanavConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hanav)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hanavConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)  # 0.x: minors may break
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hanavConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/hanavConfigVersion.cmake
  cmake/hanavPlugin.cmake cmake/hanav_plugin.map DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hanav)

# The DDS types and C++ helpers (hanav::dds), for the DDS plugins and tools only.
add_subdirectory(idl)
