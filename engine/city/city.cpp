#include "city/city.hpp"

#include "city/roof_shape.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <bit>
#include <cmath>

namespace vedute::city {
namespace {

constexpr float kMinPitchDeg = 0.5f;
constexpr float kMaxPitchDeg = 80.0f;

// A rectangle is a hip's pyramid case when its sides differ by less than this
// share of the longer side.
constexpr float kSquareTolerance = 1e-3f;

// Running hash: FNV-1a's xor-multiply step applied to whole 64-bit words,
// with an extra xor-shift so high input bits reach the low output bits.
struct Hasher {
    uint64_t h = 0xcbf29ce484222325ull;
    void word(uint64_t v) {
        h ^= v;
        h *= 0x100000001b3ull;
        h ^= h >> 32;
    }
    void f32(float v) { word(std::bit_cast<uint32_t>(v)); }
    void f64(double v) { word(std::bit_cast<uint64_t>(v)); }
    void v2(glm::vec2 v) { word((uint64_t{std::bit_cast<uint32_t>(v.x)} << 32) | std::bit_cast<uint32_t>(v.y)); }
};

}  // namespace

const char* roofStyleName(RoofStyle s) {
    switch (s) {
        case RoofStyle::Flat: return "flat";
        case RoofStyle::Hip: return "hip";
        case RoofStyle::Gable: return "gable";
        case RoofStyle::Pyramid: return "pyramid";
    }
    return "unknown";
}

const char* patchKindName(PatchKind k) {
    switch (k) {
        case PatchKind::Block: return "block";
        case PatchKind::Park: return "park";
        case PatchKind::Square: return "square";
    }
    return "unknown";
}

float effectivePitchDeg(const Building& b) { return std::clamp(b.roofPitchDeg, kMinPitchDeg, kMaxPitchDeg); }

RoofStyle effectiveRoof(const Building& b) {
    if (b.roof == RoofStyle::Flat || b.footprint.count != 4 || !(b.roofPitchDeg >= kMinPitchDeg))
        return RoofStyle::Flat;
    if (b.roof == RoofStyle::Hip) {
        const float s0 = glm::length(b.footprint[1] - b.footprint[0]);
        const float s1 = glm::length(b.footprint[2] - b.footprint[1]);
        if (std::abs(s0 - s1) <= kSquareTolerance * std::max(s0, s1)) return RoofStyle::Pyramid;
    }
    return b.roof;
}

RoofFrame roofFrame(const Building& b) {
    RoofFrame f;
    if (b.footprint.count != 4) return f;
    const glm::vec2 e0 = b.footprint[1] - b.footprint[0], e1 = b.footprint[2] - b.footprint[1];
    const float l0 = glm::length(e0), l1 = glm::length(e1);
    int along = 0;  // which of edges 0 and 1 the ridge follows
    switch (effectiveRoof(b)) {
        case RoofStyle::Gable:
            along = std::abs(glm::dot(e0, b.axis)) * l1 >= std::abs(glm::dot(e1, b.axis)) * l0 ? 0 : 1;
            break;
        case RoofStyle::Hip: along = l0 >= l1 ? 0 : 1; break;
        case RoofStyle::Pyramid:
        case RoofStyle::Flat: along = l0 >= l1 ? 0 : 1; break;
    }
    f.first = along;
    f.length = along == 0 ? l0 : l1;
    f.span = along == 0 ? l1 : l0;
    return f;
}

float roofRise(const Building& b) {
    const RoofStyle style = effectiveRoof(b);
    if (style == RoofStyle::Flat) return 0.0f;
    const RoofFrame f = roofFrame(b);
    // Gable: the planes climb across the span; hip and pyramid: from the short side.
    const float across = style == RoofStyle::Gable ? f.span : std::min(f.span, f.length);
    return 0.5f * across * std::tan(effectivePitchDeg(b) * (3.14159265358979f / 180.0f));
}

uint64_t hashCity(const City& c) {
    Hasher h;
    h.word(c.nodes.size());
    for (const StreetNode& n : c.nodes) {
        h.f64(n.pos.x);
        h.f64(n.pos.y);
    }
    h.word(c.streets.size());
    for (const StreetEdge& e : c.streets) {
        h.word((uint64_t{e.a} << 32) | e.b);
        h.f32(e.width);
        h.word(e.arterial);
    }
    h.word(c.patches.size());
    for (const Patch& p : c.patches) {
        h.word(p.nodes.size());
        for (uint32_t n : p.nodes) h.word(n);
        h.word(p.outline.size());
        for (glm::vec2 v : p.outline) h.v2(v);
        h.word(p.block.size());
        for (glm::vec2 v : p.block) h.v2(v);
        h.word(static_cast<uint64_t>(p.kind));
        h.word((uint64_t{p.firstBuilding} << 32) | p.buildingCount);
        h.word((uint64_t{p.firstTree} << 32) | p.treeCount);
    }
    h.word(c.buildings.size());
    for (const Building& b : c.buildings) {
        h.word(b.footprint.count);
        for (glm::vec2 v : b.footprint) h.v2(v);
        h.v2(b.axis);
        h.f32(b.height);
        h.f32(b.floorHeight);
        h.f32(b.roofPitchDeg);
        h.word((uint64_t{static_cast<uint8_t>(b.roof)} << 40) | (uint64_t{b.landmark} << 32) | b.patch);
    }
    h.word(c.trees.size());
    for (const Tree& t : c.trees) {
        h.v2(t.pos);
        h.f32(t.height);
        h.f32(t.crownRadius);
        h.word((uint64_t{t.street} << 32) | t.patch);
    }
    h.v2(c.bounds.min);
    h.v2(c.bounds.max);
    h.v2(c.centre);
    h.f32(c.maxHeight);
    return h.h;
}

}  // namespace vedute::city
