#include "models/city_tileset.hpp"

#include "city/mesh.hpp"

#include <glm/common.hpp>

#include <algorithm>
#include <span>

namespace vedute::models {

namespace {

// The objects in meshCity's order: buildings, a tree group per patch with
// trees, a prism per built patch.
class CitySource : public TilesetSource {
public:
    explicit CitySource(const city::City& c) : c_(c) {
        for (uint32_t p = 0; p < c.patches.size(); ++p)
            if (c.patches[p].treeCount > 0) treePatch_.push_back(p);
        for (uint32_t p = 0; p < c.patches.size(); ++p)
            if (c.patches[p].buildingCount > 0 && c.patches[p].block.size() >= 3) prismPatch_.push_back(p);
    }

    size_t objects() const override { return c_.buildings.size() + treePatch_.size() + prismPatch_.size(); }

    void box(uint32_t i, glm::vec3& lo, glm::vec3& hi, bool& prism) const override {
        lo = glm::vec3(std::numeric_limits<float>::max());
        hi = glm::vec3(-std::numeric_limits<float>::max());
        prism = false;
        auto grow = [&](glm::vec2 p, float zLo, float zHi) {
            lo = glm::min(lo, glm::vec3(p, zLo));
            hi = glm::max(hi, glm::vec3(p, zHi));
        };
        if (i < c_.buildings.size()) {
            const city::Building& b = c_.buildings[i];
            if (b.footprint.count < 3) return;  // meshed to nothing
            const float top = b.height + city::roofRise(b);
            for (glm::vec2 p : b.footprint) grow(p, 0.0f, top);
        } else if (const uint32_t t = i - uint32_t(c_.buildings.size()); t < treePatch_.size()) {
            const city::Patch& p = c_.patches[treePatch_[t]];
            for (const city::Tree& tr : std::span(c_.trees).subspan(p.firstTree, p.treeCount)) {
                grow(tr.pos - glm::vec2(tr.crownRadius), 0.0f, tr.height);
                grow(tr.pos + glm::vec2(tr.crownRadius), 0.0f, tr.height);
            }
        } else {
            const city::Patch& p = c_.patches[prismPatch_[t - treePatch_.size()]];
            const float h = city::patchPrismHeight(c_, p);
            for (glm::vec2 v : p.block) grow(v, 0.0f, h);
            prism = true;
        }
    }

    city::CityMesh mesh(const std::vector<uint32_t>& objects, bool ground) const override {
        city::CityMesh m;
        for (uint32_t i : objects) {
            const uint32_t local = uint32_t(m.buildings.size());
            if (i < c_.buildings.size()) {
                city::meshBuilding(c_.buildings[i], local, m);
                m.buildings.back().patch = c_.buildings[i].patch;
            } else if (const uint32_t t = i - uint32_t(c_.buildings.size()); t < treePatch_.size()) {
                const city::Patch& p = c_.patches[treePatch_[t]];
                city::meshTrees(std::span(c_.trees).subspan(p.firstTree, p.treeCount), local, treePatch_[t], m);
            } else {
                const uint32_t patch = prismPatch_[t - treePatch_.size()];
                city::meshPatchPrism(c_.patches[patch].block, city::patchPrismHeight(c_, c_.patches[patch]), local,
                                     patch, m);
                m.buildings.back().generalized = false;  // written as a plain object
            }
        }
        m.groundFirstIndex = uint32_t(m.indices.size());
        if (ground) city::meshGround(c_, m);
        return m;
    }

    std::string name(uint32_t i) const override {
        const char* kind = i < c_.buildings.size() ? "building " : i < c_.buildings.size() + treePatch_.size() ? "trees " : "block ";
        return kind + std::to_string(i);
    }

    ObjectFacts facts(uint32_t i) const override {
        if (i < c_.buildings.size()) return {"building", -1.0f, city::roofStyleName(c_.buildings[i].roof)};
        return {i < c_.buildings.size() + treePatch_.size() ? "trees" : "block", -1.0f, {}};
    }

private:
    const city::City& c_;
    std::vector<uint32_t> treePatch_, prismPatch_;  // by tree group / prism: its patch
};

template <class T>
size_t bytesOf(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}

}  // namespace

TilesetExportSummary writeCityTileset(const std::string& tilesetPath, const city::City& c,
                                      const TilesetExportOptions& opts) {
    const CitySource source(c);
    return writeTileset(tilesetPath, source, glm::dvec3(0.0), GeoFrame{}, opts);
}

size_t cityModelBytes(const city::City& c) {
    size_t n = bytesOf(c.nodes) + bytesOf(c.streets) + bytesOf(c.patches) + bytesOf(c.buildings) + bytesOf(c.trees);
    for (const city::Patch& p : c.patches) n += bytesOf(p.nodes) + bytesOf(p.outline) + bytesOf(p.block);
    return n;
}

}  // namespace vedute::models
