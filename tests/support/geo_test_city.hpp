// A small box city for the geocentric tests (issue 15): four boxes of
// different heights, authored in a local east-north-up frame (metres, z up,
// footprint centred on the origin, ground at z = 0), written as a GLB either
// there or at an ECEF point: its vertices rotated into ECEF axes and the
// point given as the root node's translation (as PLATEAU does) or as
// CESIUM_RTC (as 3D Tiles content does).
#pragma once

#include "models/geo_frame.hpp"

#include <nlohmann/json.hpp>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace geo_test {

struct Box {
    glm::dvec3 lo, hi;  // local metres, z up
};

// Footprint x -30..30, y -20..20: its centre is the origin.
inline const std::vector<Box> kCity = {
    {{-30, -20, 0}, {-10, 0, 12}},
    {{-5, -20, 0}, {15, -5, 35}},
    {{18, 5, 0}, {30, 20, 60}},
    {{-30, 5, 0}, {-15, 20, 8}},
};

enum class Placement { Local, NodeTranslation, Rtc };

// East, north and up at a geodetic point, as ECEF directions (the columns);
// written out here rather than taken from the code under test.
inline glm::dmat3 enuAxes(double latDeg, double lonDeg) {
    const double d = 3.14159265358979323846 / 180.0, la = latDeg * d, lo = lonDeg * d;
    return glm::dmat3(glm::dvec3(-std::sin(lo), std::cos(lo), 0.0),
                      glm::dvec3(-std::sin(la) * std::cos(lo), -std::sin(la) * std::sin(lo), std::cos(la)),
                      glm::dvec3(std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la)));
}

// glTF is Y-up: a Z-up vector (x, y, z) is stored as (x, z, -y).
inline glm::dvec3 toYUp(const glm::dvec3& v) { return {v.x, v.z, -v.y}; }

// Corners of a box; index = x + 2y + 4z. Outward counter-clockwise triangles.
inline const std::vector<uint32_t> kBoxTriangles = {0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5, 0, 1, 5, 0, 5, 4,
                                                    2, 6, 7, 2, 7, 3, 0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6};

inline void appendBytes(std::string& bin, const void* p, size_t n) { bin.append(static_cast<const char*>(p), n); }

// The GLB of the city placed as asked (at the geodetic point unless Local).
// `localAxes` (Local only) turns the city in the file's Z-up axes first: a
// file that is not level.
inline std::string cityGlb(Placement placement, double latDeg = 0, double lonDeg = 0, double heightM = 0,
                           const glm::dmat3& localAxes = glm::dmat3(1.0)) {
    using nlohmann::json;
    const glm::dvec3 point = vedute::models::geodeticToEcef(latDeg, lonDeg, heightM);
    const glm::dmat3 rotate = placement == Placement::Local ? localAxes : enuAxes(latDeg, lonDeg);
    std::string bin;
    json accessors = json::array(), views = json::array(), meshes = json::array(), nodes = json::array();
    json root = {{"name", "city"}, {"children", json::array()}};
    if (placement == Placement::NodeTranslation) {
        const glm::dvec3 t = toYUp(point);
        root["translation"] = {t.x, t.y, t.z};
    }
    nodes.push_back(root);
    for (size_t b = 0; b < kCity.size(); ++b) {
        std::vector<float> pos;
        json lo = {1e30, 1e30, 1e30}, hi = {-1e30, -1e30, -1e30};
        for (int i = 0; i < 8; ++i) {
            glm::dvec3 p((i & 1) ? kCity[b].hi.x : kCity[b].lo.x, (i & 2) ? kCity[b].hi.y : kCity[b].lo.y,
                         (i & 4) ? kCity[b].hi.z : kCity[b].lo.z);
            const glm::dvec3 f = toYUp(rotate * p);
            for (int k = 0; k < 3; ++k) {
                pos.push_back(float(f[k]));
                lo[size_t(k)] = std::min(lo[size_t(k)].get<double>(), double(pos.back()));
                hi[size_t(k)] = std::max(hi[size_t(k)].get<double>(), double(pos.back()));
            }
        }
        const size_t posAt = bin.size();
        appendBytes(bin, pos.data(), pos.size() * 4);
        const size_t idxAt = bin.size();
        appendBytes(bin, kBoxTriangles.data(), kBoxTriangles.size() * 4);
        views.push_back({{"buffer", 0}, {"byteOffset", posAt}, {"byteLength", pos.size() * 4}});
        views.push_back({{"buffer", 0}, {"byteOffset", idxAt}, {"byteLength", kBoxTriangles.size() * 4}});
        accessors.push_back({{"bufferView", 2 * b}, {"componentType", 5126}, {"count", 8}, {"type", "VEC3"},
                             {"min", lo}, {"max", hi}});
        accessors.push_back(
            {{"bufferView", 2 * b + 1}, {"componentType", 5125}, {"count", kBoxTriangles.size()}, {"type", "SCALAR"}});
        meshes.push_back({{"primitives", json::array({{{"attributes", {{"POSITION", 2 * b}}}, {"indices", 2 * b + 1}}})}});
        nodes[0]["children"].push_back(b + 1);
        nodes.push_back({{"name", "box " + std::to_string(b)}, {"mesh", b}});
    }
    json doc = {{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"scenes", json::array({{{"nodes", {0}}}})},
                {"nodes", nodes}, {"meshes", meshes}, {"accessors", accessors}, {"bufferViews", views},
                {"buffers", json::array({{{"byteLength", bin.size()}}})}};
    if (placement == Placement::Rtc) {
        doc["extensionsUsed"] = {"CESIUM_RTC"};
        doc["extensions"] = {{"CESIUM_RTC", {{"center", {point.x, point.y, point.z}}}}};
    }
    std::string text = doc.dump();
    while (text.size() % 4) text += ' ';
    while (bin.size() % 4) bin += '\0';
    std::string glb;
    const uint32_t header[3] = {0x46546C67u, 2u, uint32_t(12 + 8 + text.size() + 8 + bin.size())};
    appendBytes(glb, header, sizeof header);
    const uint32_t jsonChunk[2] = {uint32_t(text.size()), 0x4E4F534Au};
    appendBytes(glb, jsonChunk, sizeof jsonChunk);
    glb += text;
    const uint32_t binChunk[2] = {uint32_t(bin.size()), 0x004E4942u};
    appendBytes(glb, binChunk, sizeof binChunk);
    glb += bin;
    return glb;
}

}  // namespace geo_test
