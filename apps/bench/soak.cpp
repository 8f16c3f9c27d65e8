// What the soak measures, and why so:
// - Host memory is RssAnon of /proc/self/status, what a leak grows (VmRSS
//   also counts mapped libraries' pages, which the kernel may drop and read
//   back), read at a quiet point: the frames in flight finished and
//   malloc_trim() has handed freed pages back.
// - One malloc arena (useOneMallocArena): with glibc's default of one per
//   thread, RssAnon of the CI soak moved by up to +-500 KiB from sample to
//   sample; with one, by 8 KiB over 10,000 frames, apart from rare bumps of
//   about 2.8 MiB for a sample or two, which the check's least-of-three
//   filters out (growth_check.hpp).
// - Tolerance 1 MiB (kHostToleranceBytes): above that noise and above a
//   step of 463 KiB that one CI run under ASan kept from frame ~700 on (not
//   reproduced in five quiet or loaded runs, where the live heap repeated to
//   within 70 KiB); a leak of 4 KiB a frame shows as about 2.4 MiB in a
//   1,000-frame soak, and the 100,000-frame soak (BENCHMARKS.md) resolves less.
// - Under AddressSanitizer the host value is the heap ASan has handed out
//   and not had back (readHostMemory), not RssAnon.
#include "soak.hpp"

#include "report.hpp"
#include "workload.hpp"

#include "common/render_switches.hpp"
#include "common/scene_source.hpp"

#include "core/error.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/style_file.hpp"
#include "vk/buffer.hpp"
#include "vk/context.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <malloc.h>  // glibc: malloc_trim, mallopt
#ifdef __SANITIZE_ADDRESS__
// libasan's (GCC ships no header for its allocator interface).
extern "C" size_t __sanitizer_get_current_allocated_bytes();
#endif
#include <memory>

