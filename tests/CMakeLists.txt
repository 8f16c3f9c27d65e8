find_package(GTest REQUIRED)
find_package(PNG REQUIRED)  # test images of every PNG kind, written with libpng
include(GoogleTest)

# Real test data (shared/data next to the checkout); tests that need it skip
# with a message when the folder is absent, as in a user's fresh clone.
set(VEDUTE_TEST_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Folder with real test models")

add_library(vedute_test_support STATIC support/test_support.cpp)
target_include_directories(vedute_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(vedute_test_support PUBLIC vedute_baselines vedute_engine GTest::gtest PRIVATE vedute_warnings)
target_compile_definitions(vedute_test_support PUBLIC
  VEDUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VEDUTE_DEFAULT_TEST_DATA="${VEDUTE_TEST_DATA}")

# One test executable per folder: tests/<area>/*.cpp -> vedute_<area>_tests.
foreach(area city image render models apps)
  file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(area_sources)
    add_executable(vedute_${area}_tests ${area_sources})
    target_link_libraries(vedute_${area}_tests PRIVATE vedute_test_support vedute_engine GTest::gtest_main vedute_warnings)
    gtest_discover_tests(vedute_${area}_tests
      PROPERTIES ENVIRONMENT "VEDUTE_TEST_DATA=${VEDUTE_TEST_DATA}"
      DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# The image tests check image I/O against OpenImageIO itself; nothing else
# links it (every other test process starts without its ~250 libraries,
# which under ASan cost about a second a process).
if(TARGET vedute_image_tests)
  target_link_libraries(vedute_image_tests PRIVATE OpenImageIO::OpenImageIO PNG::PNG)
endif()

if(TARGET vedute_apps_tests)
  add_dependencies(vedute_apps_tests vedute-capture vedute-bench)
  target_compile_definitions(vedute_apps_tests PRIVATE VEDUTE_CAPTURE_EXE="$<TARGET_FILE:vedute-capture>"
                                                       VEDUTE_BENCH_EXE="$<TARGET_FILE:vedute-bench>")
  target_link_libraries(vedute_apps_tests PRIVATE vedute_cli nlohmann_json::nlohmann_json)
endif()

# The soak's growth check (apps/bench) is a pure function: unit-tested here.
if(TARGET vedute_apps_tests)
  target_sources(vedute_apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/bench/growth_check.cpp)
endif()

# The viewer: its tests run vedute-view under xvfb-run; its camera-path
# recorder (apps/view) is unit-tested here.
if(TARGET vedute_apps_tests)
  add_dependencies(vedute_apps_tests vedute-view)
  target_compile_definitions(vedute_apps_tests PRIVATE VEDUTE_VIEW_EXE="$<TARGET_FILE:vedute-view>")
  target_sources(vedute_apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/view/path_recorder.cpp
                                           ${PROJECT_SOURCE_DIR}/apps/view/object_info.cpp
                                           ${PROJECT_SOURCE_DIR}/apps/view/glfw_ui_input.cpp
                                           ${PROJECT_SOURCE_DIR}/apps/view/scene_loader.cpp)
endif()

# The minimise test's stand-in for a window manager (Xvfb has none): it sets
# the viewer window's WM_STATE as one does.
find_package(X11)
if(TARGET vedute_apps_tests AND X11_FOUND)
  add_executable(x11_window_state apps/tools/x11_window_state.cpp)
  target_include_directories(x11_window_state PRIVATE ${X11_INCLUDE_DIR})
  target_link_libraries(x11_window_state PRIVATE ${X11_LIBRARIES} vedute_warnings)
  add_dependencies(vedute_apps_tests x11_window_state)
  target_compile_definitions(vedute_apps_tests PRIVATE VEDUTE_X11_WINDOW_STATE_EXE="$<TARGET_FILE:x11_window_state>")
endif()

# The fuzz targets (tests/fuzz/) replayed without libFuzzer over their seeds
# and kept findings, in this build (under the sanitizers in build-asan):
# ctest FuzzReplay.<name>. scripts/fuzz.sh fuzzes them with clang.
set(VEDUTE_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
add_library(vedute_fuzz_replay_common STATIC ${VEDUTE_FUZZ_DIR}/fuzz_common.cpp ${VEDUTE_FUZZ_DIR}/replay_main.cpp)
target_link_libraries(vedute_fuzz_replay_common PUBLIC vedute_engine PRIVATE vedute_warnings)
foreach(name gltf cityjson osm style camera_path)
  add_executable(vedute_fuzz_replay_${name} ${VEDUTE_FUZZ_DIR}/fuzz_${name}.cpp)
  target_link_libraries(vedute_fuzz_replay_${name} PRIVATE vedute_fuzz_replay_common vedute_warnings)
  file(GLOB findings CONFIGURE_DEPENDS ${VEDUTE_FUZZ_DIR}/crashes/${name}-*.bin)
  set(inputs ${VEDUTE_FUZZ_DIR}/seeds/${name} ${findings})
  if(name STREQUAL "style")
    list(APPEND inputs ${PROJECT_SOURCE_DIR}/styles)
  endif()
  add_test(NAME FuzzReplay.${name} COMMAND vedute_fuzz_replay_${name} ${inputs})
  set_tests_properties(FuzzReplay.${name} PROPERTIES ENVIRONMENT "VEDUTE_FUZZ_TMP=${CMAKE_CURRENT_BINARY_DIR}/fuzz-tmp")
endforeach()
# b3dm and i3dm (3D Tiles 1.0 content), replayed as the others are.
add_executable(vedute_fuzz_replay_b3dm ${VEDUTE_FUZZ_DIR}/fuzz_b3dm.cpp)
target_link_libraries(vedute_fuzz_replay_b3dm PRIVATE vedute_fuzz_replay_common vedute_warnings)
add_test(NAME FuzzReplay.b3dm COMMAND vedute_fuzz_replay_b3dm ${VEDUTE_FUZZ_DIR}/seeds/b3dm)
set_tests_properties(FuzzReplay.b3dm PROPERTIES ENVIRONMENT "VEDUTE_FUZZ_TMP=${CMAKE_CURRENT_BINARY_DIR}/fuzz-tmp")
add_executable(vedute_fuzz_replay_i3dm ${VEDUTE_FUZZ_DIR}/fuzz_i3dm.cpp)
target_link_libraries(vedute_fuzz_replay_i3dm PRIVATE vedute_fuzz_replay_common vedute_warnings)
add_test(NAME FuzzReplay.i3dm COMMAND vedute_fuzz_replay_i3dm ${VEDUTE_FUZZ_DIR}/seeds/i3dm)
set_tests_properties(FuzzReplay.i3dm PROPERTIES ENVIRONMENT "VEDUTE_FUZZ_TMP=${CMAKE_CURRENT_BINARY_DIR}/fuzz-tmp")

# 3D Tiles tileset.json, replayed as the loaders above.
add_executable(vedute_fuzz_replay_tileset ${VEDUTE_FUZZ_DIR}/fuzz_tileset.cpp)
target_link_libraries(vedute_fuzz_replay_tileset PRIVATE vedute_fuzz_replay_common vedute_warnings)
add_test(NAME FuzzReplay.tileset COMMAND vedute_fuzz_replay_tileset ${VEDUTE_FUZZ_DIR}/seeds/tileset)
set_tests_properties(FuzzReplay.tileset PROPERTIES ENVIRONMENT "VEDUTE_FUZZ_TMP=${CMAKE_CURRENT_BINARY_DIR}/fuzz-tmp")

# The viewer's UI (engine/ui): its own test binary, linked to vedute_ui.
file(GLOB ui_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp)
add_executable(vedute_ui_tests ${ui_test_sources})
target_link_libraries(vedute_ui_tests PRIVATE vedute_ui vedute_test_support GTest::gtest_main vedute_warnings)
gtest_discover_tests(vedute_ui_tests
  PROPERTIES ENVIRONMENT "VEDUTE_TEST_DATA=${VEDUTE_TEST_DATA}"
  DISCOVERY_TIMEOUT 60)

# The object attribute tests read OSM files themselves, independently of the loader.
if(TARGET vedute_models_tests)
  find_package(pugixml REQUIRED)
  target_link_libraries(vedute_models_tests PRIVATE pugixml::pugixml)
endif()

# The viewer's pivot from pick answers, tested without a window.
if(TARGET vedute_apps_tests)
  target_sources(vedute_apps_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/view/pick_pivot.cpp)
endif()

# vedute-citygen --tileset (issue 15) is run by the apps tests.
if(TARGET vedute_apps_tests)
  add_dependencies(vedute_apps_tests vedute-citygen)
  target_compile_definitions(vedute_apps_tests PRIVATE VEDUTE_CITYGEN_EXE="$<TARGET_FILE:vedute-citygen>")
endif()
