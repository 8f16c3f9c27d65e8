#include "models/gltf_frame.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

#include <cmath>

namespace vedute::models::gltf {

namespace {

// Whether the asset says it is Z-up; `why` says how.
bool assetSaysZUp(const tinygltf::Model& m, std::string& why) {
    bool zUp = false;
    const auto& ex = m.asset.extras;
    if (ex.IsObject())
        for (const char* k : {"upAxis", "up_axis", "up", "upaxis"}) {
            if (!ex.Get(k).IsString()) continue;
            std::string v = lower(ex.Get(k).Get<std::string>());
            if (v == "z" || v == "+z" || v == "z_up" || v == "z-up") {
                zUp = true;
                why = std::string("asset.extras.") + k + " says Z";
            }
        }
    if (lower(m.asset.generator).find("cityjson2gltf") != std::string::npos) {
        zUp = true;
        why = "its generator '" + m.asset.generator + "' writes Z-up coordinates";
    }
    return zUp;
}

// The root-level CESIUM_RTC centre, if any, added after `frame`.
void applyRtc(const Ctx& c, const tinygltf::Model& m, glm::dmat4& frame) {
    auto rtc = m.extensions.find("CESIUM_RTC");
    if (rtc == m.extensions.end() || !rtc->second.IsObject() || !rtc->second.Get("center").IsArray() ||
        rtc->second.Get("center").ArrayLen() != 3)
        return;
    glm::dvec3 centre;
    for (int k = 0; k < 3; ++k) {
        const auto& v = rtc->second.Get("center").Get(k);
        if (!v.IsNumber() || !std::isfinite(v.GetNumberAsDouble())) c.fail("center is not 3 numbers", "CESIUM_RTC");
        centre[k] = v.GetNumberAsDouble();
    }
    frame = glm::translate(glm::dmat4(1.0), centre) * frame;
}

// The shortest rotation taking the unit vector `u` to +Z (Rodrigues, with
// no trigonometry: u = +Y gives exactly the Y-up to Z-up matrix below).
glm::dmat4 rotationToZ(const glm::dvec3& u) {
    const glm::dvec3 z(0.0, 0.0, 1.0);
    const double c = glm::dot(u, z);
    if (c < -1.0 + 1e-12)  // upside down: half a turn about x
        return glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, -1, 0, 0), glm::dvec4(0, 0, -1, 0), glm::dvec4(0, 0, 0, 1));
    const glm::dvec3 v = glm::cross(u, z);
    // R = I + [v]x + [v]x^2 / (1 + c); glm matrices are column-major.
    const glm::dmat3 k(glm::dvec3(0.0, v.z, -v.y), glm::dvec3(-v.z, 0.0, v.x), glm::dvec3(v.y, -v.x, 0.0));
    return glm::dmat4(glm::dmat3(1.0) + k + k * k * (1.0 / (1.0 + c)));
}

}  // namespace

glm::dmat4 outputFrame(const Ctx& c, const tinygltf::Model& m, const LoadOptions& opts,
                       std::vector<std::string>& warnings) {
    if (opts.up && !opts.zUp) {  // zUp wins: a caller that knows the convention (3D Tiles content) sets it
        const glm::dvec3 u = *opts.up;
        const double len = glm::length(u);
        if (!std::isfinite(len) || len < 1e-12) c.fail("the up direction must be a non-zero vector", "LoadOptions::up");
        glm::dmat4 frame = rotationToZ(u / len);
        applyRtc(c, m, frame);
        return frame;
    }
    bool zUp = opts.zUp.value_or(false);
    if (!opts.zUp) {
        std::string why;
        zUp = assetSaysZUp(m, why);
        if (zUp) warnings.push_back("read as Z-up, not rotated: " + why + " (set the up axis to override)");
    }
    glm::dmat4 frame(1.0);
    if (!zUp) {
        // (x, y, z) -> (x, -z, y): glTF's +Y becomes +Z, +Z becomes -Y.
        frame = glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 0, 1, 0), glm::dvec4(0, -1, 0, 0), glm::dvec4(0, 0, 0, 1));
    }
    applyRtc(c, m, frame);
    return frame;
}

}  // namespace vedute::models::gltf
