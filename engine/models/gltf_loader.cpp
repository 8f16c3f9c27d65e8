// glTF 2.0 (.gltf with external or data: URI buffers, .glb) into a CityMesh.
//
// Parsing is tinygltf's (Debian's shared library; images are never decoded,
// missing or broken images never fail a model). We check the GLB container
// ourselves first (and hand tinygltf a clean one: unknown chunks dropped,
// padding fixed) and, when tinygltf refuses a file, name the cause where we
// can (JSON syntax, version, required extensions, missing buffer files,
// BIN chunk); when only sections we never use (animations, skins, cameras,
// images, textures, samplers, materials) are broken, the file is parsed
// again without them and loads with a warning. Everything that reads buffer
// data is ours and checked: accessor ranges against their buffer views and
// buffers (overflow-safe), index ranges, NaN/Inf, node cycles and
// multi-parent nodes, absurd counts and sizes. Each error is one line
// "<file>: <what> (<where>)".
//
// Geometry: every mesh instance (a node with a mesh, or one instance of
// EXT_mesh_gpu_instancing) becomes one object (BuildingRange, named after the
// node, else its mesh, else "node N"); a primitive with EXT_mesh_features
// attribute feature IDs (3D Tiles: one feature per building) is split
// further into one object per feature ID, named from its
// EXT_structural_metadata property table's id-like string property when it
// has one. Each object keeps its node and mesh names, node extras, feature
// id and property table row as attributes (gltf_properties.hpp). Triangles (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN) get three own
// vertices each with the flat face normal of the stored (float) triangle;
// degenerate triangles are dropped with a warning; point and line
// primitives are skipped with a warning. File normals are ignored; a
// negative-determinant transform reverses the winding (as the spec says).
// Each POSITION accessor is decoded once however many primitives share it.
//
// Colours: each primitive's material baseColorFactor becomes a colour hint
// of its faces (MeshVertex::hint, CityMesh::hintColors; see gltf_materials),
// which the tone pass blends into the style's tones. Textures are never read.
//
// Coordinates: node transforms are accumulated in double; glTF is Y-up, so
// (x, y, z) becomes (x, -z, y) unless LoadOptions::zUp says the file is
// Z-up already. With zUp unset the file is taken as Y-up (the spec) unless
// its asset says otherwise: asset.extras.upAxis (or "up_axis", "up") equal
// to "Z", or a generator known to write Z-up coordinates (TU Delft's
// CityJSON2glTF); that guess is reported as a warning. A root-level
// CESIUM_RTC centre is added after the conversion (it is given in the Z-up
// 3D Tiles frame). LoadedModel::origin is the centre of the bounding box in
// x and y and its bottom in z, in that Z-up frame; positions are stored as
// floats relative to it. Earth-centred models are first placed upright in
// an east-north-up frame (gltf_geocentric.hpp).
//
// The steps live in files of their own: gltf_container (the file and the
// GLB container), gltf_parse and gltf_diagnose (tinygltf and naming why it
// refused a file), gltf_accessors (buffer data), gltf_meshes and
// gltf_materials (primitives, colour hints), gltf_features (feature IDs and
// their names), gltf_scene and gltf_frame (instances, up axis, RTC) and
// gltf_objects (the output mesh), gltf_outline (the edges a file names: CESIUM_primitive_outline,
// EXT_mesh_primitive_edge_visibility), gltf_geocentric (earth-centred models upright).
#include "models/model.hpp"

#include "core/error.hpp"
#include "models/gltf_accessors.hpp"
#include "models/gltf_common.hpp"
#include "models/gltf_content.hpp"
#include "models/gltf_diagnose.hpp"
#include "models/gltf_features.hpp"
#include "models/gltf_frame.hpp"
#include "models/gltf_geocentric.hpp"
#include "models/gltf_materials.hpp"
#include "models/gltf_meshes.hpp"
#include "models/gltf_objects.hpp"
#include "models/gltf_parse.hpp"
#include "models/gltf_properties.hpp"
#include "models/gltf_scene.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <new>

