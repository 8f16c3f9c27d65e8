# The engine: one static library, one folder per layer.
file(GLOB_RECURSE VEDUTE_ENGINE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The benchmark baselines are a library of their own, above the engine.
list(FILTER VEDUTE_ENGINE_SOURCES EXCLUDE REGEX "/baselines/")

vedute_embed_shaders(vedute_shaders ${PROJECT_SOURCE_DIR}/shaders)

add_library(vedute_engine STATIC ${VEDUTE_ENGINE_SOURCES})
target_include_directories(vedute_engine PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/shaders)  # shared C++/GLSL struct header
target_compile_definitions(vedute_engine PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
target_link_libraries(vedute_engine
  PUBLIC Vulkan::Vulkan glm::glm
  PRIVATE vedute_shaders nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO TinyGLTF::TinyGLTF pugixml::pugixml vedute_warnings)

# Built-in styles: every styles/*.json embedded (cmake/BuiltinStyles.cmake).
include(${PROJECT_SOURCE_DIR}/cmake/BuiltinStyles.cmake)
set(builtin_styles ${CMAKE_CURRENT_BINARY_DIR}/builtin_styles.cpp)
vedute_builtin_styles(${PROJECT_SOURCE_DIR}/styles ${builtin_styles})
target_sources(vedute_engine PRIVATE ${builtin_styles})

# Benchmark baselines (engine/baselines/): other ways to do a step of the
# frame, swapped in by name; the engine's passes do not depend on them.
file(GLOB VEDUTE_BASELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/baselines/*.cpp)
add_library(vedute_baselines STATIC ${VEDUTE_BASELINE_SOURCES})
target_link_libraries(vedute_baselines PUBLIC vedute_engine PRIVATE vedute_warnings)
