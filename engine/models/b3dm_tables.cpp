#include "models/b3dm_tables.hpp"

#include "core/json_checks.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace vedute::models::tiles10 {

namespace {

using ojson = nlohmann::ordered_json;

// A message safe to print: control and non-ASCII bytes as '?'.
std::string printable(const std::string& s) {
    std::string out = s;
    for (char& ch : out)
        if (uint8_t(ch) < 0x20 || uint8_t(ch) >= 0x7f) ch = '?';
    return out;
}

// The integer in `j` when it is one in [0, max].
std::optional<uint64_t> integerIn(const ojson& j, uint64_t max) {
    if (!j.is_number()) return std::nullopt;
    double v = j.get<double>();
    if (!(v >= 0 && v <= double(max) && v == std::floor(v))) return std::nullopt;
    return uint64_t(v);
}

bool isReference(const ojson& j) { return j.is_object() && j.contains("byteOffset"); }

// ref[key] when it is a string; else empty.
std::string stringOf(const ojson& ref, const char* key) {
    return ref.contains(key) && ref.at(key).is_string() ? ref.at(key).get<std::string>() : std::string();
}

// Bytes of a batch table componentType; 0 when unknown.
int componentBytes(const std::string& t) {
    if (t == "BYTE" || t == "UNSIGNED_BYTE") return 1;
    if (t == "SHORT" || t == "UNSIGNED_SHORT") return 2;
    if (t == "INT" || t == "UNSIGNED_INT" || t == "FLOAT") return 4;
    return t == "DOUBLE" ? 8 : 0;
}

int typeComponents(const std::string& t) {
    return t == "SCALAR" ? 1 : t == "VEC2" ? 2 : t == "VEC3" ? 3 : t == "VEC4" ? 4 : 0;
}

// One binary component as text (floats in their shortest exact form).
std::string componentText(const uint8_t* p, const std::string& type) {
    char buf[64];
    auto text = [&](auto v) { return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr); };
    if (type == "BYTE") return std::to_string(int8_t(p[0]));
    if (type == "UNSIGNED_BYTE") return std::to_string(p[0]);
    if (type == "SHORT" || type == "UNSIGNED_SHORT") {
        uint16_t u = uint16_t(p[0] | p[1] << 8);
        return type == "SHORT" ? std::to_string(int16_t(u)) : std::to_string(u);
    }
    if (type == "INT") return std::to_string(int32_t(readU32(p)));
    if (type == "UNSIGNED_INT") return std::to_string(readU32(p));
    if (type == "FLOAT") {
        float f;
        std::memcpy(&f, p, 4);
        return text(f);
    }
    double d;
    std::memcpy(&d, p, 8);
    return text(d);
}

// A property given as a binary reference: one value per batch id.
BatchProperty binaryProperty(const gltf::Ctx& c, const std::string& name, const ojson& ref, const Body& body,
                             uint32_t batchLength) {
    const std::string where = "batch table JSON, " + printable(name);
    const std::string ct = stringOf(ref, "componentType");
    const std::string type = stringOf(ref, "type");
    const int cb = componentBytes(ct), comps = typeComponents(type);
    if (!cb) c.fail("unknown componentType '" + printable(ct) + "'", where);
    if (!comps) c.fail("unknown type '" + printable(type) + "' (SCALAR, VEC2, VEC3 or VEC4)", where);
    const uint64_t elem = uint64_t(cb) * uint64_t(comps);
    const uint8_t* p = referenced(c, ref, body, elem * batchLength, where);
    BatchProperty prop{name, {}, false};
    prop.values.reserve(batchLength);
    for (uint64_t i = 0; i < batchLength; ++i) {
        std::string v = comps > 1 ? "[" : "";
        for (int k = 0; k < comps; ++k)
            v += (k ? "," : "") + componentText(p + i * elem + uint64_t(k * cb), ct);
        prop.values.push_back(comps > 1 ? v + "]" : v);
    }
    return prop;
}

// A property given as a JSON array; warns when its length is not the batch length.
BatchProperty arrayProperty(const std::string& name, const ojson& values, uint32_t batchLength,
                            std::vector<std::string>& warnings) {
    BatchProperty prop{name, {}, true};
    const size_t n = std::min<size_t>(values.size(), batchLength);
    prop.values.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        const ojson& v = values[i];
        prop.strings = prop.strings && v.is_string();
        prop.values.push_back(v.is_string() ? v.get<std::string>() : v.dump());
    }
    if (values.size() != batchLength)
        warnings.push_back("batch table property '" + printable(name) + "' has " + std::to_string(values.size()) +
                           " values for BATCH_LENGTH " + std::to_string(batchLength));
    return prop;
}

}  // namespace

