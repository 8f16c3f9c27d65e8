#include "models/gltf_accessors.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

namespace vedute::models::gltf {

namespace {

// One component of type T; normalized integers map to [0, 1] or [-1, 1]
// (the most negative value clamps to -1, as the spec says).
template <class T>
double component(const uint8_t* p, bool normalized) {
    T v;
    std::memcpy(&v, p, sizeof v);
    if (!normalized || std::is_floating_point_v<T>) return double(v);
    return std::max(double(v) / double(std::numeric_limits<T>::max()), -1.0);
}

double readComponent(const uint8_t* p, int ct, bool normalized) {
    switch (ct) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return component<int8_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return component<uint8_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_SHORT: return component<int16_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return component<uint16_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_INT: return component<int32_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return component<uint32_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return component<float>(p, false);
        default: return 0.0;
    }
}

bool isUnsignedInteger(int ct) {
    return ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
           ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

}  // namespace

int componentSize(int ct) {
    switch (ct) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

const char* componentName(int ct) {
    switch (ct) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "byte";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "unsigned byte";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "short";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "unsigned short";
        case TINYGLTF_COMPONENT_TYPE_INT: return "int";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "unsigned int";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "float";
        default: return "unknown";
    }
}

int typeComponents(int t) {
    switch (t) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT2: return 4;
        case TINYGLTF_TYPE_MAT3: return 9;
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;
    }
}

const char* typeName(int t) {
    switch (t) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "unknown";
    }
}

std::string accWhere(int acc) { return "accessor " + std::to_string(acc); }

const uint8_t* Accessors::checkedRange(int viewIdx, uint64_t offset, uint64_t stride, uint64_t elem, uint64_t count,
                                       const std::string& what, const std::string& where) const {
    if (viewIdx < 0 || size_t(viewIdx) >= m_.bufferViews.size())
        c_.fail(what + " refers to buffer view " + std::to_string(viewIdx) + ", which does not exist", where);
    const auto& v = m_.bufferViews[size_t(viewIdx)];
    std::string vname = "buffer view " + std::to_string(viewIdx);
    if (v.buffer < 0 || size_t(v.buffer) >= m_.buffers.size())
        c_.fail(vname + " refers to buffer " + std::to_string(v.buffer) + ", which does not exist", where);
    const auto& b = m_.buffers[size_t(v.buffer)];
    uint64_t viewEnd;
    if (__builtin_add_overflow(uint64_t(v.byteOffset), uint64_t(v.byteLength), &viewEnd) || viewEnd > b.data.size())
        c_.fail(vname + " reads past the end of buffer " + std::to_string(v.buffer) + ": needs " +
                    std::to_string(v.byteOffset) + "+" + std::to_string(v.byteLength) + " bytes, the buffer has " +
                    std::to_string(b.data.size()),
                where);
    if (count > 0) {
        uint64_t span, need;
        if (__builtin_mul_overflow(count - 1, stride, &span) || __builtin_add_overflow(span, elem, &need) ||
            __builtin_add_overflow(need, offset, &need) || need > v.byteLength)
            c_.fail(what + " reads past the end of " + vname + ": " + std::to_string(count) + " elements of " +
                        std::to_string(elem) + " bytes (stride " + std::to_string(stride) + ") from byte " +
                        std::to_string(offset) + ", the view has " + std::to_string(v.byteLength) + " bytes",
                    where);
    } else if (offset > v.byteLength) {
        c_.fail(what + " starts past the end of " + vname, where);
    }
    return b.data.data() + v.byteOffset + offset;
}

template <class T>
std::vector<T> Accessors::decode(int ai, const std::string& where) const {
    const auto& a = m_.accessors[size_t(ai)];
    std::string what = accWhere(ai);
    int cs = componentSize(a.componentType);
    int nc = typeComponents(a.type);
    if (cs == 0) c_.fail(what + " has an invalid component type " + std::to_string(a.componentType), where);
    if (nc == 0) c_.fail(what + " has an invalid type", where);
    if (a.type == TINYGLTF_TYPE_MAT2 || a.type == TINYGLTF_TYPE_MAT3 || a.type == TINYGLTF_TYPE_MAT4)
        c_.fail(what + " is a matrix accessor, not expected here", where);
    uint64_t elem = uint64_t(cs) * uint64_t(nc);
    std::vector<T> out;
    decodeDense(ai, elem, out, where);
    if (a.sparse.isSparse) applySparse(ai, elem, out, where);
    return out;
}

// The values from the buffer view (zeros when there is none).
template <class T>
void Accessors::decodeDense(int ai, uint64_t elem, std::vector<T>& out, const std::string& where) const {
    const auto& a = m_.accessors[size_t(ai)];
    std::string what = accWhere(ai);
    const int cs = componentSize(a.componentType), nc = typeComponents(a.type);
    const uint64_t count = a.count;
    if (a.bufferView < 0) {
        if (count > kMaxUnbackedCount)
            c_.fail(what + " has no buffer view and an absurd count of " + std::to_string(count), where);
        out.assign(size_t(count * uint64_t(nc)), T(0));
        return;
    }
    if (size_t(a.bufferView) >= m_.bufferViews.size())
        c_.fail(what + " refers to buffer view " + std::to_string(a.bufferView) + ", which does not exist", where);
    const auto& view = m_.bufferViews[size_t(a.bufferView)];
    uint64_t stride = view.byteStride ? uint64_t(view.byteStride) : elem;
    if (stride < elem)
        c_.fail("buffer view " + std::to_string(a.bufferView) + " has byteStride " + std::to_string(stride) +
                    ", smaller than one element of " + what + " (" + std::to_string(elem) + " bytes)",
                where);
    const uint8_t* p = checkedRange(a.bufferView, a.byteOffset, stride, elem, count, what, where);
    out.resize(size_t(count * uint64_t(nc)));
    for (uint64_t i = 0; i < count; ++i)
        for (int k = 0; k < nc; ++k)
            out[size_t(i * uint64_t(nc) + uint64_t(k))] =
                T(readComponent(p + i * stride + uint64_t(k * cs), a.componentType, a.normalized));
}

