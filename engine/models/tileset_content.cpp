// Content files of tiles (loadTileContent) and their merge into one model.
#include "models/tileset_content.hpp"

#include "core/error.hpp"
#include "models/gltf_common.hpp"
#include "models/b3dm.hpp"
#include "models/i3dm.hpp"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <filesystem>
#include <limits>

namespace vedute::models::tiles {

namespace fs = std::filesystem;

namespace {

std::string extension(const std::string& file) { return gltf::lower(fs::path(file).extension().string()); }

// Content's own coordinates (local to its origin) -> the tileset's.
glm::dmat4 contentToTileset(const TileContent& c) {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), c.model.origin);
    if (c.model.geoFrame.geocentric) m = c.model.geoFrame.localToEcef * m;
    return c.tileTransform * m;
}

// Hint colours of one content into the merged table (kMaxHintColors at
// most; past that, the nearest colour already there).
std::vector<uint8_t> remapHints(const std::vector<glm::vec3>& from, std::vector<glm::vec3>& to) {
    std::vector<uint8_t> map(from.size() + 1, 0);
    for (size_t k = 0; k < from.size(); ++k) {
        auto same = std::find(to.begin(), to.end(), from[k]);
        if (same == to.end() && to.size() < city::kMaxHintColors) same = to.insert(to.end(), from[k]);
        if (same == to.end()) {
            float best = std::numeric_limits<float>::max();
            for (auto it = to.begin(); it != to.end(); ++it) {
                const glm::vec3 d = *it - from[k];
                if (glm::dot(d, d) < best) best = glm::dot(d, d), same = it;
            }
        }
        map[k + 1] = uint8_t(1 + (same - to.begin()));
    }
    return map;
}

