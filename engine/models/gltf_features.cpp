#include "models/gltf_features.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>

namespace vedute::models::gltf {

namespace {

// A property that is a string (not an array of strings).
bool isStringProperty(const tinygltf::Value& p) {
    return p.IsObject() && p.Has("stringOffsets") && !p.Has("arrayOffsets");
}

// The string property to name features by: one named like an id, else the
// first string property; empty when there is none.
std::string chosenProperty(const tinygltf::Value& props) {
    for (const char* pref : {"identificatie", "id", "gml_id", "name", "objectid", "identifier"})
        if (props.Has(pref) && isStringProperty(props.Get(pref))) return pref;
    for (const auto& k : props.Keys())
        if (isStringProperty(props.Get(k))) return k;
    return {};
}

// Bytes of one string offset of a stringOffsetType; 0 when unknown.
int offsetSize(const std::string& type) {
    return type == "UINT8" ? 1 : type == "UINT16" ? 2 : type == "UINT32" ? 4 : type == "UINT64" ? 8 : 0;
}

}  // namespace

bool readFeatureIds(const Accessors& acc, const tinygltf::Model& m, const tinygltf::Primitive& prim,
                    const std::string& where, size_t nv, const std::vector<uint32_t>& tris,
                    std::vector<uint32_t>& features, int& propertyTable) {
    auto fe = prim.extensions.find("EXT_mesh_features");
    if (fe == prim.extensions.end() || !fe->second.IsObject() || !fe->second.Get("featureIds").IsArray()) return false;
    const auto& ids = fe->second.Get("featureIds");
    for (size_t k = 0; k < ids.ArrayLen(); ++k) {
        const auto& f = ids.Get(int(k));
        if (!f.IsObject() || !f.Get("attribute").IsNumber()) continue;
        int attr = f.Get("attribute").GetNumberAsInt();
        auto at = prim.attributes.find("_FEATURE_ID_" + std::to_string(attr));
        if (at == prim.attributes.end()) continue;
        std::string fw = where + ", _FEATURE_ID_" + std::to_string(attr);
        int fa = acc.checkIndex(at->second, "_FEATURE_ID_" + std::to_string(attr), fw);
        const auto& a = m.accessors[size_t(fa)];
        if (a.type != TINYGLTF_TYPE_SCALAR || a.count != nv) continue;
        std::vector<double> fid = acc.decode<double>(fa, fw);
        double nullId = f.Get("nullFeatureId").IsNumber() ? f.Get("nullFeatureId").GetNumberAsDouble() : -1.0;
        features.resize(tris.size() / 3);
        for (size_t t = 0; t < features.size(); ++t) {
            double v = fid[tris[3 * t]];
            bool ok = std::isfinite(v) && v >= 0 && v < 4294967295.0 && v == std::floor(v) && v != nullId;
            features[t] = ok ? uint32_t(v) : kNoFeature;
        }
        propertyTable = f.Get("propertyTable").IsNumber() ? f.Get("propertyTable").GetNumberAsInt() : -1;
        return true;
    }
    return false;
}

void triangleRefs(const MeshData& md, std::vector<TriRef>& refs) {
    refs.clear();
    for (uint32_t p = 0; p < md.prims.size(); ++p) {
        const auto& pd = md.prims[p];
        for (uint32_t t = 0; t < pd.tris.size() / 3; ++t)
            refs.push_back({pd.features.empty() ? kNoFeature : pd.features[t], p, t});
    }
    if (md.hasFeatures)
        std::stable_sort(refs.begin(), refs.end(), [](const TriRef& a, const TriRef& b) { return a.feature < b.feature; });
}

std::string StringTable::get(uint64_t i) const {
    if (!values || i >= count) return {};
    auto off = [&](uint64_t k) {
        uint64_t v = 0;
        for (int b = 0; b < offsetSize; ++b) v |= uint64_t(offsets[k * uint64_t(offsetSize) + uint64_t(b)]) << (8 * b);
        return v;
    };
    uint64_t a = off(i), e = off(i + 1);
    if (a > e || e > valuesLen) return {};
    return std::string(reinterpret_cast<const char*>(values + a), size_t(e - a));
}

// Names of the features of an EXT_structural_metadata property table: its
// string property named like an id (or its first string property); empty
// when there is none or it cannot be read (names are a nicety, not an error).
const StringTable& PropertyTables::names(int table) {
    auto it = tables_.find(table);
    if (it != tables_.end()) return it->second;
    StringTable& names = tables_[table];
    auto ext = m_.extensions.find("EXT_structural_metadata");
    if (ext == m_.extensions.end() || !ext->second.IsObject()) return names;
    const auto& tables = ext->second.Get("propertyTables");
    if (!tables.IsArray() || table < 0 || size_t(table) >= tables.ArrayLen()) return names;
    const auto& t = tables.Get(table);
    if (!t.IsObject() || !t.Get("count").IsNumber() || !t.Get("properties").IsObject()) return names;
    double countD = t.Get("count").GetNumberAsDouble();
    if (!(countD >= 0 && countD < 4294967295.0)) return names;
    uint64_t count = uint64_t(countD);
    std::string chosen = chosenProperty(t.Get("properties"));
    if (chosen.empty()) return names;
    const auto& p = t.Get("properties").Get(chosen);
    if (!p.Get("values").IsNumber() || !p.Get("stringOffsets").IsNumber()) return names;
    int valuesView = p.Get("values").GetNumberAsInt();
    int offsetsView = p.Get("stringOffsets").GetNumberAsInt();
    int os = offsetSize(p.Get("stringOffsetType").IsString() ? p.Get("stringOffsetType").Get<std::string>() : "UINT32");
    if (os == 0) return names;
    try {
        std::string where = "EXT_structural_metadata property table " + std::to_string(table);
        if (valuesView < 0 || size_t(valuesView) >= m_.bufferViews.size()) return names;
        uint64_t valuesLen = m_.bufferViews[size_t(valuesView)].byteLength;
        names.values = acc_.checkedRange(valuesView, 0, 1, 1, valuesLen, "string values", where);
        names.offsets = acc_.checkedRange(offsetsView, 0, uint64_t(os), uint64_t(os), count + 1, "string offsets", where);
        names.valuesLen = valuesLen;
        names.count = count;
        names.offsetSize = os;
    } catch (const Error&) {
        names = StringTable();
    }
    return names;
}

std::string PropertyTables::featureName(const std::string& instance, const PrimData& pd, uint32_t feature) {
    std::string id = pd.propertyTable >= 0 ? names(pd.propertyTable).get(feature) : std::string();
    return !id.empty() ? id : instance + " feature " + std::to_string(feature);
}

size_t batchIdsAsFeatureIds(tinygltf::Model& m) {
    size_t converted = 0;
    for (auto& mesh : m.meshes)
        for (auto& prim : mesh.primitives) {
            if (prim.extensions.count("EXT_mesh_features")) continue;
            auto at = prim.attributes.find("_BATCHID");
            if (at == prim.attributes.end()) at = prim.attributes.find("BATCHID");
            if (at == prim.attributes.end()) continue;
            int n = 0;
            while (prim.attributes.count("_FEATURE_ID_" + std::to_string(n))) ++n;
            prim.attributes["_FEATURE_ID_" + std::to_string(n)] = at->second;
            tinygltf::Value::Object set;
            set["attribute"] = tinygltf::Value(n);
            tinygltf::Value::Object ext;
            ext["featureIds"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(set)});
            prim.extensions["EXT_mesh_features"] = tinygltf::Value(ext);
            ++converted;
        }
    return converted;
}

}  // namespace vedute::models::gltf
