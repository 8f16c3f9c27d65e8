// What the glTF loader's files (gltf_*.cpp) share: the error context, the
// limits that keep hostile files from exhausting memory, string helpers.
// Internal to engine/models.
#pragma once

#include <cstdint>
#include <string>

namespace vedute::models::gltf {

inline constexpr uint64_t kMaxFileBytes = 0xFFFFFFF0ull;   // tinygltf takes a 32-bit length
inline constexpr uint64_t kMaxTriangles = 20'000'000;      // output triangles (3 vertices each)
inline constexpr uint64_t kMaxUnbackedCount = 1ull << 24;  // elements of an accessor without a buffer view
inline constexpr uint64_t kMaxInstances = 1ull << 20;      // mesh instances (nodes and EXT_mesh_gpu_instancing)

inline constexpr double kMaxCoordinate = 1e12;  // |position| in the output frame (metres, say)

inline constexpr uint32_t kNoFeature = 0xffffffffu;

// Whitespace runs (newlines and tabs included) as one space, no leading
// space, trailing spaces and semicolons dropped.
std::string oneLine(std::string s);
std::string lower(std::string s);

// Errors name the file: "<file>: <what> (<where>)", one line, exit code kExitUsage.
struct Ctx {
    std::string file;
    [[noreturn]] void fail(const std::string& what, const std::string& where = {}) const;
};

}  // namespace vedute::models::gltf
