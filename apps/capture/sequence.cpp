#include "sequence.hpp"

#include "video_encoder.hpp"

#include "common/frame_output.hpp"
#include "common/work_manifest.hpp"

#include "core/error.hpp"
#include "image/image_io.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include <unistd.h>

namespace vedute::capture {

namespace {

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Frames done of this shard's share, on stderr: rewritten in place with a
// rate and an ETA on a terminal, a line per tenth of the share otherwise
// (logs of a batch job), nothing with --quiet.
class SequenceProgress {
public:
    SequenceProgress(int64_t total, const cli::Shard& shard, bool enabled)
        : total_(total), enabled_(enabled && total > 0), tty_(::isatty(2) != 0), start_(now()),
          shard_(shard.count > 1 ? " (shard " + shard.name() + ")" : "") {}

    void skipped() { ++done_; }
    void rendered() {
        ++done_;
        ++rendered_;
        show();
    }

private:
    void show() {
        if (!enabled_) return;
        const double elapsed = now() - start_;
        const double rate = elapsed > 0 ? double(rendered_) / elapsed : 0;
        if (tty_) {
            const int eta = rate > 0 ? int(double(total_ - done_) / rate + 0.5) : 0;
            std::fprintf(stderr, "\rvedute-capture: frame %lld/%lld%s, %.2f frames/s, ETA %d:%02d:%02d ",
                         (long long)done_, (long long)total_, shard_.c_str(), rate, eta / 3600, eta / 60 % 60,
                         eta % 60);
            if (done_ == total_) std::fputc('\n', stderr);
        } else if (done_ == total_ || done_ % std::max<int64_t>(1, (total_ + 9) / 10) == 0) {
            std::fprintf(stderr, "vedute-capture: %lld/%lld frames%s\n", (long long)done_, (long long)total_,
                         shard_.c_str());
        }
        std::fflush(stderr);
    }

    int64_t total_, done_ = 0, rendered_ = 0;
    bool enabled_, tty_;
    double start_;
    std::string shard_;
};

// The test hook's frame count (-1: none).
int64_t killAfterFrames() {
    const char* v = std::getenv("VEDUTE_TEST_KILL_AFTER_FRAMES");
    return v ? std::atoll(v) : -1;
}

struct Drawing {
    render::OffscreenTarget target;
    render::Renderer renderer;

    Drawing(vk::Context& ctx, const FrameSetup& setup)
        : target(ctx, setup.image.width, setup.image.height, render::supportedSamples(ctx, setup.image.msaa)),
          renderer(ctx, target.formats()) {
        cli::configure(renderer, setup.switches);
    }

