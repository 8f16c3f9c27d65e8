#include "models/gltf_properties.hpp"

#include "core/error.hpp"
#include "models/gltf_common.hpp"
#include "models/gltf_value_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace vedute::models::gltf {

namespace {

using Json = nlohmann::ordered_json;

constexpr uint64_t kMaxArrayLength = 1u << 16;  // elements of one variable-length array value
constexpr uint64_t kShownElements = 1024;       // of an array value read; the rest is "..."
// Elements read for one model at most: instancing can make millions of
// objects share one feature's long array; past this, values are unreadable.
constexpr uint64_t kMaxElementReads = uint64_t(1) << 26;
constexpr uint64_t kMaxStringBytes = uint64_t(256) << 20;  // string bytes copied per model, all values together

std::string stringOf(const tinygltf::Value& v, const std::string& fallback = {}) {
    return v.IsString() ? v.Get<std::string>() : fallback;
}

int componentsOf(const std::string& type) {
    if (type == "SCALAR" || type == "STRING" || type == "BOOLEAN" || type == "ENUM") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4" || type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    if (type == "MAT4") return 16;
    return 0;
}

int bytesOf(const std::string& componentType) {
    if (componentType == "INT8" || componentType == "UINT8") return 1;
    if (componentType == "INT16" || componentType == "UINT16") return 2;
    if (componentType == "INT32" || componentType == "UINT32" || componentType == "FLOAT32") return 4;
    if (componentType == "INT64" || componentType == "UINT64" || componentType == "FLOAT64") return 8;
    return 0;
}

// Little-endian unsigned integer `index` of `bytes` bytes in `s`.
bool readUnsigned(const uint8_t* data, uint64_t size, uint64_t index, int bytes, uint64_t& out) {
    if (!data || bytes <= 0 || index >= size / uint64_t(bytes)) return false;
    out = 0;
    for (int b = 0; b < bytes; ++b) out |= uint64_t(data[index * uint64_t(bytes) + uint64_t(b)]) << (8 * b);
    return true;
}

// A component of `raw` bits read as `type`, as JSON: integers exact, floats shortest.
Json rawNumber(const std::string& type, uint64_t raw, int bytes) {
    if (type == "FLOAT32") {
        float f;
        const auto bits = uint32_t(raw);
        std::memcpy(&f, &bits, sizeof f);
        return shortestFloat(f);
    }
    if (type == "FLOAT64") {
        double d;
        std::memcpy(&d, &raw, sizeof d);
        return d;
    }
    if (type[0] == 'U') return raw;
    const int shift = 64 - 8 * bytes;  // sign-extend
    return int64_t(raw << shift) >> shift;
}

// The largest value of an integer component type, for normalization.
double maxOf(const std::string& type, int bytes) {
    const int bits = 8 * bytes - (type[0] == 'U' ? 0 : 1);
    return bits >= 64 ? double(std::numeric_limits<uint64_t>::max()) : double((uint64_t(1) << bits) - 1);
}

// offset or scale for component c of element k: a number, or an array per
// component, per element, or per element and component.
double pickFactor(const Json& j, bool array, int components, uint64_t k, int c, double fallback) {
    const Json* v = &j;
    if (v->is_array() && array) v = k < v->size() ? &(*v)[k] : nullptr;
    if (v && v->is_array() && components > 1) v = size_t(c) < v->size() ? &(*v)[size_t(c)] : nullptr;
    return v && v->is_number() ? v->get<double>() : fallback;
}

}  // namespace

FeatureProperties::Span FeatureProperties::view(const tinygltf::Value& prop, const char* key,
                                                const std::string& where) const {
    const tinygltf::Value& v = member(prop, key);
    if (!v.IsInt()) throw Error(std::string(key) + " is not a buffer view index");
    const int idx = v.Get<int>();
    if (idx < 0 || size_t(idx) >= m_.bufferViews.size()) throw Error(std::string(key) + " names no buffer view");
    const uint64_t len = m_.bufferViews[size_t(idx)].byteLength;
    return {acc_.checkedRange(idx, 0, 1, 1, len, key, where), len};
}

