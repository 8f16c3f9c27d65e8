// Rendering a sequence (vedute-capture --camera-path): one renderer and
// one offscreen target for every frame; numbered images written through
// the work manifest, so that a rerun skips the frames already complete and
// each shard renders only its own; or, unsharded, frames piped to ffmpeg.
#pragma once

#include "sequence_options.hpp"

#include "common/app_options.hpp"
#include "common/render_switches.hpp"

#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "render/style.hpp"
#include "vk/context.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace vedute::capture {

// How every frame is drawn.
struct FrameSetup {
    cli::ImageOptions image;
    cli::RenderSwitches switches;
    render::Style style;
    render::Framing framing;  // the scene's, for the clip planes
    bool quiet = false;
};

// The scene a frame is drawn from, given its camera and the renderer: the
// loaded scene, or a streamed tileset's with its tiles for that camera
// settled first (vedute-capture --stream).
using FrameScene = std::function<const render::SceneBuffers&(const render::Camera&, render::Renderer&)>;

struct SequenceResult {
    int64_t rendered = 0;  // by this process, this run
    int64_t skipped = 0;   // this shard's frames already complete
    int64_t owned = 0;     // this shard's frames of the range
    int cleaned = 0;       // temporaries of killed runs removed
    double seconds = 0;    // rendering and writing
};

// Renders this shard's frames of `s.range`. `jobKey`: see job_key.hpp.
// Test hook: $VEDUTE_TEST_KILL_AFTER_FRAMES=k kills the process (SIGKILL)
// halfway through writing frame k+1 of this run, as a preemption would.
SequenceResult renderSequence(vk::Context& ctx, const FrameScene& scene, const FrameSetup& setup,
                              const SequenceOptions& s, const std::string& jobKey);

// When every frame this shard owns is complete already (numbered images
// only): the result of a run that skips them all, so that a rerun of a
// finished shard (a scheduler's retry) loads no scene and starts no device.
// It stops reading at the first incomplete frame.
std::optional<SequenceResult> alreadyComplete(const SequenceOptions& s, const std::string& jobKey);

// The summary line on stdout.
void printSequenceSummary(const SequenceOptions& s, const SequenceResult& r);

}  // namespace vedute::capture
