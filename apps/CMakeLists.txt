add_library(vedute_cli STATIC common/cli.cpp common/app_options.cpp common/camera_options.cpp
                              common/render_switches.cpp common/scene_source.cpp
                              common/frame_output.cpp common/export_facts.cpp)
target_sources(vedute_cli PRIVATE common/shard.cpp common/work_manifest.cpp)
target_sources(vedute_cli PRIVATE common/stream_options.cpp)  # --stream and its budgets  # sharded, resumable jobs
target_include_directories(vedute_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vedute_cli PUBLIC vedute_baselines vedute_engine PRIVATE vedute_warnings)

add_executable(vedute-capture capture/main.cpp capture/report.cpp)
target_sources(vedute-capture PRIVATE capture/assemble.cpp capture/job_key.cpp capture/sequence.cpp
                                      capture/sequence_options.cpp capture/video_encoder.cpp)  # sequences, shards
target_sources(vedute-capture PRIVATE capture/poster.cpp capture/poster_options.cpp capture/poster_tiles.cpp)  # posters
target_link_libraries(vedute-capture PRIVATE vedute_cli vedute_engine nlohmann_json::nlohmann_json vedute_warnings)
install(TARGETS vedute-capture)

add_executable(vedute-citygen citygen/main.cpp)
target_link_libraries(vedute-citygen PRIVATE vedute_cli vedute_engine nlohmann_json::nlohmann_json vedute_warnings)
install(TARGETS vedute-citygen)

# The git revision the benchmark reports: written at every build (only
# rewritten when it changed), so the report names the tree built.
set(VEDUTE_REVISION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.hpp)
add_custom_target(vedute_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${VEDUTE_REVISION_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${VEDUTE_REVISION_HEADER}
  COMMENT "git revision for vedute-bench")
add_executable(vedute-bench bench/main.cpp bench/calibrate.cpp bench/growth_check.cpp bench/options.cpp
                            bench/plot_svg.cpp bench/report.cpp bench/soak.cpp bench/sweep.cpp bench/workload.cpp)
target_link_libraries(vedute-bench PRIVATE vedute_cli vedute_engine nlohmann_json::nlohmann_json vedute_warnings)
add_dependencies(vedute-bench vedute_git_revision)
target_include_directories(vedute-bench PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_sources(vedute-bench PRIVATE bench/device_probes.cpp)  # --calibrate's minimal-shader probes
target_sources(vedute-bench PRIVATE bench/stream_bench.cpp)  # --stream: a tileset streamed along the workload
install(TARGETS vedute-bench)

# The interactive viewer: the only app with a window (GLFW); capture and
# bench never link it.
find_package(glfw3 3.3 REQUIRED)
add_executable(vedute-view view/main.cpp view/path_recorder.cpp view/presenter.cpp view/view_options.cpp
                           view/viewer.cpp view/window.cpp view/view_ui.cpp view/object_info.cpp view/glfw_ui_input.cpp
                           view/scene_loader.cpp view/view_scene.cpp view/viewer_loading.cpp)
target_link_libraries(vedute-view PRIVATE vedute_cli vedute_engine vedute_ui glfw vedute_warnings)
target_sources(vedute-view PRIVATE view/pick_pivot.cpp)  # the exact point under the cursor
install(TARGETS vedute-view)
