// Writing a rendered frame to an image file, as vedute-capture does: 8-bit
// formats straight from the half-float read-back (no float copy of the
// frame), the others from the linear float pixels. Shared by the capture
// and the viewer's screenshots, so both write the same bytes.
#pragma once

#include "render/offscreen_target.hpp"

#include <string>

namespace vedute::cli {

// The target's read-back (a completed frame) written to `path` by its
// extension; throws vedute::Error (kExitOutput) when it cannot be written.
void writeFrame(const std::string& path, const render::OffscreenTarget& target);

}  // namespace vedute::cli
