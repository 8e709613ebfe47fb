# Header-only helpers of the DDS source plugins (dds_source.hpp).
add_library(hanav_dds_source_common INTERFACE)
target_include_directories(hanav_dds_source_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(hanav_dds_source_common INTERFACE hanav::dds)
