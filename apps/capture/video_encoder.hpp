// Video files through Debian's ffmpeg program (no library linked): frames
// piped to it as raw 8-bit RGB, or a numbered image sequence it reads
// itself (--assemble). The video is written under a hidden temporary name
// beside the output and renamed only when ffmpeg succeeded, so a failed or
// killed encode never leaves a video that looks finished.
#pragma once

#include "image/image.hpp"

#include <sys/types.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace vedute::capture {

// .mp4 (H.264) or .webm (VP9).
bool isVideoPath(const std::string& path);

// The ffmpeg program on PATH; throws vedute::Error (kExitOutput) with one
// line saying how to install it when there is none.
std::string findFfmpeg();
// Before any expensive work: a video extension, a writable folder, and ffmpeg.
void checkVideoOutput(const std::string& path);

// Writes the video `path` atomically: `encode` gets the temporary path
// (same folder, same extension) to write; on success it replaces `path`,
// on an exception the temporary is removed.
void writeVideoAtomically(const std::string& path, const std::function<void(const std::string& tmpPath)>& encode);

// One ffmpeg process encoding frames piped to it.
class VideoEncoder {
public:
    // Starts ffmpeg writing `path` (its extension picks the codec) from
    // width x height RGB frames at `fps`. Odd sizes are padded by a pixel.
    VideoEncoder(const std::string& path, uint32_t width, uint32_t height, double fps);
    ~VideoEncoder();  // unfinished: ffmpeg is stopped, its output removed
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    void addFrame(const image::Image8& frame);
    // Closes the pipe and waits; throws vedute::Error with ffmpeg's last
    // message when it failed.
    void finish();

private:
    std::string path_, logPath_;
    uint32_t width_, height_;
    pid_t child_ = -1;
    int pipe_ = -1;
};

// Encodes a numbered image sequence (`pattern`: a printf-style %0Nd name,
// first frame `first`, `count` frames) to `path` with ffmpeg.
void encodeImageSequence(const std::string& pattern, int64_t first, int64_t count, double fps,
                         const std::string& path);

}  // namespace vedute::capture
