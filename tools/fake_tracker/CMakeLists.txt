# tools/fake_tracker: publishes walking people on rt/tracked_humans (hanav_msgs/TrackedHumans), a
# stand-in for a motion-capture bridge, so `hanav live` is run and measured without one (docs/live.md).
add_executable(fake_tracker main.cpp)
target_link_libraries(fake_tracker PRIVATE hanav::dds CLI11::CLI11 fmt::fmt)
install(TARGETS fake_tracker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