// Sparse substitution: the listed elements replaced, indices checked.
template <class T>
void Accessors::applySparse(int ai, uint64_t elem, std::vector<T>& out, const std::string& where) const {
    const auto& a = m_.accessors[size_t(ai)];
    const auto& s = a.sparse;
    const int cs = componentSize(a.componentType), nc = typeComponents(a.type);
    const uint64_t count = a.count;
    std::string sw = accWhere(ai) + " sparse";
    if (s.count < 0 || uint64_t(s.count) > count)
        c_.fail(sw + " count " + std::to_string(s.count) + " exceeds the accessor count " + std::to_string(count), where);
    if (s.indices.byteOffset < 0 || s.values.byteOffset < 0) c_.fail(sw + " has a negative byteOffset", where);
    int ics = componentSize(s.indices.componentType);
    if (!isUnsignedInteger(s.indices.componentType))
        c_.fail(sw + " indices have component type " + componentName(s.indices.componentType) +
                    " (expected an unsigned integer type)",
                where);
    uint64_t n = uint64_t(s.count);
    const uint8_t* ip = checkedRange(s.indices.bufferView, uint64_t(s.indices.byteOffset), uint64_t(ics),
                                     uint64_t(ics), n, sw + " indices", where);
    const uint8_t* vp =
        checkedRange(s.values.bufferView, uint64_t(s.values.byteOffset), elem, elem, n, sw + " values", where);
    for (uint64_t i = 0; i < n; ++i) {
        uint64_t idx = uint64_t(readComponent(ip + i * uint64_t(ics), s.indices.componentType, false));
        if (idx >= count)
            c_.fail(sw + " index " + std::to_string(idx) + " out of range (the accessor has " +
                        std::to_string(count) + " elements)",
                    where);
        for (int k = 0; k < nc; ++k)
            out[size_t(idx * uint64_t(nc) + uint64_t(k))] =
                T(readComponent(vp + i * elem + uint64_t(k * cs), a.componentType, a.normalized));
    }
}

template std::vector<float> Accessors::decode<float>(int, const std::string&) const;
template std::vector<double> Accessors::decode<double>(int, const std::string&) const;
template std::vector<uint32_t> Accessors::decode<uint32_t>(int, const std::string&) const;

int Accessors::checkIndex(int ai, const std::string& what, const std::string& where) const {
    if (ai < 0 || size_t(ai) >= m_.accessors.size())
        c_.fail(what + " refers to accessor " + std::to_string(ai) + ", which does not exist", where);
    return ai;
}

const std::vector<glm::vec3>& Accessors::positions(int ai, const std::string& where) {
    auto it = posCache_.find(ai);
    if (it != posCache_.end()) return it->second;
    const auto& a = m_.accessors[size_t(ai)];
    if (a.type != TINYGLTF_TYPE_VEC3)
        c_.fail("POSITION " + accWhere(ai) + " is " + typeName(a.type) + ", expected VEC3", where);
    int ct = a.componentType;
    if (ct != TINYGLTF_COMPONENT_TYPE_FLOAT && ct != TINYGLTF_COMPONENT_TYPE_BYTE &&
        ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_SHORT &&
        ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
        c_.fail("POSITION " + accWhere(ai) + " has component type " + componentName(ct) +
                    " (expected float, or 8/16-bit integers as in KHR_mesh_quantization)",
                where);
    std::vector<float> flat = decode<float>(ai, where);
    std::vector<glm::vec3> pos(flat.size() / 3);
    for (size_t i = 0; i < pos.size(); ++i) {
        pos[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
        if (!std::isfinite(pos[i].x) || !std::isfinite(pos[i].y) || !std::isfinite(pos[i].z))
            c_.fail("POSITION " + accWhere(ai) + " vertex " + std::to_string(i) + " is NaN or infinite", where);
    }
    return posCache_.emplace(ai, std::move(pos)).first->second;
}

std::vector<uint32_t> Accessors::indices(int ai, size_t vertexCount, const std::string& where) const {
    const auto& a = m_.accessors[size_t(ai)];
    if (a.type != TINYGLTF_TYPE_SCALAR)
        c_.fail("indices " + accWhere(ai) + " is " + typeName(a.type) + ", expected SCALAR", where);
    if (!isUnsignedInteger(a.componentType))
        c_.fail("indices " + accWhere(ai) + " has component type " + componentName(a.componentType) +
                    " (expected unsigned byte, short or int)",
                where);
    if (a.normalized) c_.fail("indices " + accWhere(ai) + " must not be normalized", where);
    std::vector<uint32_t> idx = decode<uint32_t>(ai, where);
    for (size_t i = 0; i < idx.size(); ++i)
        if (idx[i] >= vertexCount)
            c_.fail("index " + std::to_string(idx[i]) + " out of range: POSITION has " +
                        std::to_string(vertexCount) + " vertices (element " + std::to_string(i) + " of " +
                        accWhere(ai) + ")",
                    where);
    return idx;
}

}  // namespace vedute::models::gltf
