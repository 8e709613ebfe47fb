# hanav::dds — the DDS message types (ros_msgs.idl: ROS 2 mirrors, hanav_msgs.idl: hanav's own),
# compiled by Cyclone's idlc into C, and the small C++ layer over Cyclone's C API
# (include/hanav/dds/: RAII entities, QoS, typed readers and writers, the loopback configuration).
# For the DDS plugins (sinks/dds_publisher, sources/dds_*, drivers/pepper) and tools/fake_pepper;
# nothing else links Cyclone.
find_package(CycloneDDS 0.10 REQUIRED)

idlc_generate(TARGET hanav_dds_idl FILES ros_msgs.idl hanav_msgs.idl
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} DEFAULT_EXTENSIBILITY final)

add_library(hanav_dds STATIC dds.cpp ros_conversions.cpp)
add_library(hanav::dds ALIAS hanav_dds)
target_link_libraries(hanav_dds PUBLIC hanav::interfaces CycloneDDS::ddsc PRIVATE hanav_dds_idl)
get_target_property(_hanav_idl_dir hanav_dds_idl INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(hanav_dds SYSTEM PUBLIC ${_hanav_idl_dir})
target_include_directories(hanav_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set_target_properties(hanav_dds PROPERTIES C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON)
