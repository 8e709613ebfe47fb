# tools/fake_pepper: a stand-in for naoqi_driver2 + Pepper's base on DDS, so that `hanav live` with
# the `pepper` driver runs and is tested without a robot (issue #11; docs/live.md).
add_executable(fake_pepper main.cpp)
target_link_libraries(fake_pepper PRIVATE hanav::dds CLI11::CLI11 fmt::fmt)
install(TARGETS fake_pepper RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