namespace vedute::bench {

namespace {

double nowSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// VmRSS, VmHWM and RssAnon of /proc/self/status, in bytes (0 where there is none).
void readHostMemory(MemorySample& s) {
    std::ifstream f("/proc/self/status");
    std::string line;
    auto field = [&](const char* name, uint64_t& out) {
        const size_t n = std::strlen(name);
        if (line.compare(0, n, name) == 0) out = std::strtoull(line.c_str() + n, nullptr, 10) * 1024;  // kB
    };
    while (std::getline(f, line)) {
        field("VmRSS:", s.hostRssBytes);
        field("VmHWM:", s.hostHwmBytes);
        field("RssAnon:", s.hostAnonBytes);
    }
#ifdef __SANITIZE_ADDRESS__
    // ASan's allocator keeps freed chunks in caches per size class, so its
    // RssAnon ratchets up without a leak (+1.6 MiB over the CI soak, with
    // the quarantine off); what it still has handed out is exact.
    s.hostAnonBytes = __sanitizer_get_current_allocated_bytes();
#endif
}

bool hasMemoryBudget(const vk::Context& ctx) {
    uint32_t n = 0;
    vkEnumerateDeviceExtensionProperties(ctx.physicalDevice(), nullptr, &n, nullptr);
    std::vector<VkExtensionProperties> all(n);
    vkEnumerateDeviceExtensionProperties(ctx.physicalDevice(), nullptr, &n, all.data());
    for (const auto& e : all)
        if (std::strcmp(e.extensionName, VK_EXT_MEMORY_BUDGET_EXTENSION_NAME) == 0) return true;
    return false;
}

// This process's usage of all heaps, as the driver reports it (a
// physical-device query: the extension need not be enabled).
uint64_t heapUsage(const vk::Context& ctx) {
    VkPhysicalDeviceMemoryBudgetPropertiesEXT budget{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_BUDGET_PROPERTIES_EXT};
    VkPhysicalDeviceMemoryProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_PROPERTIES_2, &budget, {}};
    vkGetPhysicalDeviceMemoryProperties2(ctx.physicalDevice(), &props);
    uint64_t used = 0;
    for (uint32_t i = 0; i < props.memoryProperties.memoryHeapCount; ++i) used += budget.heapUsage[i];
    return used;
}

// --soak-styles, or the --style given and then every other preset of styles/.
std::vector<render::Style> soakStyles(const Options& o) {
    if (!o.soakStyles.empty()) return o.soakStyles;
    const render::Style& first = o.style;
    std::vector<render::Style> styles = {first};
    for (const std::string& name : render::builtinStyleNames())
        if (name != first.name) styles.push_back(render::loadStyle(name));
    return styles;
}

// Test hook: VEDUTE_SOAK_INJECT_LEAK=host:BYTES or device:BYTES keeps that
// much memory more after every frame, so that tests can see the growth check
// catch a leak end to end.
class InjectedLeak {
public:
    explicit InjectedLeak(vk::Context& ctx) : ctx_(ctx) {
        const char* spec = std::getenv("VEDUTE_SOAK_INJECT_LEAK");
        if (!spec || !*spec) return;
        const std::string s = spec;
        const size_t colon = s.find(':');
        char* end = nullptr;
        bytes_ = colon == std::string::npos ? 0 : std::strtoull(s.c_str() + colon + 1, &end, 10);
        device_ = s.compare(0, colon, "device") == 0;
        if (bytes_ == 0 || *end != '\0' || (!device_ && s.compare(0, colon, "host") != 0))
            throw Error("VEDUTE_SOAK_INJECT_LEAK: expected host:BYTES or device:BYTES (got '" + s + "')");
    }
    void afterFrame() {
        if (bytes_ == 0) return;
        if (device_) {
            buffers_.emplace_back(ctx_, bytes_, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::DeviceLocal,
                                  "injected leak");
            return;
        }
        host_.push_back(std::make_unique<char[]>(bytes_));
        std::memset(host_.back().get(), 1, bytes_);  // resident, not just reserved
    }

private:
    vk::Context& ctx_;
    uint64_t bytes_ = 0;
    bool device_ = false;
    std::vector<std::unique_ptr<char[]>> host_;
    std::vector<vk::Buffer> buffers_;
};

struct Scene {
    std::unique_ptr<render::SceneBuffers> buffers;
    render::Framing framing;
    uint64_t objects = 0;
};

// The first --sizes value's city, or the model; the mesh is freed once uploaded.
Scene uploadScene(vk::Context& ctx, const Options& o) {
    cli::CityOptions city = o.city;
    if (!o.sizes.empty()) city.buildings = o.sizes.front();
    const cli::LoadedScene loaded = cli::loadScene(city, "vedute-bench", o.device.quiet);
    return {cli::makeSceneBuffers(ctx, loaded.mesh, {o.switches}), loaded.framing, loaded.objects};
}

MemorySample takeSample(vk::Context& ctx, uint64_t frame, uint64_t held, bool budgetExt, double seconds) {
    MemorySample s;
    s.frame = frame;
    // Freed heap pages go back to the system first, so that RSS counts what
    // is held, not how the allocator happens to keep what was freed.
    malloc_trim(0);
    readHostMemory(s);
    s.deviceBytes = held;
    s.devicePeakBytes = ctx.peakAllocatedBytes();
    ctx.resetPeakAllocated();
    if (budgetExt) s.heapUsageBytes = heapUsage(ctx);
    s.seconds = seconds;
    return s;
}

void showProgress(const SoakReport& r, const MemorySample& s, bool show) {
    if (!show || s.frame == 0) return;
    const double fps = s.seconds > 0 ? double(s.frame) / s.seconds : 0.0;
    std::fprintf(stderr,
                 "\rvedute-bench: soak, frame %llu/%llu, host %.1f MiB (RssAnon), device %.1f MiB, %.0f frames/s, "
                 "ETA %.0f s   ",
                 (unsigned long long)s.frame, (unsigned long long)r.frames, double(s.hostAnonBytes) / 1048576.0,
                 double(s.deviceBytes) / 1048576.0, fps, fps > 0 ? double(r.frames - s.frame) / fps : 0.0);
}

}  // namespace

void useOneMallocArena() { mallopt(M_ARENA_MAX, 1); }

