#include "stream/tile_streamer.hpp"

#include "core/error.hpp"
#include "render/cull_reference.hpp"
#include "render/style.hpp"
#include "render/tile_content.hpp"
#include "render/tile_selection.hpp"
#include "vk/context.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace vedute::stream {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string mib(uint64_t bytes) { return std::to_string((bytes + (1u << 19)) >> 20) + " MiB"; }

// FNV-1a over the wanted tiles: a tile that did not fit is asked for again
// only once the view wants something else (room may have come free), not
// every frame, so a still view settles.
uint64_t hashTiles(const std::vector<uint32_t>& tiles) {
    uint64_t h = 1469598103934665603ull;
    for (uint32_t t : tiles) h = (h ^ t) * 1099511628211ull;
    return h;
}

}  // namespace

struct TileStreamer::TileState {
    bool content = false;
    bool resident = false;
    bool pending = false;   // queued or being loaded
    bool wanted = false;    // by the last update
    bool failed = false;
    uint64_t lastWanted = 0;
    bool refused = false;   // did not fit while the view wanted wantedHash_
    uint64_t refusedFor = 0;
};

// The background loaders: a queue the render thread replaces each update,
// and what they loaded (or why not) for it to take.
struct TileStreamer::Loader {
    struct Arrival {
        uint32_t tile = 0;
        std::optional<render::PreparedTile> prepared;  // empty: failed
        std::string error;
        std::vector<std::string> warnings;
    };

    const models::StreamedTileset& tileset;
    models::LoadOptions opts;
    uint64_t readyLimit;  // bytes of arrivals the host may hold

    std::mutex m;
    std::condition_variable wake;
    std::deque<uint32_t> queue;
    std::vector<Arrival> arrivals;
    uint64_t arrivalBytes = 0;  // arrivals not yet taken, and those taken but not yet placed (readyBytes)
    uint64_t readyBytes = 0;
    bool stop = false;
    std::vector<std::thread> threads;

    Loader(const models::StreamedTileset& ts, const models::LoadOptions& o, uint64_t limit, unsigned n)
        : tileset(ts), opts(o), readyLimit(limit) {
        opts.progress = {};
        for (unsigned k = 0; k < std::max(1u, n); ++k) threads.emplace_back([this] { run(); });
    }
    ~Loader() {
        {
            std::lock_guard lock(m);
            stop = true;
        }
        wake.notify_all();
        for (auto& t : threads) t.join();
    }

    void run() {
        for (;;) {
            uint32_t tile = 0;
            {
                std::unique_lock lock(m);
                wake.wait(lock, [&] { return stop || (!queue.empty() && arrivalBytes + readyBytes < readyLimit); });
                if (stop) return;
                tile = queue.front();
                queue.pop_front();
            }
            Arrival a = load(tile);
            const uint64_t bytes = a.prepared ? a.prepared->hostBytes() : 0;
            std::lock_guard lock(m);
            arrivalBytes += bytes;
            arrivals.push_back(std::move(a));
        }
    }

    Arrival load(uint32_t tile) const {
        Arrival a;
        a.tile = tile;
        try {
            models::LoadedModel m = models::loadStreamedTile(tileset, tile, opts);
            a.warnings = std::move(m.warnings);
            a.prepared = render::prepareTile(m.mesh, tile);
        } catch (const Error& e) {
            a.error = e.what();
        } catch (const std::bad_alloc&) {
            a.error = tileset.names[tile] + ": out of memory while loading its content";
        }
        return a;
    }
};