bool FeatureProperties::column(const tinygltf::Value& schema, const tinygltf::Value& def,
                               const tinygltf::Value& prop, Column& col) const {
    col.type = stringOf(member(def, "type"));
    col.components = componentsOf(col.type);
    if (col.components == 0) return false;
    if (col.type == "ENUM") {
        const tinygltf::Value& en = member(member(schema, "enums"), stringOf(member(def, "enumType")).c_str());
        col.componentType = stringOf(member(en, "valueType"), "UINT16");
        const tinygltf::Value& values = member(en, "values");
        for (size_t i = 0; i < values.ArrayLen(); ++i) {
            const tinygltf::Value& e = values.Get(int(i));
            const double v = member(e, "value").IsNumber() ? member(e, "value").GetNumberAsDouble() : 0.5;
            if (std::fabs(v) < 9.0e15 && v == std::floor(v))  // a whole number an int64 holds exactly
                col.enumNames[int64_t(v)] = stringOf(member(e, "name"));
        }
    } else if (col.type != "STRING" && col.type != "BOOLEAN") {
        col.componentType = stringOf(member(def, "componentType"));
    }
    col.componentBytes = bytesOf(col.componentType);
    if (!col.componentType.empty() && col.componentBytes == 0) return false;
    if (col.componentType.empty() && col.type != "STRING" && col.type != "BOOLEAN") return false;
    col.array = member(def, "array").IsBool() && member(def, "array").Get<bool>();
    if (col.array && member(def, "count").IsNumber()) {
        const double n = member(def, "count").GetNumberAsDouble();
        if (!(n >= 1 && n <= double(kMaxArrayLength))) return false;
        col.count = uint64_t(n);
    }
    col.normalized = member(def, "normalized").IsBool() && member(def, "normalized").Get<bool>() &&
                     col.componentType.rfind("FLOAT", 0) != 0 && col.type != "ENUM";
    auto override = [&](const char* key) {
        return toJson(member(prop, key).Type() != tinygltf::NULL_TYPE ? member(prop, key) : member(def, key));
    };
    col.offset = override("offset");
    col.scale = override("scale");
    col.noData = toJson(member(def, "noData"));
    col.defaultValue = toJson(member(def, "default"));
    const std::string where = "EXT_structural_metadata property " + col.name;
    try {
        col.values = view(prop, "values", where);
        if (col.array && col.count == 0) {
            col.arrayOffsets = view(prop, "arrayOffsets", where);
            col.arrayOffsetBytes = bytesOf(stringOf(member(prop, "arrayOffsetType"), "UINT32"));
        }
        if (col.type == "STRING") {
            col.stringOffsets = view(prop, "stringOffsets", where);
            col.stringOffsetBytes = bytesOf(stringOf(member(prop, "stringOffsetType"), "UINT32"));
        }
    } catch (const Error&) {
        return false;
    }
    return col.arrayOffsetBytes > 0 && col.stringOffsetBytes > 0;
}

const FeatureProperties::Table& FeatureProperties::table(int index) {
    if (auto it = tables_.find(index); it != tables_.end()) return it->second;
    Table& t = tables_[index];
    auto ext = m_.extensions.find("EXT_structural_metadata");
    if (ext == m_.extensions.end()) return t;
    const tinygltf::Value& tables = member(ext->second, "propertyTables");
    if (index < 0 || size_t(index) >= tables.ArrayLen()) return t;
    const tinygltf::Value& tv = tables.Get(index);
    const std::string className = stringOf(member(tv, "class"));
    t.name = stringOf(member(tv, "name"), className);
    if (member(tv, "count").IsNumber() && member(tv, "count").GetNumberAsDouble() >= 0)
        t.count = uint64_t(std::min(member(tv, "count").GetNumberAsDouble(), 4294967295.0));
    const tinygltf::Value& schema = member(ext->second, "schema");
    const tinygltf::Value& defs = member(member(member(schema, "classes"), className.c_str()), "properties");
    const tinygltf::Value& props = member(tv, "properties");
    for (const std::string& key : props.Keys()) {
        Column col;
        col.name = key;
        if (column(schema, member(defs, key.c_str()), member(props, key.c_str()), col)) t.columns.push_back(std::move(col));
        else ++unreadable_;
    }
    return t;
}

bool FeatureProperties::number(const Column& col, uint64_t index, uint64_t k, int c, Json& out) const {
    uint64_t raw;
    if (!readUnsigned(col.values.data, col.values.size, index, col.componentBytes, raw)) return false;
    out = rawNumber(col.componentType, raw, col.componentBytes);
    if (k == std::numeric_limits<uint64_t>::max()) return true;  // raw, for noData
    const bool isFloat = col.componentType.rfind("FLOAT", 0) == 0;
    if (!col.normalized && !isFloat) return true;
    double v = out.get<double>();
    if (col.normalized) v = std::max(v / maxOf(col.componentType, col.componentBytes), -1.0);
    if (col.offset.is_null() && col.scale.is_null()) {
        if (col.normalized) out = v;
        return true;
    }
    out = v * pickFactor(col.scale, col.array, col.components, k, c, 1.0) +
          pickFactor(col.offset, col.array, col.components, k, c, 0.0);
    return true;
}