SoakReport runSoak(vk::Context& ctx, const Options& o, VkSampleCountFlagBits samples) {
    SoakReport r;
    r.frames = o.soakFrames;
    const Scene scene = uploadScene(ctx, o);
    r.objects = scene.objects;
    const std::vector<render::Style> styles = soakStyles(o);
    for (const auto& s : styles) r.styles.push_back(s.name);
    const uint64_t cycle = styles.size() * kStyleEvery;
    r.limits = {soakWarmupFrames(r.frames, cycle), cycle, kHostToleranceBytes};
    r.memoryBudgetExt = hasMemoryBudget(ctx);
    render::OffscreenTarget target(ctx, o.image.width, o.image.height, samples);
    render::Renderer renderer(ctx, target.formats());
    cli::configure(renderer, o.switches);
    InjectedLeak leak(ctx);
    // Every sample's memory touched now: no growth of our own while sampling.
    r.samples.assign(r.frames / kSampleEvery + 2, MemorySample{});
    size_t taken = 0;
    const bool show = !o.device.quiet && o.tty;
    const double start = nowSeconds();
    uint64_t held = 0;  // the most held between frames since the last sample
    for (uint64_t k = 0;; ++k) {
        held = std::max(held, ctx.allocatedBytes());
        if (k % kSampleEvery == 0 || k == r.frames) {
            // At a quiet point: the frames in flight finished, what they
            // retired freed, the driver's queue idle.
            (void)renderer.finish();
            r.samples[taken] = takeSample(ctx, k, held, r.memoryBudgetExt, nowSeconds() - start);
            held = ctx.allocatedBytes();
            showProgress(r, r.samples[taken++], show);
        }
        if (k == r.frames) break;
        const render::Style& style = styles[(k / kStyleEvery) % styles.size()];
        (void)renderer.submitOffscreen(target, *scene.buffers, soakCamera(scene.framing, o.image.aspect(), k), style);
        leak.afterFrame();
    }
    r.samples.resize(taken);
    r.seconds = nowSeconds() - start;
    if (show) std::fprintf(stderr, "\n");
    r.growth = findGrowth(r.samples, r.limits);
    return r;
}

namespace {

// The style of the frame before a sample (the first style at frame 0).
const std::string& styleBefore(const SoakReport& r, uint64_t frame) {
    return r.styles[frame == 0 ? 0 : ((frame - 1) / kStyleEvery) % r.styles.size()];
}

}  // namespace

nlohmann::json soakJson(const SoakReport& r) {
    using nlohmann::json;
    json samples = json::array();
    for (const MemorySample& s : r.samples)
        samples.push_back({{"frame", s.frame},
                           {"seconds", s.seconds},
                           {"style", styleBefore(r, s.frame)},
                           {"host_rss_bytes", s.hostRssBytes},
                           {"host_hwm_bytes", s.hostHwmBytes},
                           {"host_anon_bytes", s.hostAnonBytes},
                           {"gpu_memory_bytes", s.deviceBytes},
                           {"gpu_memory_peak_bytes", s.devicePeakBytes},
                           {"heap_usage_bytes", s.heapUsageBytes ? json(*s.heapUsageBytes) : json(nullptr)}});
    json growth = nullptr;
    if (r.growth)
        growth = {{"what", r.growth->what},         {"from", r.growth->from},
                  {"to", r.growth->to},             {"from_frame", r.growth->fromFrame},
                  {"to_frame", r.growth->toFrame},  {"tolerance", r.growth->tolerance},
                  {"message", describe(*r.growth)}};
    return {{"frames", r.frames},
            {"objects", r.objects},
            {"styles", r.styles},
            {"style_every", kStyleEvery},
            {"sample_every", kSampleEvery},
            {"warmup_frames", r.limits.warmupFrames},
            {"baseline_frames", r.limits.baselineFrames},
            {"checked", r.frames > r.limits.warmupFrames},
            {"host_tolerance_bytes", r.limits.hostToleranceBytes},
            {"seconds", r.seconds},
            {"frames_per_s", r.seconds > 0 ? double(r.frames) / r.seconds : 0.0},
            {"memory_budget_ext", r.memoryBudgetExt},
            {"samples", samples},
            {"growth", growth},
            {"passed", !r.growth.has_value()}};
}

void writeSoakCsv(const std::string& path, const SoakReport& r) {
    std::string out = "frame,seconds,style,host_rss_bytes,host_hwm_bytes,host_anon_bytes,gpu_memory_bytes,"
                      "gpu_memory_peak_bytes,heap_usage_bytes\n";
    char seconds[32];
    for (const MemorySample& s : r.samples) {
        std::snprintf(seconds, sizeof seconds, "%.3f", s.seconds);
        out += std::to_string(s.frame) + "," + seconds + "," + styleBefore(r, s.frame);
        for (uint64_t v : {s.hostRssBytes, s.hostHwmBytes, s.hostAnonBytes, s.deviceBytes, s.devicePeakBytes})
            out += "," + std::to_string(v);
        out += "," + (s.heapUsageBytes ? std::to_string(*s.heapUsageBytes) : std::string()) + "\n";
    }
    writeText(path, out);
}

}  // namespace vedute::bench
