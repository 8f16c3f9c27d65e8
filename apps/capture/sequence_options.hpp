// What a sequence is (vedute-capture --camera-path): the frames a camera
// path gives at --fps, the part --frames a:b selects, and the output —
// numbered images ("frames/city_%05d.png") or a video (.mp4, .webm). The
// rules and their one-line errors live here, checked before any rendering.
#pragma once

#include "common/cli.hpp"
#include "common/shard.hpp"

#include "render/camera_path.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace vedute::capture {

// The frames of `path` at `fps`: one at the start and every 1/fps seconds
// up to and including the end (a 10 s path at 30 fps has 301 frames).
int64_t pathFrameCount(const render::CameraPath& path, double fps);
// The time of frame k (from 0): start + k / fps.
double frameTime(const render::CameraPath& path, double fps, int64_t k);

// A numbered file name: `pattern`'s file name (not its folder) holds one
// %d or %0Nd (N up to 9), '%%' for a percent sign. Throws vedute::Error
// naming --out otherwise.
void checkFramePattern(const std::string& pattern);
std::string frameName(const std::string& pattern, int64_t k);

// --frames a:b with --camera-path: frames a up to b, b not included (half
// open, as frame numbers count from 0: "0:30" is the first second at 30
// fps); "a:" to the end, ":b" from the start. An empty range or one beyond
// the path's `total` frames is an error naming --frames.
struct FrameRange {
    int64_t first = 0, end = 0;
    int64_t count() const { return end - first; }
};
FrameRange parseFrameRange(const std::string& text, int64_t total);

struct SequenceOptions {
    std::string pathFile;
    render::CameraPath path;
    double fps = 30;
    int64_t pathFrames = 0;  // every frame of the path at fps
    FrameRange range;        // the frames of this job
    std::string out;         // a frame-name pattern or a video
    bool video = false;
    cli::Shard shard;
    std::string folder() const;   // the frames' folder ("." when --out has none)
    std::string pattern() const;  // the frames' file-name pattern, without the folder
};

// --camera-path, --fps, --shard, --shard-count, --assemble (--frames and
// --out are the app's own).
void addSequenceOptions(cli::Parser& p);
// The sequence asked for (--camera-path given), every rule checked and the
// frames' folder made (with its parents) when missing; throws vedute::Error.
SequenceOptions readSequenceOptions(const cli::Parser& p);

// The job description the frames' folder keeps (.vedute-manifest/job.json),
// for --assemble: "kind": "sequence", the pattern, range, fps, size, key.
nlohmann::json sequenceJob(const SequenceOptions& s, uint32_t width, uint32_t height, const std::string& jobKey);

}  // namespace vedute::capture