// The tileset-frame bounding box of every content's vertices.
void tilesetBounds(const std::vector<TileContent>& contents, glm::dvec3& lo, glm::dvec3& hi) {
    lo = glm::dvec3(std::numeric_limits<double>::max());
    hi = -lo;
    for (const auto& c : contents) {
        const glm::dmat4 m = contentToTileset(c);
        for (const auto& v : c.model.mesh.vertices) {
            const glm::dvec3 p = glm::dvec3(m * glm::dvec4(glm::dvec3(v.pos), 1.0));
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
}

// Moves everything up by `dz` (the ground to z = 0) and sets the bounds.
void shiftAndBound(city::CityMesh& mesh, float dz) {
    for (auto& v : mesh.vertices) v.pos.z += dz;
    for (auto& e : mesh.edges) e.p0.z += dz, e.p1.z += dz;
    boundVertices(mesh);
}

}  // namespace

void appendTileContent(const TileContent& c, const glm::dmat4& tilesetToOut, LoadedModel& out) {
    const glm::dmat4 toOut = tilesetToOut * contentToTileset(c);
    city::CityMesh& dst = out.mesh;
    const city::CityMesh& src = c.model.mesh;
    const glm::dmat3 normalMatrix = glm::inverseTranspose(glm::dmat3(toOut));
    const bool flip = glm::determinant(glm::dmat3(toOut)) < 0.0;
    auto point = [&](glm::vec3 p) { return glm::vec3(toOut * glm::dvec4(glm::dvec3(p), 1.0)); };
    auto normal = [&](glm::vec3 n) {
        const glm::dvec3 t = normalMatrix * glm::dvec3(n);
        const double len = glm::length(t);
        return len > 0.0 ? glm::vec3(t / len) : glm::vec3(0.0f);
    };
    const std::vector<uint8_t> hints = remapHints(src.hintColors, dst.hintColors);
    const uint32_t vertexBase = uint32_t(dst.vertices.size()), indexBase = uint32_t(dst.indices.size());
    const uint32_t edgeBase = uint32_t(dst.edges.size()), objectBase = uint32_t(dst.buildings.size());
    for (city::MeshVertex v : src.vertices) {
        v.pos = point(v.pos);
        v.normal = normal(v.normal);
        if (v.building != city::kNoBuilding) v.building += objectBase;
        v.hint = v.hint < hints.size() ? hints[v.hint] : 0;
        dst.vertices.push_back(v);
    }
    for (size_t k = 0; k + 2 < src.indices.size(); k += 3) {
        dst.indices.push_back(vertexBase + src.indices[k]);
        dst.indices.push_back(vertexBase + src.indices[k + (flip ? 2 : 1)]);
        dst.indices.push_back(vertexBase + src.indices[k + (flip ? 1 : 2)]);
    }
    for (city::MeshEdge e : src.edges) {
        e.p0 = point(e.p0), e.p1 = point(e.p1);
        e.n0 = normal(e.n0), e.n1 = normal(e.n1);
        if (e.building != city::kNoBuilding) e.building += objectBase;
        dst.edges.push_back(e);
    }
    for (size_t k = 0; k < src.buildings.size(); ++k) {
        city::BuildingRange r = src.buildings[k];
        r.firstIndex += indexBase;
        r.firstEdge += edgeBase;
        r.tile = c.tile;
        dst.buildings.push_back(r);
        out.objectNames.push_back(k < c.model.objectNames.size() ? c.model.objectNames[k] : c.file);
        out.attributes.beginObject();
        for (const auto& entry : c.model.attributes.of(k)) out.attributes.add(entry.key, entry.value);
        out.attributes.add("3D Tiles content", c.file);
    }
    for (const auto& w : c.model.warnings) out.warnings.push_back(c.file + ": " + w);
}

void boundVertices(city::CityMesh& mesh) {
    bool first = true;
    for (const auto& v : mesh.vertices) {
        mesh.boundsMin = first ? v.pos : glm::min(mesh.boundsMin, v.pos);
        mesh.boundsMax = first ? v.pos : glm::max(mesh.boundsMax, v.pos);
        first = false;
    }
}

LoadedModel loadTileContent(const std::string& file, const LoadOptions& opts) {
    std::error_code ec;  // a name the system refuses (too long) is just missing
    if (!fs::exists(file, ec)) throw Error(file + ": no such file (content missing)");
    const std::string ext = extension(file);
    LoadOptions o = opts;
    o.zUp = false;  // 3D Tiles: glTF content is Y-up, turned Z-up before the tile transform
    o.progress = {};
    if (ext == ".glb" || ext == ".gltf") return loadGltf(file, o);
    if (ext == ".b3dm") return loadB3dm(file, o);  // one object per batch id, RTC_CENTER applied
    if (ext == ".i3dm") return loadI3dm(file, o);
    if (ext == ".cmpt") throw Error(file + ": cmpt content not supported yet");
    if (ext == ".pnts") throw Error(file + ": point cloud content (.pnts) skipped");
    throw Error(file + ": unknown tile content format \"" + ext + "\" (expected .glb, .gltf, .b3dm or .i3dm)");
}

LoadedModel mergeTileContents(std::vector<TileContent>& contents, glm::dmat4* tilesetToModel) {
    LoadedModel out;
    out.format = "3D Tiles";
    glm::dvec3 lo, hi;
    tilesetBounds(contents, lo, hi);
    const glm::dvec3 centre = (lo + hi) * 0.5;
    glm::dmat4 toOut(1.0);
    if (looksGeocentric(centre)) {
        out.geoFrame = enuFrameAt(centre);
        toOut = out.geoFrame.ecefToLocal;
    } else {
        out.origin = glm::dvec3(centre.x, centre.y, lo.z);
        toOut = glm::translate(glm::dmat4(1.0), -out.origin);
    }
    for (auto& c : contents) {
        appendTileContent(c, toOut, out);
        c.model = LoadedModel{};  // its memory back as soon as it is merged
    }
    float bottom = 0.0f;
    if (out.geoFrame.geocentric && !out.mesh.vertices.empty()) {
        bottom = out.mesh.vertices[0].pos.z;
        for (const auto& v : out.mesh.vertices) bottom = std::min(bottom, v.pos.z);
        // The frame's origin down to the model's bottom: the same east, north and up there.
        out.geoFrame = enuFrameAt(glm::dvec3(out.geoFrame.localToEcef * glm::dvec4(0.0, 0.0, double(bottom), 1.0)));
    }
    shiftAndBound(out.mesh, -bottom);
    if (tilesetToModel) *tilesetToModel = glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.0, -double(bottom))) * toOut;
    out.mesh.groundFirstIndex = uint32_t(out.mesh.indices.size());
    out.mesh.groundIndexCount = 0;
    out.attributes.shrink();
    return out;
}

}  // namespace vedute::models::tiles
