// Cameras: perspective or orthographic, Vulkan clip space (y down) with
// reversed Z (near -> 1, far -> 0) for depth precision across a whole city.
#pragma once

#include "render/image_window.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace vedute::city { struct City; }

namespace vedute::render {

struct Camera {
    glm::vec3 eye{0.0f, -100.0f, 100.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 0.0f, 1.0f};
    float fovYDeg = 30.0f;       // perspective vertical field of view
    bool orthographic = false;
    float orthoHeight = 100.0f;  // world units visible vertically (orthographic)
    float nearPlane = 1.0f;
    float farPlane = 10000.0f;

    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
    glm::mat4 viewProjection(float aspect) const { return projection(aspect) * view(); }
    glm::vec3 forward() const;
};

// Clip space of a whole image to a window's of it (render/image_window.hpp) to the window's (x and y only; z and w are
// kept, so depth and reversed Z are untouched).
glm::mat4 windowCrop(const ImageWindow& w);
// The camera's view-projection for the window: crop x camera.viewProjection
// (the whole image's aspect); exactly camera.viewProjection for the whole image.
glm::mat4 windowViewProjection(const Camera& cam, const ImageWindow& w);

enum class CameraPreset { Birdseye, Oblique, Street, Top };
inline constexpr const char* kCameraPresetNames = "birdseye, oblique, street, top";
std::optional<CameraPreset> parseCameraPreset(const std::string& s);
const char* cameraPresetName(CameraPreset p);

// What the presets frame: the scene's box and, for street level, a point on
// a street and a direction along it.
struct Framing {
    glm::vec3 min{0.0f}, max{0.0f};
    // Points the perspective presets must keep in view (default: the box
    // corners). A round city frames tighter by its outline than by its box.
    std::vector<glm::vec3> keepInView;
    glm::vec3 streetEye{0.0f};
    glm::vec3 streetDir{0.0f, 1.0f, 0.0f};
};
Framing framingOf(const city::City& c);
Framing framingOfBox(glm::vec3 min, glm::vec3 max);

// A preset camera that frames `f` for the given aspect ratio:
// birdseye — whole city from the south-east at 35 degrees; oblique — closer,
// from the south-west at 20 degrees; street — eye height on a street near the
// centre; top — orthographic plan view, north up.
Camera presetCamera(CameraPreset p, const Framing& f, float aspect);

// Sets near/far planes to enclose the framing box from the camera's eye.
void fitClipPlanes(Camera& cam, const Framing& f);

}  // namespace vedute::render