const uint8_t* referenced(const gltf::Ctx& c, const ojson& ref, const Body& body, uint64_t bytes,
                          const std::string& where) {
    auto off = integerIn(ref.at("byteOffset"), UINT32_MAX);
    if (!off) c.fail("byteOffset must be a non-negative integer", where);
    if (*off > body.size || bytes > body.size - *off)
        c.fail(std::to_string(bytes) + " bytes at byteOffset " + std::to_string(*off) +
                   " run past the end of the binary body (" + std::to_string(body.size) + " bytes)",
               where);
    return body.data + *off;
}

// The name-like property to name objects by, or -1.
int nameProperty(const std::vector<BatchProperty>& props) {
    for (const char* pref : {"name", "id", "identificatie", "gml_id", "objectid", "identifier", "building_id"})
        for (size_t i = 0; i < props.size(); ++i)
            if (gltf::lower(props[i].name) == pref) return int(i);
    return -1;
}

std::string batchName(const std::vector<BatchProperty>& props, int named, uint32_t batch, const std::string& fallback) {
    std::string name;
    if (named >= 0 && batch < props[size_t(named)].values.size()) {
        const BatchProperty& p = props[size_t(named)];
        name = p.strings ? p.values[batch] : p.name + " " + p.values[batch];
    }
    return name.empty() ? fallback : name;
}

uint32_t readU32(const uint8_t* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

namespace {
std::string printableMagic(const uint8_t* p) {
    std::string s;
    for (int i = 0; i < 4; ++i) s += p[i] >= 0x20 && p[i] < 0x7f ? char(p[i]) : '?';
    return s;
}
}  // namespace

CommonHeader checkCommonHeader(const gltf::Ctx& c, const std::vector<uint8_t>& b, const char* magic,
                               uint32_t headerBytes, const char* const* fields) {
    if (b.size() < headerBytes)
        c.fail("truncated " + std::string(magic) + ": " + std::to_string(b.size()) + " bytes, the header needs " +
                   std::to_string(headerBytes),
               std::string("header, ") + fields[b.size() / 4]);
    if (std::memcmp(b.data(), magic, 4) != 0) {
        const std::string article = magic[0] == 'i' ? "an " : "a ";
        c.fail("not " + article + magic + " file (magic '" + printableMagic(b.data()) + "', expected '" + magic + "')",
               "header, magic");
    }
    CommonHeader h{readU32(b.data() + 4), readU32(b.data() + 8)};
    if (h.version != 1)
        c.fail("unsupported " + std::string(magic) + " version " + std::to_string(h.version) + " (only 1)",
               "header, version");
    if (h.byteLength != b.size())
        c.fail("the header says " + std::to_string(h.byteLength) + " bytes but the file has " + std::to_string(b.size()),
               "header, byteLength");
    return h;
}

ojson parseTableJson(const gltf::Ctx& c, const std::string& text, const std::string& where) {
    size_t end = text.size();
    while (end > 0 && (text[end - 1] == ' ' || text[end - 1] == '\0' || text[end - 1] == '\n' || text[end - 1] == '\r' ||
                       text[end - 1] == '\t'))
        --end;
    if (end == 0) return ojson::object();
    const std::string trimmed = text.substr(0, end);
    json_checks::checkJsonDepth(trimmed, c.file, 64, where);
    ojson j;
    try {
        j = ojson::parse(trimmed);
    } catch (const ojson::exception& e) {
        std::string what = e.what();
        auto pos = what.find("parse error");
        c.fail("malformed JSON: " + printable(pos != std::string::npos ? what.substr(pos) : what), where);
    }
    if (!j.is_object()) c.fail(std::string("expected a JSON object, got ") + j.type_name(), where);
    return j;
}

std::optional<uint32_t> globalU32(const gltf::Ctx& c, const ojson& table, const Body& body, const char* key,
                                  uint32_t max) {
    if (!table.contains(key)) return std::nullopt;
    const ojson& v = table.at(key);
    const std::string where = std::string("feature table JSON, ") + key;
    uint64_t value = 0;
    if (isReference(v)) {
        value = readU32(referenced(c, v, body, 4, where));
    } else if (auto n = integerIn(v, UINT32_MAX)) {
        value = *n;
    } else {
        c.fail("must be a non-negative integer or a binary reference {\"byteOffset\": n}", where);
    }
    if (value > max) c.fail(std::to_string(value) + " is too large (at most " + std::to_string(max) + ")", where);
    return uint32_t(value);
}

std::optional<glm::dvec3> globalVec3(const gltf::Ctx& c, const ojson& table, const Body& body, const char* key) {
    if (!table.contains(key)) return std::nullopt;
    const ojson& v = table.at(key);
    const std::string where = std::string("feature table JSON, ") + key;
    glm::dvec3 out;
    if (isReference(v)) {
        const uint8_t* p = referenced(c, v, body, 12, where);
        for (int k = 0; k < 3; ++k) {
            float f;
            std::memcpy(&f, p + 4 * k, 4);
            out[k] = double(f);
        }
    } else {
        if (!v.is_array() || v.size() != 3) c.fail("must be an array of 3 numbers or a binary reference", where);
        for (int k = 0; k < 3; ++k) {
            if (!v[size_t(k)].is_number()) c.fail("must be an array of 3 numbers or a binary reference", where);
            out[k] = v[size_t(k)].get<double>();
        }
    }
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(out[k]) || std::abs(out[k]) > gltf::kMaxCoordinate)
            c.fail("not finite, or beyond " + std::to_string(gltf::kMaxCoordinate), where);
    return out;
}

