cmake_minimum_required(VERSION 3.25)
project(Vedute VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VEDUTE_WERROR "Treat warnings as errors (on in CI)" OFF)
option(VEDUTE_BUILD_TESTS "Build the test suite" ON)
option(VEDUTE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Vulkan 1.3 REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(pugixml REQUIRED)
find_package(OpenImageIO REQUIRED)
# Debian 12's OpenImageIO config lists /usr/include/opencv4 (OpenCV is an
# optional plugin there); drop include folders that don't exist so CMake
# doesn't refuse the imported target.
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(_oiio_inc)
  set(_oiio_kept)
  foreach(_d ${_oiio_inc})
    if(EXISTS "${_d}")
      list(APPEND _oiio_kept "${_d}")
    endif()
  endforeach()
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_kept}")
endif()
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

add_library(vedute_warnings INTERFACE)
target_compile_options(vedute_warnings INTERFACE -Wall -Wextra -Wshadow=local -Wno-missing-field-initializers)
if(VEDUTE_WERROR)
  target_compile_options(vedute_warnings INTERFACE -Werror)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports -Wrestrict false positives inside libstdc++'s std::string
  # concatenation at -O2/-O3 (GCC bug 105329), not in our code.
  target_compile_options(vedute_warnings INTERFACE -Wno-restrict)
endif()
if(VEDUTE_SANITIZE)
  # Every UBSan finding aborts the test that hit it (by default UBSan
  # reports and goes on, and a test would still pass).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  # GCC's flow analysis under ASan reports uninitialized reads inside
  # libstdc++'s <regex> that are not there (-Wmaybe-uninitialized false
  # positives); the normal build keeps the warning.
  target_compile_options(vedute_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

include(cmake/Shaders.cmake)

add_subdirectory(engine)
if(VEDUTE_SANITIZE)
  # The dlclose override (engine/vk/loaded_modules.cpp), only in that file.
  set_source_files_properties(engine/vk/loaded_modules.cpp DIRECTORY engine
    PROPERTIES COMPILE_DEFINITIONS VEDUTE_SANITIZE_BUILD=1)
endif()
add_subdirectory(apps)

if(VEDUTE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
