# A hanav term plugin in its own repository: copy this folder, rename the project, the library and
# the class, and build against an installed hanav SDK:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=~/.local     # where hanav was installed
#   cmake --build build -j2
#   hanav --plugin-path build plugins
cmake_minimum_required(VERSION 3.22)
project(my_hanav_terms CXX)

# hanav refuses a plugin built with another C++ standard than its own (the ABI descriptor records
# __cplusplus): build as C++20, like hanav.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# hanav::interfaces (the header-only SDK, C++20) and hanav_add_plugin().
find_package(hanav 0.1 REQUIRED)

# libmy_terms.so: a MODULE library with hidden visibility that exports only the two hanav aliases.
# One library may hold several plugins: add their sources here and register them all in one
# HANAV_PLUGIN_LIBRARY function.
hanav_add_plugin(my_terms SOURCES keep_right_term.cpp)
target_compile_options(my_terms PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

# `cmake --install build --prefix <hanav's prefix>` puts the library where that prefix's `hanav`
# looks by default (<prefix>/lib/hanav/plugins); elsewhere, name it with --plugin-path or
# HANAV_PLUGIN_PATH.
install(TARGETS my_terms LIBRARY DESTINATION ${HANAV_PLUGIN_INSTALL_DIR})

# Unit tests, when GoogleTest is installed. The test links the term's source directly (no loader)
# and checks the analytic Jacobian with hanav::sdk::check_jacobian.
option(MY_TERMS_BUILD_TESTS "Build the unit tests (needs GoogleTest)" ON)
if(MY_TERMS_BUILD_TESTS)
  find_package(GTest)
  if(GTest_FOUND)
    enable_testing()
    add_executable(keep_right_term_test test/keep_right_term_test.cpp keep_right_term.cpp)
    target_include_directories(keep_right_term_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(keep_right_term_test PRIVATE hanav::interfaces GTest::gtest_main)
    target_compile_options(keep_right_term_test PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
    add_test(NAME keep_right_term_test COMMAND keep_right_term_test)
  else()
    message(STATUS "GoogleTest not found: the unit tests are not built")
  endif()
endif()
