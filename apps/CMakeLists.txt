add_library(vedute_cli STATIC common/cli.cpp)
target_include_directories(vedute_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vedute_cli PUBLIC vedute_engine PRIVATE vedute_warnings)

add_executable(vedute-capture capture/main.cpp)
target_link_libraries(vedute-capture PRIVATE vedute_cli vedute_engine nlohmann_json::nlohmann_json vedute_warnings)
install(TARGETS vedute-capture)

add_executable(vedute-citygen citygen/main.cpp)
target_link_libraries(vedute-citygen PRIVATE vedute_cli vedute_engine nlohmann_json::nlohmann_json vedute_warnings)
install(TARGETS vedute-citygen)
