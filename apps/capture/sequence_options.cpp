#include "sequence_options.hpp"

#include "video_encoder.hpp"

#include "core/error.hpp"
#include "image/image_io.hpp"
#include "render/camera_path_file.hpp"

#include <cmath>
#include <filesystem>
#include <optional>

namespace fs = std::filesystem;

namespace vedute::capture {

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& reason) {
    throw Error(what + ": " + reason, kExitUsage);
}

// The one %d / %0Nd conversion in a file name: where it starts, its length
// and its width (0: none).
struct Conversion {
    size_t at = 0, length = 0;
    int width = 0;
};

std::optional<Conversion> conversionIn(const std::string& name, std::string& why) {
    std::optional<Conversion> found;
    for (size_t i = 0; i < name.size(); ++i) {
        if (name[i] != '%') continue;
        if (i + 1 < name.size() && name[i + 1] == '%') {
            ++i;
            continue;
        }
        size_t j = i + 1;
        int width = 0;
        if (j < name.size() && name[j] == '0') {
            ++j;
            if (j < name.size() && name[j] >= '1' && name[j] <= '9') width = name[j++] - '0';
        }
        if (j >= name.size() || name[j] != 'd' || (width == 0 && j != i + 1)) {
            why = "only %d or %0Nd (N from 1 to 9) number the frames";
            return std::nullopt;
        }
        if (found) {
            why = "more than one frame number";
            return std::nullopt;
        }
        found = Conversion{i, j + 1 - i, width};
        i = j;
    }
    if (!found) why = "no frame number";
    return found;
}

int64_t frameNumber(const std::string& s, const std::string& text) {
    if (s.empty() || s.size() > 12 || s.find_first_not_of("0123456789") != std::string::npos)
        fail("--frames", "a frame number is a whole number from 0 (got '" + text + "')");
    return std::stoll(s);
}

}  // namespace

int64_t pathFrameCount(const render::CameraPath& path, double fps) {
    return int64_t(std::floor((path.end() - path.start()) * fps + 1e-6)) + 1;
}

double frameTime(const render::CameraPath& path, double fps, int64_t k) {
    return std::min(path.end(), path.start() + double(k) / fps);
}

void checkFramePattern(const std::string& pattern) {
    const fs::path p(pattern);
    if (p.parent_path().string().find('%') != std::string::npos)
        fail("--out", "the frame number goes in the file name, not the folder (got " + pattern + ")");
    std::string why;
    if (!conversionIn(p.filename().string(), why))
        fail("--out", why + " in " + pattern + ": a sequence writes numbered images (frames/city_%05d.png) or a "
                      ".mp4 or .webm video");
}

std::string frameName(const std::string& pattern, int64_t k) {
    const fs::path p(pattern);
    std::string name = p.filename().string(), why;
    const auto c = conversionIn(name, why);
    if (!c) fail("--out", why + " in " + pattern);
    std::string digits = std::to_string(k);
    if (int(digits.size()) < c->width) digits.insert(0, size_t(c->width) - digits.size(), '0');
    std::string out;
    for (size_t i = 0; i < name.size(); ++i) {
        if (i == c->at) {
            out += digits;
            i += c->length - 1;
        } else {
            out += name[i];
            if (name[i] == '%' && i + 1 < name.size() && name[i + 1] == '%') ++i;
        }
    }
    return (p.parent_path() / out).string();
}

FrameRange parseFrameRange(const std::string& text, int64_t total) {
    const auto colon = text.find(':');
    if (colon == std::string::npos)
        fail("--frames", "with --camera-path, a range a:b of frame numbers (b not included) (got " + text + ")");
    const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
    FrameRange r{a.empty() ? 0 : frameNumber(a, text), b.empty() ? total : frameNumber(b, text)};
    if (r.end <= r.first) fail("--frames", "the range " + text + " is empty: b must be above a");
    if (r.end > total)
        fail("--frames", text + " goes beyond the camera path's " + std::to_string(total) + " frames (0:" +
                             std::to_string(total) + ")");
    return r;
}

std::string SequenceOptions::folder() const {
    const fs::path p = fs::path(out).parent_path();
    return p.empty() ? "." : p.string();
}

std::string SequenceOptions::pattern() const { return fs::path(out).filename().string(); }

void addSequenceOptions(cli::Parser& p) {
    p.option("camera-path", "FILE", "", "render a sequence: every frame of this camera path (README \"Camera path files\")\n"
             "                            to numbered images (--out frames/city_%05d.png) or a video (--out city.mp4, .webm)");
    p.option("fps", "N", "30", "frames per second of the path's time (1..240)");
    p.option("shard", "I/N", "", "render only shard I (from 0) of N: a sequence's frames or a poster's tiles I, I+N,\n"
             "                            I+2N, ... (default: from SLURM_ARRAY_TASK_ID/_COUNT or JOB_COMPLETION_INDEX\n"
             "                            with --shard-count, else all)");
    p.option("shard-count", "N", "", "the number of shards of a Kubernetes Indexed Job (its completions)");
    p.option("assemble", "DIR", "", "finish the sharded job in DIR: encode a sequence's frames into --out (.mp4,\n"
             "                            .webm), or stitch a poster's tiles into one image (--out, default: the poster's)");
}

namespace {

// The frames' folder made, and the first frame's name checked writable in it.
void prepareFrameFolder(const SequenceOptions& s) {
    std::error_code ec;
    fs::create_directories(s.folder(), ec);
    if (ec) throw Error(s.out + ": cannot create the folder " + s.folder() + " (" + ec.message() + ")", kExitOutput);
    image::checkImageOutput((fs::path(s.folder()) / frameName(s.pattern(), 0)).string());
}

}  // namespace

SequenceOptions readSequenceOptions(const cli::Parser& p) {
    SequenceOptions s;
    s.pathFile = p.str("camera-path");
    s.path = render::loadCameraPath(s.pathFile);
    s.fps = double(p.integer("fps", 1, 240));
    s.pathFrames = pathFrameCount(s.path, s.fps);
    s.range = p.given("frames") ? parseFrameRange(p.str("frames"), s.pathFrames) : FrameRange{0, s.pathFrames};
    s.shard = cli::shardFrom(p.str("shard"), p.str("shard-count"));
    if (p.given("stats")) throw Error("--stats: for single images, not with --camera-path", kExitUsage);
    s.out = p.str("out");
    s.video = isVideoPath(s.out);
    if (s.video && s.shard.count > 1)
        throw Error("--out: shards write numbered images (--out frames/city_%05d.png), then --assemble frames --out " +
                        s.out + " encodes them",
                    kExitUsage);
    if (s.video) {
        checkVideoOutput(s.out);
    } else {
        checkFramePattern(s.out);
        prepareFrameFolder(s);
    }
    return s;
}

nlohmann::json sequenceJob(const SequenceOptions& s, uint32_t width, uint32_t height, const std::string& jobKey) {
    return {{"kind", "sequence"},    {"pattern", s.pattern()},  {"first", s.range.first},
            {"end", s.range.end},    {"fps", s.fps},            {"width", width},
            {"height", height},      {"camera_path", s.pathFile}, {"job_key", jobKey}};
}

}  // namespace vedute::capture
