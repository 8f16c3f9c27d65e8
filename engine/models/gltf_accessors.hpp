// glTF accessors decoded by us, every read checked: accessor ranges against
// their buffer views and buffers (overflow-safe), sparse substitution,
// normalized integers, index ranges, NaN/Inf positions, absurd counts.
// Internal to engine/models.
#pragma once

#include "models/gltf_common.hpp"

#include <tiny_gltf.h>

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace vedute::models::gltf {

int componentSize(int componentType);        // bytes; 0 when invalid
const char* componentName(int componentType);
int typeComponents(int type);                 // SCALAR 1 .. MAT4 16; 0 when invalid
const char* typeName(int type);

// "accessor N", for messages.
std::string accWhere(int accessor);

class Accessors {
public:
    Accessors(const Ctx& c, const tinygltf::Model& m) : c_(c), m_(m) {}

    // Start of `count` elements of `elem` bytes at `stride` from `offset` in
    // buffer view `viewIdx`, every byte checked to lie inside the view and its buffer.
    const uint8_t* checkedRange(int viewIdx, uint64_t offset, uint64_t stride, uint64_t elem, uint64_t count,
                                const std::string& what, const std::string& where) const;

    // Accessor `ai` decoded to count * components values of T (normalized
    // integers scaled), sparse substitution applied. T: float, double, uint32_t.
    template <class T>
    std::vector<T> decode(int ai, const std::string& where) const;

    // `ai` when it names an accessor; fails otherwise.
    int checkIndex(int ai, const std::string& what, const std::string& where) const;

    // A POSITION accessor (VEC3; float or 8/16-bit integers), decoded once
    // however many primitives share it.
    const std::vector<glm::vec3>& positions(int ai, const std::string& where);
    // An index accessor, each index checked against `vertexCount`.
    std::vector<uint32_t> indices(int ai, size_t vertexCount, const std::string& where) const;

private:
    template <class T>
    void decodeDense(int ai, uint64_t elem, std::vector<T>& out, const std::string& where) const;
    template <class T>
    void applySparse(int ai, uint64_t elem, std::vector<T>& out, const std::string& where) const;

    const Ctx& c_;
    const tinygltf::Model& m_;
    std::unordered_map<int, std::vector<glm::vec3>> posCache_;
};

}  // namespace vedute::models::gltf