    void draw(const FrameScene& scene, const FrameSetup& setup, const SequenceOptions& s, int64_t k) {
        render::Camera cam = render::cameraAt(s.path, frameTime(s.path, s.fps, k));
        render::fitClipPlanes(cam, setup.framing);
        (void)renderer.renderOffscreen(target, scene(cam, renderer), cam, setup.style);
    }
};

void renderVideo(vk::Context& ctx, const FrameScene& scene, const FrameSetup& setup,
                 const SequenceOptions& s, SequenceResult& r) {
    Drawing d(ctx, setup);
    SequenceProgress progress(r.owned, s.shard, !setup.quiet);
    writeVideoAtomically(s.out, [&](const std::string& tmp) {
        VideoEncoder video(tmp, setup.image.width, setup.image.height, s.fps);
        for (int64_t k = s.range.first; k < s.range.end; ++k) {
            d.draw(scene, setup, s, k);
            video.addFrame(d.target.readSrgb8());
            ++r.rendered;
            progress.rendered();
        }
        video.finish();
    });
}

// Runs of one job with different --frames (a split by hand: 0:100 on one
// machine, 100:200 on another) share the folder's job.json: it keeps the
// union of their ranges, so --assemble encodes every one of them (and names
// the frames of a gap). Runs that start at the same moment can still each
// write only their own range; --assemble then names nothing missing but
// encodes the last one's: rerun either, or split with --shard.
nlohmann::json jobWithEarlierRanges(const std::string& folder, nlohmann::json job) {
    nlohmann::json earlier;
    try {
        earlier = nlohmann::json::parse(cli::WorkManifest::readJob(folder));
    } catch (const std::exception&) {
        return job;  // none yet, or unreadable: this run's alone
    }
    if (!earlier.is_object() || earlier.value("job_key", std::string()) != job["job_key"].get<std::string>() ||
        earlier.value("pattern", std::string()) != job["pattern"].get<std::string>() ||
        !earlier.contains("first") || !earlier.contains("end") || !earlier["first"].is_number_integer() ||
        !earlier["end"].is_number_integer())
        return job;
    job["first"] = std::min(job["first"].get<int64_t>(), earlier["first"].get<int64_t>());
    job["end"] = std::max(job["end"].get<int64_t>(), earlier["end"].get<int64_t>());
    return job;
}

void renderFrames(vk::Context& ctx, const FrameScene& scene, const FrameSetup& setup,
                  const SequenceOptions& s, const std::string& jobKey, SequenceResult& r) {
    cli::WorkManifest manifest(s.folder(), jobKey);
    r.cleaned = manifest.cleanStaleTemporaries();
    manifest.writeJob(jobWithEarlierRanges(s.folder(), sequenceJob(s, setup.image.width, setup.image.height, jobKey))
                          .dump(2) +
                      "\n");
    const int64_t killAfter = killAfterFrames();
    SequenceProgress progress(r.owned, s.shard, !setup.quiet);
    std::unique_ptr<Drawing> d;  // made at the first frame to render: a finished shard makes none
    for (int64_t k = s.range.first; k < s.range.end; ++k) {
        if (!s.shard.owns(k, s.range.end)) continue;
        const std::string name = frameName(s.pattern(), k);
        if (manifest.complete(name)) {
            ++r.skipped;
            progress.skipped();
            continue;
        }
        if (!d) d = std::make_unique<Drawing>(ctx, setup);
        d->draw(scene, setup, s, k);
        manifest.writeAtomically(name, [&](const std::string& tmp) {
            cli::writeFrame(tmp, d->target);
            if (r.rendered == killAfter) ::raise(SIGKILL);  // the test's preemption, mid-write
        });
        ++r.rendered;
        progress.rendered();
    }
}

}  // namespace

SequenceResult renderSequence(vk::Context& ctx, const FrameScene& scene, const FrameSetup& setup,
                              const SequenceOptions& s, const std::string& jobKey) {
    SequenceResult r;
    for (int64_t k = s.range.first; k < s.range.end; ++k) r.owned += s.shard.owns(k, s.range.end) ? 1 : 0;
    const auto t0 = now();
    if (s.video)
        renderVideo(ctx, scene, setup, s, r);
    else
        renderFrames(ctx, scene, setup, s, jobKey, r);
    r.seconds = now() - t0;
    return r;
}

std::optional<SequenceResult> alreadyComplete(const SequenceOptions& s, const std::string& jobKey) {
    if (s.video) return std::nullopt;
    const cli::WorkManifest manifest(s.folder(), jobKey);
    SequenceResult r;
    for (int64_t k = s.range.first; k < s.range.end; ++k) {
        if (!s.shard.owns(k, s.range.end)) continue;
        if (!manifest.complete(frameName(s.pattern(), k))) return std::nullopt;
        ++r.owned;
    }
    r.skipped = r.owned;
    r.cleaned = manifest.cleanStaleTemporaries();
    return r;
}

void printSequenceSummary(const SequenceOptions& s, const SequenceResult& r) {
    std::printf("vedute-capture: %lld frame(s) rendered, %lld skipped (already complete)", (long long)r.rendered,
                (long long)r.skipped);
    if (s.shard.count > 1) std::printf(", shard %s: %lld of %lld", s.shard.name().c_str(), (long long)r.owned,
                                       (long long)s.range.count());
    if (r.rendered > 0) std::printf(", %.2f frames/s", double(r.rendered) / r.seconds);
    if (r.cleaned > 0) std::printf(", %d stale temporary file(s) removed", r.cleaned);
    std::printf(" -> %s\n", s.out.c_str());
}

}  // namespace vedute::capture