namespace {

// What one device allows: its largest device-local heap, one allocation,
// and one storage buffer binding (object, cluster and tile records).
struct DeviceLimits {
    uint64_t heapBytes = 0, allocationBytes = 0, storageRange = 0;
};

DeviceLimits deviceLimits(const vk::Context& ctx) {
    DeviceLimits d;
    const VkPhysicalDeviceMemoryProperties& m = ctx.memoryProperties();
    for (uint32_t h = 0; h < m.memoryHeapCount; ++h)
        if (m.memoryHeaps[h].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) d.heapBytes = std::max(d.heapBytes, m.memoryHeaps[h].size);
    VkPhysicalDeviceMaintenance3Properties m3{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
    VkPhysicalDeviceProperties2 p{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &m3};
    vkGetPhysicalDeviceProperties2(ctx.physicalDevice(), &p);
    d.allocationBytes = m3.maxMemoryAllocationSize;
    d.storageRange = p.properties.limits.maxStorageBufferRange;
    return d;
}

// Each pool within what the device allows of one buffer (the rest of the
// budget then goes unused: the report's GPU bytes say how much).
void clampToDevice(render::PoolCapacity& c, const DeviceLimits& d) {
    auto clamp = [](uint64_t& n, uint64_t bytesEach, uint64_t limit) { n = std::min(n, limit / bytesEach); };
    clamp(c.vertices, sizeof(render::FaceVertex), d.allocationBytes);
    clamp(c.indices, sizeof(uint32_t), d.allocationBytes);
    c.indices -= c.indices % 3;
    clamp(c.edges, sizeof(gpu::GpuEdge), d.allocationBytes);
    clamp(c.records, sizeof(gpu::GpuObject), std::min(d.allocationBytes, d.storageRange));
    clamp(c.clusters, sizeof(gpu::GpuCluster), std::min(d.allocationBytes, d.storageRange));
}

render::StreamedSceneLayout layoutFor(const models::StreamedTileset& ts, uint64_t gpuBytes, const DeviceLimits& device,
                                      const std::string& deviceName) {
    if (gpuBytes > device.heapBytes)
        throw Error("GPU budget " + mib(gpuBytes) + " is more than " + deviceName + "'s device memory (" +
                    mib(device.heapBytes) + ")");
    render::StreamedSceneLayout l;
    city::CityMesh skeleton;
    skeleton.tiles = ts.tiles;
    for (size_t t = 0; t < ts.tiles.size(); ++t) skeleton.tiles[t].objectCount = ts.contents[t].empty() ? 0 : 1;
    l.tiles = render::tileRecords(skeleton);
    for (size_t t = 0; t < l.tiles.size(); ++t) {
        l.tiles[t].objectCount = 0;
        if (!ts.contents[t].empty()) l.tiles[t].flags &= ~TILE_FLAG_RESIDENT;
    }
    // Fixed costs first: the tile table (with the vacant tile) and the colour hints.
    const uint64_t fixed = (l.tiles.size() + 1) * sizeof(gpu::GpuTile) + HINT_TABLE_SIZE * sizeof(gpu::vec4) + 4096;
    if (gpuBytes <= fixed + (1u << 20))
        throw Error("GPU budget " + mib(gpuBytes) + " cannot hold the tile table of " +
                    std::to_string(ts.tiles.size()) + " tiles and a first tile (at least " + mib(fixed + (2u << 20)) + ")");
    l.capacity = render::poolCapacityFor(gpuBytes - fixed);
    clampToDevice(l.capacity, device);
    l.boundsMin = ts.boundsMin;
    l.boundsMax = ts.boundsMax;
    return l;
}

}  // namespace

TileStreamer::TileStreamer(vk::Context& ctx, models::StreamedTileset tileset, const StreamBudgets& budgets,
                           const models::LoadOptions& opts)
    : ctx_(ctx), tileset_(std::move(tileset)), budgets_(budgets) {
    const uint64_t table = tileset_.hostBytes();
    if (budgets.hostBytes <= table)
        throw Error("host budget " + mib(budgets.hostBytes) + " cannot hold the tile table (" + mib(table) + ")");
    scene_ = std::make_shared<render::SceneBuffers>(ctx, layoutFor(tileset_, budgets.gpuBytes, deviceLimits(ctx), ctx.deviceName()));
    state_.resize(tileset_.tiles.size());
    for (size_t t = 0; t < state_.size(); ++t) {
        state_[t].content = !tileset_.contents[t].empty();
        state_[t].resident = !state_[t].content;
    }
    totals_.tiles = uint32_t(state_.size());
    warnings_ = tileset_.warnings;
    loader_ = std::make_unique<Loader>(tileset_, opts, budgets.hostBytes - table, budgets.loaderThreads);
}

TileStreamer::~TileStreamer() = default;

// The tiles this view wants: from the root down, a resident tile's
// children when it refines by screen-space error and its sphere meets the
// view (those outside stay coarse); coarse levels first, then by error.
void TileStreamer::wantTiles(const render::Camera& cam, uint32_t width, uint32_t height, float requestedSse) {
    const float maxSse = requestedSse * sseScale_;
    gpu::CullUniforms u = render::cullUniforms(cam, width, height, render::EdgeLodStyle{}, 0, true);
    u.maxScreenSpaceError = maxSse;
    const std::vector<gpu::GpuTile>& records = scene_->tileTable();
    auto inView = [&](const city::MeshTile& t) {
        if (t.radius < 0.0f) return true;
        for (const auto& p : u.planes)
            if (glm::dot(glm::vec3(p), t.centre) + p.w < -t.radius) return false;
        return true;
    };
    for (TileState& s : state_) s.wanted = false;
    std::vector<std::pair<float, uint32_t>> order;  // (-error, tile) per depth, breadth first
    std::vector<uint32_t> level{0};
    wantedOrder_.clear();
    while (!level.empty()) {
        order.clear();
        std::vector<uint32_t> next;
        for (uint32_t t : level) {
            TileState& s = state_[t];
            s.wanted = true;
            s.lastWanted = frame_;
            const float sse = render::tileScreenSpaceError(records[t], u);
            order.emplace_back(-sse, t);
            const city::MeshTile& m = tileset_.tiles[t];
            const bool refine = m.childCount > 0 && (!s.content || sse > maxSse) && inView(m);
            if (s.resident && refine)
                for (uint32_t c = m.firstChild; c < m.firstChild + m.childCount; ++c) next.push_back(c);
        }
        std::sort(order.begin(), order.end());
        for (const auto& [e, t] : order) wantedOrder_.push_back(t);
        level = std::move(next);
    }
    wantedHash_ = hashTiles(wantedOrder_);
}

// When the view wants more than the GPU budget holds, it wants coarser
// tiles everywhere (the screen-space error threshold raised by a quarter
// at each refusal, as 3D Tiles clients do over their memory budget)
// instead of a ragged mix decided by arrival order; after a calm while
// with room to spare, finer again.
void TileStreamer::adaptLevelOfDetail(const StreamUpdate& u) {
    constexpr float kStep = 1.25f, kMaxScale = 64.0f;
    constexpr uint32_t kCalmUpdates = 60;
    const render::ScenePools& pools = *scene_->pools();
    if (u.refused > 0) {
        sseScale_ = std::min(sseScale_ * kStep, kMaxScale);
        calmUpdates_ = 0;
    } else if (++calmUpdates_ >= kCalmUpdates && sseScale_ > 1.0f &&
               pools.usedBytes() < pools.capacity().bytes() / 4 * 3) {
        sseScale_ = std::max(1.0f, sseScale_ / kStep);
        calmUpdates_ = 0;
    }
}

bool TileStreamer::refusedNow(const TileState& s) const { return s.refused && s.refusedFor == wantedHash_; }

void TileStreamer::takeArrivals(StreamUpdate& u) {
    const auto t0 = Clock::now();
    std::vector<Loader::Arrival> arrived;
    {
        std::lock_guard lock(loader_->m);
        arrived.swap(loader_->arrivals);
        loader_->readyBytes += loader_->arrivalBytes;
        loader_->arrivalBytes = 0;
    }
    u.waited = since(t0) > 1e-3;
    for (Loader::Arrival& a : arrived) {
        TileState& s = state_[a.tile];
        s.pending = false;
        for (const std::string& w : a.warnings) warnings_.push_back(tileset_.names[a.tile] + ": " + w);
        if (!a.prepared) {  // counts as a tile without content from now on, as the whole load leaves it out
            s.failed = true;
            warnings_.push_back(a.error);
            failedTiles_.push_back(a.tile);
            continue;
        }
        ++totals_.loadedTotal;
        ready_.push_back(std::move(*a.prepared));
    }
}

// Evicts resident tiles nobody wants, least recently wanted first, and
// only leaves of the resident tree (a parent stays while a child is in:
// it stands in when the child goes), until `t` fits; false when it cannot.
bool TileStreamer::makeRoom(const render::PreparedTile& t, StreamUpdate& u) {
    render::TileRanges need;
    need.vertexCount = t.vertices.size(), need.indexCount = t.indices.size(), need.edgeCount = t.edges.size();
    need.recordCount = t.records.size(), need.clusterCount = t.clusters.size();
    const render::ScenePools& pools = *scene_->pools();
    while (!pools.fits(need)) {
        uint32_t victim = 0;
        uint64_t oldest = UINT64_MAX;
        for (uint32_t k = 1; k < state_.size(); ++k) {
            const TileState& s = state_[k];
            if (!s.content || !s.resident || s.wanted || s.lastWanted >= oldest) continue;
            const city::MeshTile& m = tileset_.tiles[k];
            bool leaf = true;
            for (uint32_t c = m.firstChild; c < m.firstChild + m.childCount && leaf; ++c)
                leaf = !(state_[c].content && state_[c].resident);
            if (leaf) victim = k, oldest = s.lastWanted;
        }
        if (victim == 0) return false;
        scene_->removeTile(ctx_, victim);
        state_[victim].resident = false;
        ++u.evicted;
        ++totals_.evictedTotal;
    }
    return true;
}

void TileStreamer::placeReady(StreamUpdate& u, const std::function<void()>& idle) {
    // Coarse first: a child placed before its parent could not show yet.
    std::stable_sort(ready_.begin(), ready_.end(), [&](const render::PreparedTile& a, const render::PreparedTile& b) {
        return tileset_.tiles[a.tile].depth < tileset_.tiles[b.tile].depth;
    });
    bool idled = false;
    for (uint32_t t : failedTiles_) {
        if (!idled && idle) idle();
        idled = true;
        scene_->markTileEmpty(ctx_, t);
        state_[t].content = false;
        state_[t].resident = true;
    }
    failedTiles_.clear();
    size_t k = 0;
    uint64_t freed = 0;
    for (; k < ready_.size() && u.uploadedBytes < budgets_.uploadBytesPerFrame; ++k) {
        render::PreparedTile& t = ready_[k];
        TileState& s = state_[t.tile];
        freed += t.hostBytes();
        if (!s.wanted || s.resident) continue;  // the view moved on: loaded again when wanted
        if (!idled && idle) idle();
        idled = true;
        if (!makeRoom(t, u) || !scene_->placeTile(ctx_, t)) {
            s.refused = true;
            s.refusedFor = wantedHash_;
            ++u.refused;
            continue;
        }
        s.resident = true;
        s.refused = false;
        ++u.placed;
        ++totals_.placedTotal;
        u.uploadedBytes += t.gpuBytes();
    }
    ready_.erase(ready_.begin(), ready_.begin() + ptrdiff_t(k));
    {
        std::lock_guard lock(loader_->m);
        loader_->readyBytes -= std::min(loader_->readyBytes, freed);
    }
    loader_->wake.notify_all();
}

// The loader's queue becomes this view's wanted tiles that are neither in
// nor on their way; queued tiles the view no longer wants are dropped.
void TileStreamer::requestWanted() {
    std::vector<uint8_t> readyTile(state_.size(), 0);
    for (const auto& t : ready_) readyTile[t.tile] = 1;
    std::lock_guard lock(loader_->m);
    for (uint32_t t : loader_->queue) state_[t].pending = false;  // not started: asked again below if still wanted
    loader_->queue.clear();
    for (uint32_t t : wantedOrder_) {
        TileState& s = state_[t];
        if (!s.content || s.resident || s.pending || s.failed || readyTile[t] || refusedNow(s)) continue;
        s.pending = true;
        loader_->queue.push_back(t);
    }
    loader_->wake.notify_all();
}

StreamUpdate TileStreamer::update(const render::Camera& cam, uint32_t width, uint32_t height, float maxSse,
                                  const std::function<void()>& idle) {
    const auto t0 = Clock::now();
    ++frame_;
    StreamUpdate u;
    takeArrivals(u);
    wantTiles(cam, width, height, maxSse);
    placeReady(u, idle);
    adaptLevelOfDetail(u);
    if (u.placed > 0 || u.refused > 0) wantTiles(cam, width, height, maxSse);  // the new tiles' children, or a coarser want
    requestWanted();
    u.seconds = since(t0);
    totals_.hostPeakBytes = std::max(totals_.hostPeakBytes, stats().hostBytes);
    return u;
}

bool TileStreamer::settle(const render::Camera& cam, uint32_t width, uint32_t height, float maxSse,
                          const std::function<void()>& idle, double timeoutSeconds) {
    const auto t0 = Clock::now();
    for (;;) {
        update(cam, width, height, maxSse, idle);
        if (stats().settled) return true;
        if (since(t0) > timeoutSeconds) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
}

StreamStats TileStreamer::stats() const {
    StreamStats s = totals_;
    s.resident = s.wanted = s.missing = s.failed = s.refused = 0;
    bool busy = !ready_.empty();
    for (const TileState& t : state_) {
        s.failed += t.failed;
        if (!t.content) continue;
        s.resident += t.resident;
        if (!t.wanted) continue;
        ++s.wanted;
        if (t.resident) continue;
        ++s.missing;
        const bool refused = refusedNow(t);
        s.refused += refused;
        busy |= t.pending || (!t.failed && !refused);
    }
    {
        std::lock_guard lock(loader_->m);
        s.hostBytes = tileset_.hostBytes() + loader_->readyBytes + loader_->arrivalBytes;
        busy |= !loader_->arrivals.empty();
    }
    s.hostPeakBytes = std::max(totals_.hostPeakBytes, s.hostBytes);
    s.gpuBytes = scene_->bytes();
    s.gpuBytesUsed = scene_->pools()->usedBytes();
    s.poolUsed = scene_->pools()->used();
    s.poolCapacity = scene_->pools()->capacity();
    s.settled = !busy;
    s.sseScale = sseScale_;
    return s;
}

std::vector<std::string> TileStreamer::takeWarnings() {
    std::vector<std::string> w;
    w.swap(warnings_);
    return w;
}

}  // namespace vedute::stream
