cmake_minimum_required(VERSION 3.22)
project(hanav VERSION 0.1.0 DESCRIPTION "Human-aware robot navigation framework" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(HANAV_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(HANAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HANAV_BUILD_TESTS "Build the test suite" ON)

include(GNUInstallDirs)
set(HANAV_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/hanav/plugins")
set(HANAV_BUILD_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins")

# Our code is C++; the only C is idlc's generated message code (interfaces/idl), built with its defaults.
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra> $<$<COMPILE_LANGUAGE:CXX>:-Wpedantic>
                    $<$<COMPILE_LANGUAGE:CXX>:-Wshadow> $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor>)
if(HANAV_WERROR)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Werror>)
endif()
if(HANAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_definitions(BOOST_DLL_USE_STD_FS)

find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

if(HANAV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

add_subdirectory(interfaces)
include(interfaces/cmake/hanavPlugin.cmake)
include(cmake/hanav_internal.cmake)
add_subdirectory(framework)
add_subdirectory(plugins)

if(HANAV_BUILD_TESTS)
  add_subdirectory(tests)
endif()
