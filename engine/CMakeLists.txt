# The engine: one static library, one folder per layer.
find_package(PNG REQUIRED)  # PNG in-process (engine/image/png_file.cpp)
file(GLOB_RECURSE VEDUTE_ENGINE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The benchmark baselines are a library of their own, above the engine.
list(FILTER VEDUTE_ENGINE_SOURCES EXCLUDE REGEX "/baselines/")
# The OpenImageIO module is loaded at run time, never linked (below).
list(FILTER VEDUTE_ENGINE_SOURCES EXCLUDE REGEX "/image/oiio_module\\.cpp$")
# The viewer's UI (Dear ImGui) is a library of its own, above the engine.
list(FILTER VEDUTE_ENGINE_SOURCES EXCLUDE REGEX "/engine/ui/[^/]*\\.cpp$")

vedute_embed_shaders(vedute_shaders ${PROJECT_SOURCE_DIR}/shaders)

add_library(vedute_engine STATIC ${VEDUTE_ENGINE_SOURCES})
target_include_directories(vedute_engine PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/shaders)  # shared C++/GLSL struct header
target_compile_definitions(vedute_engine PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
target_link_libraries(vedute_engine
  PUBLIC Vulkan::Vulkan glm::glm
  PRIVATE vedute_shaders nlohmann_json::nlohmann_json PNG::PNG TinyGLTF::TinyGLTF pugixml::pugixml ${CMAKE_DL_LIBS}
          vedute_warnings)

# Image formats other than PNG: OpenImageIO (and the ~250 libraries it pulls
# in: OpenVDB, GDAL, FFmpeg, OpenCV, ...) in a module of its own, which
# image/oiio_loader.cpp dlopens on the first such file. The executables do
# not link it, so a PNG-only run never maps it. The loader looks beside the
# executable, then in ../lib/vedute (installed), then at the build path; the
# build puts it beside the apps (build/apps), so they find it the first way
# and the test binaries the last.
add_library(vedute_image_oiio MODULE image/oiio_module.cpp)
target_include_directories(vedute_image_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vedute_image_oiio PRIVATE OpenImageIO::OpenImageIO vedute_warnings)
set_target_properties(vedute_image_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/apps)
add_dependencies(vedute_engine vedute_image_oiio)
set_source_files_properties(image/oiio_loader.cpp PROPERTIES
  COMPILE_DEFINITIONS "VEDUTE_IMAGE_OIIO_BUILD_PATH=\"$<TARGET_FILE:vedute_image_oiio>\"")
install(TARGETS vedute_image_oiio LIBRARY DESTINATION lib/vedute)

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

# The viewer's UI (engine/ui/): Dear ImGui from Debian's libimgui-dev (a
# static libimgui.a; its Vulkan backend needs a VkRenderPass and push
# constants, so ui/ui_pass.cpp draws ImGui's geometry itself), the style
# panel, the stats overlay. No windowing library: the viewer feeds input.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB VEDUTE_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp)
add_library(vedute_ui STATIC ${VEDUTE_UI_SOURCES})
target_link_libraries(vedute_ui PUBLIC vedute_engine PkgConfig::IMGUI PRIVATE vedute_warnings)