std::vector<BatchProperty> batchProperties(const gltf::Ctx& c, const ojson& table, const Body& body,
                                           uint32_t batchLength, std::vector<std::string>& warnings) {
    std::vector<BatchProperty> props;
    for (auto it = table.begin(); it != table.end(); ++it) {
        const std::string& key = it.key();
        if (key == "extras") continue;
        if (key == "extensions") {
            warnings.push_back("batch table extensions skipped (not supported, e.g. 3DTILES_batch_table_hierarchy)");
        } else if (it->is_array()) {
            props.push_back(arrayProperty(key, *it, batchLength, warnings));
        } else if (isReference(*it)) {
            props.push_back(binaryProperty(c, key, *it, body, batchLength));
        } else {
            warnings.push_back("batch table property '" + printable(key) +
                               "' is neither an array nor a binary reference: skipped");
        }
    }
    return props;
}

void applyBatchTable(const std::vector<BatchProperty>& props, uint32_t batchLength, LoadedModel& model) {
    const int named = nameProperty(props);
    ObjectAttributes fresh;
    uint64_t beyond = 0;
    const size_t objects = model.objectNames.size();
    for (size_t o = 0; o < objects; ++o) {
        fresh.beginObject();
        std::optional<uint32_t> batch;
        for (const auto& e : model.attributes.of(o)) {
            if (e.key != "feature id") {
                fresh.add(e.key, e.value);
                continue;
            }
            fresh.add("batch id", e.value);
            uint32_t id = 0;
            auto r = std::from_chars(e.value.data(), e.value.data() + e.value.size(), id);
            if (r.ec == std::errc()) batch = id;
        }
        if (!batch) continue;
        if (*batch >= batchLength) ++beyond;
        for (const auto& p : props)
            if (*batch < p.values.size()) fresh.add(p.name, p.values[*batch]);
        model.objectNames[o] = batchName(props, named, *batch, "batch " + std::to_string(*batch));
    }
    fresh.shrink();
    model.attributes = std::move(fresh);
    if (beyond)
        model.warnings.push_back(std::to_string(beyond) + " objects with a batch id beyond BATCH_LENGTH " +
                                 std::to_string(batchLength) + " (no batch table row)");
}

// The next `len` bytes from `at`, checked to end within the file.
Body section(const gltf::Ctx& c, const std::vector<uint8_t>& b, uint64_t& at, uint32_t len,
                      const char* what, const char* field) {
    if (len > b.size() - at)
        c.fail(std::string(what) + " of " + std::to_string(len) + " bytes at byte " + std::to_string(at) +
                   " runs past the end of the file (" + std::to_string(b.size()) + " bytes)",
               std::string("header, ") + field);
    Body body{b.data() + at, len};
    at += len;
    return body;
}

std::string bodyText(const Body& body) { return std::string(reinterpret_cast<const char*>(body.data), body.size); }

// The RTC centre as the glTF's CESIUM_RTC (added to one it has already).
void addRtcCenter(tinygltf::Model& m, glm::dvec3 centre, std::vector<std::string>& warnings) {
    auto old = m.extensions.find("CESIUM_RTC");
    if (old != m.extensions.end() && old->second.IsObject() && old->second.Get("center").IsArray() &&
        old->second.Get("center").ArrayLen() == 3) {
        bool numbers = true;
        glm::dvec3 own;
        for (int k = 0; k < 3; ++k) {
            const auto& v = old->second.Get("center").Get(k);
            numbers = numbers && v.IsNumber() && std::isfinite(v.GetNumberAsDouble());
            own[k] = numbers ? v.GetNumberAsDouble() : 0.0;
        }
        if (numbers) {
            centre += own;
            warnings.push_back("the GLB's CESIUM_RTC and the feature table's RTC_CENTER both applied");
        }
    }
    tinygltf::Value::Array c;
    for (int k = 0; k < 3; ++k) c.push_back(tinygltf::Value(centre[k]));
    tinygltf::Value::Object ext;
    ext["center"] = tinygltf::Value(c);
    m.extensions["CESIUM_RTC"] = tinygltf::Value(ext);
}

}  // namespace vedute::models::tiles10