// Element `e` of the column (the k-th of its array; max: raw, for noData).
bool FeatureProperties::element(const Column& col, uint64_t e, uint64_t k, Json& out) const {
    if (col.type == "BOOLEAN") {
        if (!col.values.data || e / 8 >= col.values.size) return false;
        out = ((col.values.data[e / 8] >> (e % 8)) & 1) != 0;
        return true;
    }
    if (col.type == "STRING") {
        uint64_t a, b;
        if (!readUnsigned(col.stringOffsets.data, col.stringOffsets.size, e, col.stringOffsetBytes, a) ||
            !readUnsigned(col.stringOffsets.data, col.stringOffsets.size, e + 1, col.stringOffsetBytes, b) || a > b ||
            b > col.values.size)
            return false;
        // Cut here, not only when stored: offsets may name the whole view
        // for every element (a small file, gigabytes of copies).
        const uint64_t n = std::min<uint64_t>(b - a, ObjectAttributes::kMaxValueBytes + 1);
        if (bytesCopied_ + n > kMaxStringBytes) return false;
        bytesCopied_ += n;
        out = std::string(reinterpret_cast<const char*>(col.values.data + a), size_t(n));
        return true;
    }
    if (col.components == 1) {
        if (!number(col, e, k, 0, out)) return false;
        if (col.type == "ENUM") {  // by name, raw too: an enum's noData is a name
            const auto it = col.enumNames.find(out.get<int64_t>());
            if (it != col.enumNames.end()) out = it->second;
        }
        return true;
    }
    out = Json::array();
    for (int c = 0; c < col.components; ++c) {
        Json n;
        if (!number(col, e * uint64_t(col.components) + uint64_t(c), k, c, n)) return false;
        out.push_back(std::move(n));
    }
    return true;
}

bool FeatureProperties::value(const Column& col, uint64_t row, Json& out) const {
    const bool checkNoData = !col.noData.is_null();
    auto read = [&](bool raw, Json& v) {
        if (!col.array) {
            if (reads_ >= kMaxElementReads) return false;
            ++reads_;
            return element(col, row, raw ? std::numeric_limits<uint64_t>::max() : 0, v);
        }
        uint64_t first = row * col.count, n = col.count;
        if (col.count == 0) {
            uint64_t end;
            if (!readUnsigned(col.arrayOffsets.data, col.arrayOffsets.size, row, col.arrayOffsetBytes, first) ||
                !readUnsigned(col.arrayOffsets.data, col.arrayOffsets.size, row + 1, col.arrayOffsetBytes, end) ||
                end < first || end - first > kMaxArrayLength)
                return false;
            n = end - first;
        }
        v = Json::array();
        for (uint64_t k = 0; k < std::min(n, kShownElements); ++k) {
            Json el;
            if (reads_ >= kMaxElementReads) return false;
            ++reads_;
            if (!element(col, first + k, raw ? std::numeric_limits<uint64_t>::max() : k, el)) return false;
            v.push_back(std::move(el));
        }
        if (n > kShownElements) v.push_back("...");
        return true;
    };
    if (checkNoData) {
        Json raw;
        if (!read(true, raw)) return false;
        if (raw == col.noData) {
            out = col.defaultValue.is_null() ? Json("(no data)") : col.defaultValue;
            return true;
        }
    }
    return read(false, out);
}

// A node's extras as entries, made once per node: an instanced node's
// objects (up to millions) share them.
const std::vector<std::pair<std::string, std::string>>& FeatureProperties::extrasOf(int node) {
    const auto found = extras_.find(node);
    if (found != extras_.end()) return found->second;
    std::vector<std::pair<std::string, std::string>>& entries = extras_[node];
    const Json extras = toJson(m_.nodes[size_t(node)].extras);
    if (extras.is_object())
        for (auto it = extras.begin(); it != extras.end(); ++it) entries.emplace_back("extras." + it.key(), jsonText(it.value()));
    else if (!extras.is_null())
        entries.emplace_back("extras", jsonText(extras));
    return entries;
}

void FeatureProperties::append(const Instance& in, uint32_t feature, int tableIndex, ObjectAttributes& out) {
    out.beginObject();
    if (in.node >= 0 && size_t(in.node) < m_.nodes.size()) {
        const tinygltf::Node& node = m_.nodes[size_t(in.node)];
        if (!node.name.empty()) out.add("node", node.name);
        for (const auto& [key, text] : extrasOf(in.node)) out.add(key, text);
    }
    if (in.mesh >= 0 && size_t(in.mesh) < m_.meshes.size() && !m_.meshes[size_t(in.mesh)].name.empty())
        out.add("mesh", m_.meshes[size_t(in.mesh)].name);
    if (feature == kNoFeature) return;
    out.add("feature id", std::to_string(feature));
    if (tableIndex < 0) return;
    const Table& t = table(tableIndex);
    if (!t.name.empty()) out.add("property table", t.name);
    for (const Column& col : t.columns) {
        Json v;
        if (feature < t.count && value(col, feature, v)) {
            out.add(col.name, jsonText(v));
        } else {
            out.add(col.name, "(unreadable)");
            ++unreadable_;
        }
    }
}

}  // namespace vedute::models::gltf
