// The output of the glTF loader: mesh instances turned into objects
// (BuildingRange), one per instance or per feature of an instance. Each
// triangle gets three own vertices with the flat face normal of the stored
// (float) triangle; degenerate ones are dropped and counted; a
// negative-determinant transform reverses the winding. Feature edges are
// found per object, or taken from the file where it names them
// (gltf_outline). Internal to engine/models.
#pragma once

#include "city/feature_edges.hpp"
#include "models/gltf_common.hpp"
#include "models/gltf_features.hpp"
#include "models/gltf_meshes.hpp"
#include "models/gltf_outline.hpp"
#include "models/gltf_properties.hpp"
#include "models/gltf_scene.hpp"
#include "models/model.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace vedute::models::gltf {

// The local origin: the centre of the instances' bounding box in x and y,
// its bottom in z; fails for infinite or absurdly distant positions.
glm::dvec3 modelOrigin(const Ctx& c, Meshes& meshes, const std::vector<Instance>& inst);

class ObjectWriter {
public:
    // Objects go to out.mesh, out.objectNames and out.attributes, positions relative to `origin`.
    ObjectWriter(const LoadOptions& opts, PropertyTables& tables, FeatureProperties& properties, LoadedModel& out,
                 glm::dvec3 origin);

    // Reserves room for `triangles` output triangles.
    void reserve(uint64_t triangles);
    // The objects of one instance: one per feature ID group of its mesh.
    void addInstance(const Instance& in, const MeshData& md);
    uint64_t degenerate() const { return degenerate_; }

private:
    // Triangle `tri` of `pd` for object `object`; false when degenerate.
    bool addTriangle(const Instance& in, const PrimData& pd, uint32_t tri, uint32_t object);
    // The object's feature edges (found around its own centre; named by the
    // file where `fileEdges` has them) and range.
    void finishObject(city::BuildingRange range, uint32_t object, std::string name, InstanceFileEdges* fileEdges);
    // The object's edges into out_.mesh.edges, positions relative to its centre.
    void appendEdges(uint32_t object, const std::string& name, InstanceFileEdges* fileEdges);
    // Warnings for the unusable edge extensions of `md` not reported yet.
    void reportUnusableFileEdges(const MeshData& md);

    PropertyTables& tables_;
    FeatureProperties& properties_;
    LoadedModel& out_;
    glm::dvec3 origin_;
    city::FeatureEdgeOptions feo_;
    std::vector<glm::vec3> objPos_;  // the current object's vertices
    std::vector<uint32_t> objIdx_;
    std::vector<TriRef> refs_;
    std::vector<TriRef> objTris_;  // the current object's stored triangles, in order
    bool haveBounds_ = false;
    // Every triangle of the current object so far is a tree's by the file's
    // own classes (_VEDUTE_SURFACE): a group of trees as Vedute wrote it,
    // read back as one (BuildingRange::trees: drawn as trees are).
    bool objAllTrees_ = false;
    // Likewise every triangle is ground (street, block, park, square): with
    // the name "ground", the ground as Vedute wrote it, which has no strokes
    // (city::meshGround makes none), so none are guessed from its patches'
    // borders.
    bool objAllGround_ = false;
    uint64_t degenerate_ = 0;
    // The file's edges (gltf_outline): used unless LoadOptions::guessEdges;
    // what could not be used, counted into one warning each.
    bool useFileEdges_ = true;
    std::set<const PrimData*> unusableReported_;
    uint64_t unusable_ = 0, unmatchedSegments_ = 0;
    size_t unusableWarning_ = std::string::npos, unmatchedWarning_ = std::string::npos;
    std::string firstUnusable_;
};

}  // namespace vedute::models::gltf
