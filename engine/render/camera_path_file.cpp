#include "render/camera_path_file.hpp"

#include "core/error.hpp"
#include "core/file_read.hpp"
#include "core/json_checks.hpp"

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace vedute::render {

namespace {

using nlohmann::json;
using namespace json_checks;

constexpr int kVersion = 1;
// Keyframe times at least this far apart (seconds): Catmull-Rom tangents
// divide by the float difference of two times, which for times closer than
// about 1e-30 s underflows and makes the camera between them NaN.
constexpr double kMinKeyframeStep = 1e-6;

std::string show(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

double seconds(const Ctx& c, const json& j, const std::string& path) {
    if (!j.is_number()) c.fail(path, std::string("expected a number (seconds), got ") + typeName(j));
    double v = j.get<double>();
    if (!std::isfinite(v) || std::abs(v) > 1e9) c.fail(path, "must be a finite number of seconds (got " + show(v) + ")");
    return v;
}

glm::vec3 point(const Ctx& c, const json& j, const std::string& path) {
    if (!j.is_array() || j.size() != 3)
        c.fail(path, std::string("expected [x, y, z] in metres, got ") + (j.is_array() ? std::to_string(j.size()) + " numbers" : typeName(j)));
    glm::vec3 p;
    for (int i = 0; i < 3; ++i) p[i] = number(c, j[i], path + "/" + std::to_string(i), -1e8f, 1e8f);
    return p;
}

// A number in the open interval (lo, hi), as the float it is kept in: a
// fov of 179.999999999 is 180 in float (a projection with tan(90 degrees)).
float openRange(const Ctx& c, const json& j, const std::string& path, float lo, float hi, const char* what) {
    if (!j.is_number()) c.fail(path, std::string("expected a number (") + what + "), got " + typeName(j));
    const double v = j.get<double>();
    const float f = std::isfinite(v) && std::abs(v) < 1e30 ? float(v) : NAN;
    if (!(f > lo && f < hi))
        c.fail(path, "must be between " + show(lo) + " and " + show(hi) + ", exclusive (got " + show(v) + ")");
    return f;
}

const json& required(const Ctx& c, const json& obj, const std::string& path, const char* key) {
    if (!obj.contains(key)) c.fail(path + "/" + key, "missing");
    return obj[key];
}

render::CameraKeyframe parseKeyframe(const Ctx& c, const json& j, const std::string& path) {
    allowKeys(c, j, path, {"time", "position", "target", "fov", "ortho_height"});
    render::CameraKeyframe k;
    k.time = seconds(c, required(c, j, path, "time"), path + "/time");
    k.position = point(c, required(c, j, path, "position"), path + "/position");
    k.target = point(c, required(c, j, path, "target"), path + "/target");
    if (glm::length(k.target - k.position) < 1e-3f) c.fail(path + "/target", "must differ from position");
    const bool fov = j.contains("fov"), ortho = j.contains("ortho_height");
    if (fov == ortho)
        c.fail(path, fov ? "give \"fov\" (perspective) or \"ortho_height\" (orthographic), not both"
                         : "missing \"fov\" (perspective) or \"ortho_height\" (orthographic)");
    if (fov) k.fovYDeg = openRange(c, j["fov"], path + "/fov", 0.0f, 180.0f, "degrees");
    else k.orthoHeight = openRange(c, j["ortho_height"], path + "/ortho_height", 0.0f, 1e8f, "metres");
    return k;
}

}  // namespace

render::CameraPath parseCameraPath(const std::string& text, const std::string& origin) {
    Ctx c{origin};
    const json j = json_checks::parse(text, origin);
    allowKeys(c, j, "", {"vedute_camera_path", "interpolation", "description", "keyframes"});
    if (!j.contains("vedute_camera_path"))
        c.fail("/vedute_camera_path", "missing: not a camera path file (expected \"vedute_camera_path\": 1)");
    const json& v = j["vedute_camera_path"];
    if (!v.is_number_integer() || v.get<int64_t>() != kVersion)
        c.fail("/vedute_camera_path", "unsupported version " + v.dump() + " (this build reads version 1)");
    render::CameraPath p;
    if (j.contains("description")) string(c, j["description"], "/description");
    if (j.contains("interpolation")) {
        std::string s = string(c, j["interpolation"], "/interpolation");
        if (s == "linear") p.interpolation = render::PathInterpolation::Linear;
        else if (s == "catmull_rom") p.interpolation = render::PathInterpolation::CatmullRom;
        else c.fail("/interpolation", "must be \"linear\" or \"catmull_rom\" (got \"" + s + "\")");
    }
    const json& ks = required(c, j, "", "keyframes");
    if (!ks.is_array()) c.fail("/keyframes", std::string("expected an array of keyframes, got ") + typeName(ks));
    if (ks.empty()) c.fail("/keyframes", "needs at least one keyframe");
    for (size_t i = 0; i < ks.size(); ++i) {
        const std::string path = "/keyframes/" + std::to_string(i);
        render::CameraKeyframe k = parseKeyframe(c, ks[i], path);
        if (!p.keyframes.empty()) {
            const render::CameraKeyframe& prev = p.keyframes.back();
            if (k.time <= prev.time)
                c.fail(path + "/time", "must be greater than the previous keyframe's (" + show(prev.time) + "; got " +
                                           show(k.time) + ")");
            if (k.time - prev.time < kMinKeyframeStep)
                c.fail(path + "/time", "must be at least " + show(kMinKeyframeStep) +
                                           " s after the previous keyframe's (" + show(prev.time) + "; got " +
                                           show(k.time) + ")");
            if (k.orthoHeight.has_value() != prev.orthoHeight.has_value())
                c.fail(path + (k.orthoHeight ? "/ortho_height" : "/fov"),
                       "every keyframe must use the same projection (keyframe 0 is " +
                           std::string(p.keyframes.front().orthoHeight ? "orthographic" : "perspective") + ")");
        }
        p.keyframes.push_back(k);
    }
    return p;
}

render::CameraPath loadCameraPath(const std::string& path) {
    return parseCameraPath(readSmallFile(path, "camera path"), path);
}

std::string cameraPathJson(const render::CameraPath& p) {
    json ks = json::array();
    for (const auto& k : p.keyframes) {
        json f = {{"time", k.time},
                  {"position", {k.position.x, k.position.y, k.position.z}},
                  {"target", {k.target.x, k.target.y, k.target.z}}};
        if (k.orthoHeight) f["ortho_height"] = *k.orthoHeight;
        else f["fov"] = k.fovYDeg;
        ks.push_back(f);
    }
    json j = {{"vedute_camera_path", kVersion},
              {"interpolation", p.interpolation == render::PathInterpolation::Linear ? "linear" : "catmull_rom"},
              {"keyframes", ks}};
    return j.dump(2) + "\n";
}

void writeCameraPath(const std::string& file, const render::CameraPath& p) {
    const std::string tmp = file + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        out << cameraPathJson(p);
        if (!out) {
            std::remove(tmp.c_str());
            throw Error(file + ": cannot write camera path", kExitOutput);
        }
    }
    if (std::rename(tmp.c_str(), file.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw Error(file + ": cannot write camera path: " + std::strerror(errno), kExitOutput);
    }
}

}  // namespace vedute::render
