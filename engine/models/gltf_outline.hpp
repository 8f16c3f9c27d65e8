// Edges a glTF file already knows, instead of guessing them from crease
// angles: CESIUM_primitive_outline (an index accessor of vertex pairs, the
// outline's segments, as the 3D BAG tiles carry) and
// EXT_mesh_primitive_edge_visibility (2 bits per triangle edge: 0 hidden,
// 1 silhouette, 2 hard, 3 hard and named again elsewhere; and lineStrings
// of hard edges). Its silhouetteNormals are not needed (both face normals
// come from the mesh) and its materials are not read.
//
// Each named edge becomes a MeshEdge classified from its adjacent faces as
// city::appendNamedEdges says (welded positions: both face normals, or a
// Boundary with one face), hard ones always drawn, silhouette ones Smooth;
// the triangles of such a primitive get no other edges. A segment that is
// no triangle edge (or whose vertices no drawn triangle uses) is dropped
// and counted in a warning: without a face it has no normal to light or
// cull it by. A malformed extension (accessor missing, not SCALAR, not an
// integer type, an index out of range, an odd count, a short bitfield)
// leaves its primitive's edges to the crease angle, with a warning.
// Internal to engine/models.
#pragma once

#include "city/feature_edges.hpp"
#include "models/gltf_accessors.hpp"
#include "models/gltf_common.hpp"

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace vedute::models::gltf {

struct MeshData;
struct TriRef;

// One primitive's edges as the file gives them.
struct FileEdges {
    enum class Source : uint8_t { None, Outline, Visibility };
    Source source = Source::None;
    std::vector<uint32_t> segments;   // vertex index pairs: hard edges (outline, or lineStrings)
    std::vector<uint8_t> visibility;  // 2 bits per triangle edge, as in the file; empty: none
    std::string problem;              // why the extension was not used (source None then); empty: none
    bool present() const { return source != Source::None; }
    // Visibility (0..3) of edge k (v_k : v_k+1) of triangle `tri`; 0 past the end.
    unsigned edgeVisibility(size_t tri, int k) const;
};

// The extension's edges of `prim` (`where` names it), its indices checked
// against `vertexCount` and its bitfield against `triangles`; never throws
// for a malformed extension (FileEdges::problem says what is wrong).
FileEdges readFileEdges(const Ctx& c, const Accessors& acc, const tinygltf::Model& m, const tinygltf::Primitive& prim,
                        const std::string& where, size_t vertexCount, size_t triangles);

// Keeps one warning of `warnings` (slot `slot`, npos: none yet) saying `text`:
// counts that grow object by object are reported once.
void setWarning(std::vector<std::string>& warnings, size_t& slot, const std::string& text);

// The named edges of the objects of one mesh instance, object by object,
// and which outline segments some object drew.
class InstanceFileEdges {
public:
    // `flip`: the instance's triangles were stored with corners 1 and 2 swapped.
    InstanceFileEdges(const MeshData& md, bool flip);

    // Whether a triangle of `tris` (the object's, in stored order) comes
    // from a primitive whose file names its edges.
    bool any(const std::vector<TriRef>& tris) const;
    // The object's named edges, as indices of its stored vertices (three per
    // triangle of `tris`, in order).
    city::NamedEdges named(const std::vector<TriRef>& tris);
    // Which of the edges named() gave last were triangle edges.
    void markMatched(const std::vector<uint8_t>& matched);
    // Outline segments of the instance no object drew (call after its last object).
    uint64_t unmatchedSegments() const;

private:
    // The segments of primitive p incident to each of its vertices (CSR:
    // incident_[p][start_[p][v] .. start_[p][v + 1]]), built on first use.
    void buildIncident(uint32_t p);

    const MeshData& md_;
    bool flip_;
    std::vector<std::vector<uint32_t>> start_, incident_;  // per primitive
    std::vector<std::vector<uint8_t>> segmentDrawn_;       // per primitive, per segment
    std::vector<uint64_t> lastSegments_;                   // (prim << 32 | segment) per named edge, or ~0
};

}  // namespace vedute::models::gltf
