#include "models/gltf_meshes.hpp"

#include "models/gltf_export.hpp"
#include "models/gltf_features.hpp"

#include "city/mesh.hpp"

#include <numeric>

namespace vedute::models::gltf {

namespace {

bool isPointOrLine(int mode) {
    return mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
           mode == TINYGLTF_MODE_LINE_STRIP;
}

bool isTriangles(int mode) {
    return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
           mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

// Three position indices per triangle from a primitive's index list.
std::vector<uint32_t> triangleList(int mode, const std::vector<uint32_t>& idx) {
    std::vector<uint32_t> tris;
    size_t n = idx.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        tris.assign(idx.begin(), idx.begin() + ptrdiff_t(n - n % 3));
    } else if (n >= 3) {
        tris.reserve((n - 2) * 3);
        for (size_t i = 0; i + 2 < n; ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                // Every other triangle reversed so all keep the first one's winding.
                bool odd = i % 2 == 1;
                tris.insert(tris.end(), {idx[i], idx[i + (odd ? 2 : 1)], idx[i + (odd ? 1 : 2)]});
            } else {
                tris.insert(tris.end(), {idx[i + 1], idx[i + 2], idx[0]});
            }
        }
    }
    return tris;
}

// The _VEDUTE_SURFACE classes of a primitive's triangles (see PrimData);
// empty unless it is a SCALAR of one value per vertex, each a known class.
std::vector<uint8_t> readSurfaces(const Accessors& acc, const tinygltf::Model& m, const tinygltf::Primitive& prim,
                                  const std::string& where, size_t nv, const std::vector<uint32_t>& tris) {
    auto at = prim.attributes.find(kSurfaceAttribute);
    if (at == prim.attributes.end()) return {};
    const std::string sw = where + ", " + kSurfaceAttribute;
    const int sa = acc.checkIndex(at->second, kSurfaceAttribute, sw);
    const auto& a = m.accessors[size_t(sa)];
    if (a.type != TINYGLTF_TYPE_SCALAR || a.count != nv || a.normalized) return {};
    const std::vector<double> values = acc.decode<double>(sa, sw);
    std::vector<uint8_t> out(tris.size() / 3);
    for (size_t t = 0; t < out.size(); ++t) {
        const double v = values[tris[3 * t]];
        const int cls = int(v) & ~int(kSurfaceLandmarkBit);
        if (!(v >= 0 && v < 256 && v == double(int(v))) || cls >= city::kSurfaceClassCount) return {};
        out[t] = uint8_t(v);
    }
    return out;
}

}  // namespace

const MeshData& Meshes::get(int mi) {
    if (cache_[size_t(mi)]) return *cache_[size_t(mi)];
    auto md = std::make_unique<MeshData>();
    const auto& mesh = m_.meshes[size_t(mi)];
    if (mesh.primitives.empty()) ++skipped_.noPrimitives;
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        PrimData pd;
        if (!readPrimitive(mi, pi, pd, md->hasFeatures)) continue;
        md->triangles += pd.tris.size() / 3;
        md->prims.push_back(std::move(pd));
    }
    cache_[size_t(mi)] = std::move(md);
    return *cache_[size_t(mi)];
}

bool Meshes::readPrimitive(int mi, size_t pi, PrimData& pd, bool& hasFeatures) {
    const auto& prim = m_.meshes[size_t(mi)].primitives[pi];
    std::string where = "mesh " + std::to_string(mi) + " primitive " + std::to_string(pi);
    int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (isPointOrLine(mode)) {
        ++skipped_.pointLine;
        return false;
    }
    if (!isTriangles(mode)) {
        ++skipped_.unknownMode;
        return false;
    }
    auto posIt = prim.attributes.find("POSITION");
    if (posIt == prim.attributes.end()) {
        ++skipped_.noPosition;
        return false;
    }
    int pa = acc_.checkIndex(posIt->second, "POSITION", where + ", POSITION");
    if (m_.accessors[size_t(pa)].bufferView < 0 && !m_.accessors[size_t(pa)].sparse.isSparse &&
        (prim.extensions.count("KHR_draco_mesh_compression") || prim.extensions.count("EXT_meshopt_compression")))
        c_.fail("compressed primitive (KHR_draco_mesh_compression) without uncompressed data is not supported", where);
    pd.pos = &acc_.positions(pa, where + ", POSITION");
    pd.hint = hints_.of(prim.material);
    size_t nv = pd.pos->size();
    std::vector<uint32_t> idx;
    if (prim.indices >= 0) {
        int ia = acc_.checkIndex(prim.indices, "indices", where + ", indices");
        idx = acc_.indices(ia, nv, where + ", indices");
    } else {
        idx.resize(nv);
        std::iota(idx.begin(), idx.end(), 0u);
    }
    if (idx.size() < 3) {
        ++skipped_.tooFewVertices;
        return false;
    }
    pd.tris = triangleList(mode, idx);
    if (readFeatureIds(acc_, m_, prim, where, nv, pd.tris, pd.features, pd.propertyTable)) hasFeatures = true;
    pd.surfaces = readSurfaces(acc_, m_, prim, where, nv, pd.tris);
    pd.fileEdges = readFileEdges(c_, acc_, m_, prim, where, nv, pd.tris.size() / 3);
    return true;
}

}  // namespace vedute::models::gltf
