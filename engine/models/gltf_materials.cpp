#include "models/gltf_materials.hpp"

#include "city/mesh.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace vedute::models::gltf {

namespace {

// The linear RGB of a baseColorFactor, clamped to [0, 1]; none when it is
// short or not finite.
std::optional<glm::vec3> factorColor(const std::vector<double>& f) {
    if (f.size() < 3) return std::nullopt;
    glm::vec3 c;
    for (int k = 0; k < 3; ++k) {
        double v = f[size_t(k)];
        if (!std::isfinite(v)) return std::nullopt;
        c[k] = float(std::clamp(v, 0.0, 1.0));
    }
    return c;
}

// The hint (index + 1) of the entry of `table` nearest to `c`.
uint8_t nearestHint(const std::vector<glm::vec3>& table, glm::vec3 c) {
    size_t best = 0;
    float bestD = std::numeric_limits<float>::infinity();
    for (size_t i = 0; i < table.size(); ++i) {
        glm::vec3 d = table[i] - c;
        float d2 = glm::dot(d, d);
        if (d2 < bestD) {
            bestD = d2;
            best = i;
        }
    }
    return uint8_t(best + 1);
}

}  // namespace

// The colour hint of a material: its pbrMetallicRoughness.baseColorFactor
// (linear RGB; alpha ignored), an index into the mesh's hintColors. A
// baseColorTexture is not decoded: the factor alone is the hint (the
// texture's colours do not show through). KHR_materials_* are ignored.
// White, the factor's default (and what a primitive without material
// means), gives no hint: it says nothing about the colour, and hinting it
// would wash the style's tones grey. A missing or unreadable material (one
// dropped because it did not parse) gives no hint either. Distinct colours
// get entries in order of first use; beyond kMaxHintColors, a new colour
// maps to the nearest existing entry (Euclidean distance in linear RGB).
uint8_t MaterialHints::of(int material) {
    if (material < 0 || size_t(material) >= m_.materials.size()) return 0;
    auto it = hints_.find(material);
    if (it != hints_.end()) return it->second;
    uint8_t& hint = hints_[material];
    const std::optional<glm::vec3> c = factorColor(m_.materials[size_t(material)].pbrMetallicRoughness.baseColorFactor);
    if (!c || *c == glm::vec3(1.0f)) return hint = 0;
    for (size_t i = 0; i < table_.size(); ++i)
        if (table_[i] == *c) return hint = uint8_t(i + 1);
    if (table_.size() < city::kMaxHintColors) {
        table_.push_back(*c);
        return hint = uint8_t(table_.size());
    }
    return hint = nearestHint(table_, *c);
}

}  // namespace vedute::models::gltf
