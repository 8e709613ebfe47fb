# The human Gaussian (human_gaussian.hpp) and the layer that draws it (human_gaussian_layer.cpp),
# shared by the `human_safety` and `human_visibility` layer plugins; compiled once, linked into each:
#   hanav_plugin(<name> ... LIBRARIES hanav_human_layer_common ...)
# <hanav/...> includes only; include as "layers/human_common/<file>.hpp".
add_library(hanav_human_layer_common STATIC human_gaussian_layer.cpp)
target_include_directories(hanav_human_layer_common PUBLIC ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(hanav_human_layer_common PUBLIC hanav::interfaces)
set_target_properties(hanav_human_layer_common PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
