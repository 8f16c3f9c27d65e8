# libFuzzer targets for the model loaders (glTF, CityJSON, OSM) and the style
# and camera path readers.
#
# A standalone project, not part of the main build: it needs clang (libFuzzer)
# and compiles only the engine sources the readers use, so neither Vulkan
# libraries nor OpenImageIO are linked. Run through scripts/fuzz.sh:
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.25)
project(VeduteFuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# No CMAKE_BUILD_TYPE: the flags below (-g -O1) are the whole story.

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

get_filename_component(VEDUTE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(ENGINE "${VEDUTE_ROOT}/engine")

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(pugixml REQUIRED)

# Every sanitizer finding aborts (UBSan would otherwise report and go on,
# which libFuzzer does not count as a crash).
set(VEDUTE_FUZZ_COMMON -g -O1 -fno-omit-frame-pointer -fno-sanitize-recover=all)

# Only what loadGltf / loadCityJson / loadOsm reach: the model layer (less
# the glTF writer) and the city sources it uses.
file(GLOB VEDUTE_FUZZ_MODEL_SOURCES CONFIGURE_DEPENDS ${ENGINE}/models/*.cpp)
list(REMOVE_ITEM VEDUTE_FUZZ_MODEL_SOURCES ${ENGINE}/models/gltf_export.cpp)
add_library(vedute_fuzz_loaders STATIC
  ${VEDUTE_FUZZ_MODEL_SOURCES}
  ${ENGINE}/city/feature_edges.cpp
  ${ENGINE}/city/polygon_triangulate.cpp
  ${ENGINE}/city/earcut.cpp
  ${ENGINE}/core/json_checks.cpp
  ${ENGINE}/core/xml_checks.cpp
  ${ENGINE}/city/extrude.cpp
  ${ENGINE}/city/mesher.cpp
  ${ENGINE}/city/tree_mesh.cpp
  ${ENGINE}/city/geometry.cpp
  ${ENGINE}/city/city.cpp)
target_include_directories(vedute_fuzz_loaders PUBLIC ${ENGINE})
# The same definitions as vedute_engine, so glm behaves as in the real build.
target_compile_definitions(vedute_fuzz_loaders PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
target_compile_options(vedute_fuzz_loaders PUBLIC ${VEDUTE_FUZZ_COMMON}
  PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_link_libraries(vedute_fuzz_loaders
  PUBLIC glm::glm
  PRIVATE nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF pugixml::pugixml)

# The harness shared by the targets (temp file, catching vedute::Error).
add_library(vedute_fuzz_common STATIC fuzz_common.cpp)
target_compile_options(vedute_fuzz_common PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_link_libraries(vedute_fuzz_common PUBLIC vedute_fuzz_loaders)

# Only what loadStyle / loadCameraPath reach: the style and camera path
# files, what they fill in (styles, cameras, paths), the procedural stroke
# names (stroke_textures.cpp; user stroke images are read by
# stroke_image_file.cpp, not here) and the built-in styles.
include(${VEDUTE_ROOT}/cmake/BuiltinStyles.cmake)
set(VEDUTE_FUZZ_BUILTIN_STYLES ${CMAKE_CURRENT_BINARY_DIR}/builtin_styles.cpp)
vedute_builtin_styles(${VEDUTE_ROOT}/styles ${VEDUTE_FUZZ_BUILTIN_STYLES})
add_library(vedute_fuzz_render_files STATIC
  ${ENGINE}/render/style_file.cpp
  ${ENGINE}/render/edge_style_file.cpp
  ${ENGINE}/render/shadow_map_style_file.cpp
  ${ENGINE}/render/shadow_style_file.cpp
  ${ENGINE}/render/style.cpp
  ${ENGINE}/render/light_style_file.cpp
  ${ENGINE}/render/sun_position.cpp
  ${ENGINE}/render/window_style_file.cpp
  ${ENGINE}/render/height_scale_file.cpp
  ${ENGINE}/render/height_scale.cpp
  ${ENGINE}/render/stroke_textures.cpp
  ${ENGINE}/render/camera.cpp
  ${ENGINE}/render/camera_path.cpp
  ${ENGINE}/render/camera_path_file.cpp
  ${ENGINE}/render/geometry_lod_file.cpp
  ${ENGINE}/core/file_read.cpp
  ${VEDUTE_FUZZ_BUILTIN_STYLES})
target_include_directories(vedute_fuzz_render_files PUBLIC ${VEDUTE_ROOT}/shaders)  # shared_types.h
target_compile_options(vedute_fuzz_render_files PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_link_libraries(vedute_fuzz_render_files PUBLIC vedute_fuzz_loaders nlohmann_json::nlohmann_json)

foreach(name gltf cityjson osm style camera_path)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${name} PRIVATE vedute_fuzz_common)
endforeach()
target_link_libraries(fuzz_style PRIVATE vedute_fuzz_render_files)
target_link_libraries(fuzz_camera_path PRIVATE vedute_fuzz_render_files)

# 3D Tiles tileset.json (models/tileset_*.cpp, in the model sources above).
add_executable(fuzz_tileset fuzz_tileset.cpp)
target_compile_options(fuzz_tileset PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_tileset PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_tileset PRIVATE vedute_fuzz_common)
# b3dm and i3dm (3D Tiles 1.0 content): the model loaders' sources above include them.
foreach(name b3dm i3dm)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${name} PRIVATE vedute_fuzz_common)
endforeach()