namespace vedute::models {

namespace gltf {
namespace {

// What the loader supports of the asset: glTF 2.x, required extensions.
void checkAsset(const Ctx& c, const tinygltf::Model& m) {
    if (m.asset.version.rfind("2.", 0) != 0)
        c.fail("glTF version " + m.asset.version + " is not supported (only 2.x)", "asset.version");
    if (!m.asset.minVersion.empty() && m.asset.minVersion.rfind("2.0", 0) != 0)
        c.fail("needs glTF " + m.asset.minVersion + " (only 2.0 is supported)", "asset.minVersion");
    checkRequiredExtensions(c, m.extensionsRequired);
}

// The output budget: instancing can make a small file expand without
// bound, so besides the absolute cap allow at most 4 triangles per byte of
// buffer data (real models: far fewer).
uint64_t triangleLimit(const tinygltf::Model& m) {
    uint64_t dataBytes = 0;
    for (const auto& b : m.buffers) dataBytes += b.data.size();
    return std::min<uint64_t>(kMaxTriangles, std::max<uint64_t>(2'000'000, 4 * (dataBytes + 4096)));
}

// Warnings for the skipped primitives; fails when nothing is left to draw.
void reportSkipped(const Ctx& c, const SkippedPrimitives& s, uint64_t total, std::vector<std::string>& warnings) {
    if (s.pointLine) warnings.push_back(std::to_string(s.pointLine) + " point/line primitives skipped");
    if (s.noPosition) warnings.push_back(std::to_string(s.noPosition) + " primitives without POSITION skipped");
    if (s.unknownMode) warnings.push_back(std::to_string(s.unknownMode) + " primitives with an unknown mode skipped");
    if (s.tooFewVertices)
        warnings.push_back(std::to_string(s.tooFewVertices) + " primitives with fewer than 3 vertices skipped");
    if (s.noPrimitives) warnings.push_back(std::to_string(s.noPrimitives) + " meshes without primitives");
    if (total > 0) return;
    std::string why;
    if (s.pointLine) why += ", " + std::to_string(s.pointLine) + " point/line primitives";
    if (s.noPosition) why += ", " + std::to_string(s.noPosition) + " primitives without POSITION";
    if (s.unknownMode) why += ", " + std::to_string(s.unknownMode) + " primitives with an unknown mode";
    if (s.tooFewVertices) why += ", " + std::to_string(s.tooFewVertices) + " triangle primitives with fewer than 3 vertices";
    if (s.noPrimitives)
        why += ", " + std::to_string(s.noPrimitives) + " meshes without primitives (\"primitives\" must be a non-empty array)";
    c.fail("no triangles, nothing to draw" + (why.empty() ? std::string() : " (only" + why.substr(1) + ")"), "meshes");
}

// The parsed model into `out`, checked step by step.
void buildModel(const Ctx& c, const tinygltf::Model& m, const LoadOptions& opts, LoadedModel& out) {
    checkAsset(c, m);
    checkNodeGraph(c, m);
    if (m.meshes.empty()) c.fail("no meshes, nothing to draw", "meshes");
    Accessors acc(c, m);
    MaterialHints hints(m, out.mesh.hintColors);
    Meshes meshes(c, m, acc, hints);

    std::string rootWhere;
    const std::vector<int> roots = sceneRoots(c, m, rootWhere);
    const glm::dmat4 frame = outputFrame(c, m, opts, out.warnings);
    // Every used mesh decoded once, and the output counted, as the instances are collected.
    TriangleBudget budget{[&](int mesh) { return meshes.get(mesh).triangles; }, triangleLimit(m)};
    std::vector<Instance> inst = collectInstances(c, m, acc, roots, frame, budget);
    if (inst.empty()) c.fail("no node of the scene has a mesh, nothing to draw", "nodes");
    out.geoFrame = placeGeocentric(opts, meshes, inst);

    const uint64_t total = budget.total;
    reportSkipped(c, meshes.skipped(), total, out.warnings);
    out.origin = modelOrigin(c, meshes, inst);

    PropertyTables tables(m, acc);
    FeatureProperties properties(m, acc);
    ObjectWriter writer(opts, tables, properties, out, out.origin);
    writer.reserve(total);
    reportProgress(opts, 0.5f);  // the meshes decoded, the instances collected: the output is written next
    for (const auto& in : inst) writer.addInstance(in, meshes.get(in.mesh));
    const uint64_t degenerate = writer.degenerate();
    if (degenerate) out.warnings.push_back(std::to_string(degenerate) + " degenerate triangles skipped");
    if (properties.unreadable())
        out.warnings.push_back(std::to_string(properties.unreadable()) +
                               " EXT_structural_metadata properties or values unreadable (not kept)");
    out.attributes.shrink();
    if (out.mesh.indices.empty())
        c.fail("no triangles, nothing to draw (all " + std::to_string(degenerate) + " are degenerate)", "meshes");
    out.mesh.groundFirstIndex = uint32_t(out.mesh.indices.size());
    out.mesh.groundIndexCount = 0;
}

}  // namespace
}  // namespace gltf

namespace gltf {
namespace {

// Runs `parse` (tinygltf and what comes before building) and builds the
// model; library exceptions become one-line errors naming the file.
template <class Parse>
LoadedModel parseAndBuild(const Ctx& c, const LoadOptions& opts, Parse&& parse) {
    LoadedModel out;
    out.format = "glTF";
    try {
        tinygltf::Model model;
        parse(model, out.warnings);
        reportProgress(opts, 0.3f);
        buildModel(c, model, opts, out);
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        c.fail("out of memory while loading");
    } catch (const std::exception& e) {
        c.fail(std::string("cannot load: ") + e.what());
    }
    return out;
}

}  // namespace
}  // namespace gltf

LoadedModel loadGltf(const std::string& path, const LoadOptions& opts) {
    const gltf::Ctx c{path};
    return gltf::parseAndBuild(c, opts, [&](tinygltf::Model& model, std::vector<std::string>& warnings) {
        gltf::parseGltf(c, path, model, warnings);
    });
}

// From memory (b3dm/i3dm content, loadGltfBytes): the same steps as loadGltf.
LoadedModel gltf::loadGltfContent(const Ctx& c, std::vector<uint8_t> bytes, const std::string& baseDir,
                                  const LoadOptions& opts, const ModelAdjust& adjust) {
    return gltf::parseAndBuild(c, opts, [&](tinygltf::Model& model, std::vector<std::string>& warnings) {
        gltf::parseGltfBytes(c, std::move(bytes), baseDir, model, warnings);
        if (opts.batchIdObjects) gltf::batchIdsAsFeatureIds(model);
        if (adjust) adjust(model, warnings);
    });
}

LoadedModel loadGltfBytes(const std::vector<uint8_t>& bytes, const std::string& name, const LoadOptions& opts) {
    return gltf::loadGltfContent(gltf::Ctx{name}, bytes, ".", opts, {});
}

}  // namespace vedute::models
