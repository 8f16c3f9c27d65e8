#include "stream/tile_streamer.hpp"

#include "core/error.hpp"
#include "render/cull_reference.hpp"
#include "render/style.hpp"
#include "render/tile_content.hpp"
#include "render/tile_selection.hpp"
#include "stream/stream_layout.hpp"
#include "vk/context.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

namespace vedute::stream {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string mib(uint64_t bytes) { return std::to_string((bytes + (1u << 19)) >> 20) + " MiB"; }

// FNV-1a over the wanted tiles as a set (sorted: the order changes with
// every move): a tile that did not fit is asked for again only once the
// view wants something else (room may have come free), so a still view
// settles.
uint64_t hashSet(std::vector<uint32_t> tiles) {
    std::sort(tiles.begin(), tiles.end());
    uint64_t h = 1469598103934665603ull;
    for (uint32_t t : tiles) h = (h ^ t) * 1099511628211ull;
    return h;
}

}  // namespace

struct TileStreamer::TileState {
    bool content = false;   // has content to load (a failed tile has none from then on)
    bool resident = false;  // its content placed (a tile without content: always, nothing to wait for)
    bool pending = false;   // queued or being loaded
    bool wanted = false;    // by the last update
    bool failed = false;
    bool refused = false;   // did not fit while the view wanted the set refusedFor
    uint64_t refusedFor = 0;
    uint64_t lastWanted = 0;
    float sse = 0.0f;       // by the last update's camera
    uint32_t objects = 0;   // placed: its objects (records before its parts)
};

TileStreamer::TileStreamer(vk::Context& ctx, models::StreamedTileset tileset, const StreamBudgets& budgets,
                           const models::LoadOptions& opts)
    : ctx_(ctx), tileset_(std::move(tileset)), budgets_(budgets) {
    const uint64_t table = tileset_.hostBytes();
    if (budgets.hostBytes <= table)
        throw Error("host budget " + mib(budgets.hostBytes) + " cannot hold the tile table (" + mib(table) + ")");
    if (!ctx.features().drawIndirectCount)
        throw Error("streaming needs GPU-driven frames: " + ctx.deviceName() + " has no drawIndirectCount");
    scene_ = std::make_shared<render::SceneBuffers>(
        ctx, streamedLayout(tileset_, budgets.gpuBytes, deviceLimits(ctx), ctx.deviceName()));
    state_.resize(tileset_.tiles.size());
    for (size_t t = 0; t < state_.size(); ++t) {
        state_[t].content = !tileset_.contents[t].empty();
        state_[t].resident = !state_[t].content;
    }
    totals_.tiles = uint32_t(state_.size());
    warnings_ = tileset_.warnings;
    factsLimit_ = budgets.hostBytes - table;
    loader_ = std::make_unique<TileLoader>(tileset_, opts, factsLimit_, budgets.loaderThreads,
                                           budgets.keepObjectFacts);
}

TileStreamer::~TileStreamer() = default;

// The tiles this view wants: from the root down, a resident tile's
// children when it refines by screen-space error and its sphere meets the
// view (those outside stay coarse); coarse levels first, then by error.
void TileStreamer::wantTiles(const render::Camera& cam, uint32_t width, uint32_t height, float requestedSse) {
    const float maxSse = maxScreenSpaceError(requestedSse);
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
            s.sse = render::tileScreenSpaceError(records[t], u);
            order.emplace_back(-s.sse, t);
            const city::MeshTile& m = tileset_.tiles[t];
            const bool refine = m.childCount > 0 && (!s.content || s.sse > maxSse) && inView(m);
            if (s.resident && refine)
                for (uint32_t c = m.firstChild; c < m.firstChild + m.childCount; ++c) next.push_back(c);
        }
        std::sort(order.begin(), order.end());
        for (const auto& [e, t] : order) wantedOrder_.push_back(t);
        level = std::move(next);
    }
    wantedHash_ = hashSet(wantedOrder_);
}

bool TileStreamer::refusedNow(const TileState& s) const { return s.refused && s.refusedFor == wantedHash_; }

// What arrived, and the loader's queue replaced by this view's wanted tiles
// that are neither in nor on their way (queued tiles the view no longer
// wants are dropped). Skipped, not waited for, while a loader holds the lock.
void TileStreamer::takeArrivals(StreamUpdate& u) {
    std::vector<uint8_t> ready(state_.size(), 0);
    for (const auto& t : ready_) ready[t.tile] = 1;
    std::vector<uint32_t> queue;
    for (uint32_t t : wantedOrder_) {
        const TileState& s = state_[t];
        if (s.content && !s.resident && !s.failed && !ready[t] && !refusedNow(s)) queue.push_back(t);
    }
    std::vector<TileLoader::Arrival> arrived;
    droppedRequests_.clear();
    bool blocked = false;
    const bool exchanged = loader_->tryExchange(arrived, &queue, droppedRequests_, &blocked);
    u.waited = blocked;  // a try: it cannot sleep, unless something regressed
    if (!exchanged) return;
    for (uint32_t t : droppedRequests_) state_[t].pending = false;
    for (uint32_t t : queue) state_[t].pending = true;
    for (TileLoader::Arrival& a : arrived) {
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
        dropFacts(arrivedFacts_, a.tile);  // a tile loaded twice (queued again as it arrived): the older copy's
        if (a.facts) arrivedFacts_[a.tile] = std::move(*a.facts);
        ready_.push_back(std::move(*a.prepared));
    }
}

// Whether a tile lies under `tile` with its content in, looking through
// tiles without content (they stand for their children).
bool TileStreamer::residentBelow(uint32_t tile) const {
    const city::MeshTile& m = tileset_.tiles[tile];
    for (uint32_t c = m.firstChild; c < m.firstChild + m.childCount; ++c) {
        if (state_[c].content ? state_[c].resident : residentBelow(c)) return true;
    }
    return false;
}

// A tile without content stands for its children on the GPU: resident
// (so its parent refines past it) when each child is resident or not
// wanted by this view (outside it: nothing of it is seen). Recomputed
// after every update, children before parents; written, after idle(), only
// where it changed.
void TileStreamer::refreshEmptyTiles(const std::function<void()>& idle) {
    const std::vector<gpu::GpuTile>& records = scene_->tileTable();
    std::vector<uint8_t> ready(state_.size(), 0);
    std::vector<std::pair<uint32_t, bool>> changes;
    for (size_t t = state_.size(); t-- > 0;) {
        if (state_[t].content) {
            ready[t] = (records[t].flags & TILE_FLAG_RESIDENT) != 0u;
            continue;
        }
        const city::MeshTile& m = tileset_.tiles[t];
        bool all = true;
        for (uint32_t c = m.firstChild; c < m.firstChild + m.childCount && all; ++c)
            all = ready[c] || !state_[c].wanted;
        ready[t] = all;
        if (all != ((records[t].flags & TILE_FLAG_RESIDENT) != 0u)) changes.emplace_back(uint32_t(t), all);
    }
    if (changes.empty()) return;
    if (idle) idle();
    scene_->setTilesResident(ctx_, changes);
}

render::TileRanges TileStreamer::sizesOf(const render::PreparedTile& t) const {
    render::TileRanges need;
    need.vertexCount = t.vertices.size(), need.indexCount = t.indices.size(), need.edgeCount = t.edges.size();
    need.recordCount = t.records.size(), need.clusterCount = t.clusters.size();
    return need;
}

// Whether evicting every tile nobody wants could make room, pool by pool
// (fragmentation aside): if not, nothing is evicted for it.
bool TileStreamer::couldFit(const render::TileRanges& need) const {
    const render::ScenePools& pools = *scene_->pools();
    render::PoolCapacity free = pools.capacity(), used = pools.used();
    free.vertices -= used.vertices, free.indices -= used.indices, free.edges -= used.edges;
    free.records -= used.records, free.clusters -= used.clusters;
    for (uint32_t k = 1; k < state_.size(); ++k) {
        const TileState& s = state_[k];
        if (!s.content || !s.resident || s.wanted) continue;
        if (const render::TileRanges* r = pools.find(k)) {
            free.vertices += r->vertexCount, free.indices += r->indexCount, free.edges += r->edgeCount;
            free.records += r->recordCount, free.clusters += r->clusterCount;
        }
    }
    return need.vertexCount <= free.vertices && need.indexCount <= free.indices && need.edgeCount <= free.edges &&
           need.recordCount <= free.records && need.clusterCount <= free.clusters;
}

// Evicts resident tiles nobody wants, least recently wanted first, and
// only leaves of the resident tree (a parent stays while a tile below it is
// in: it stands in when that one goes), until `t` fits; false when it cannot.
bool TileStreamer::makeRoom(const render::PreparedTile& t, StreamUpdate& u) {
    const render::TileRanges need = sizesOf(t);
    const render::ScenePools& pools = *scene_->pools();
    if (pools.fits(need)) return true;
    if (!couldFit(need)) return false;
    while (!pools.fits(need)) {
        uint32_t victim = 0;
        uint64_t oldest = UINT64_MAX;
        for (uint32_t k = 1; k < state_.size(); ++k) {
            const TileState& s = state_[k];
            if (!s.content || !s.resident || s.wanted || s.lastWanted >= oldest || residentBelow(k)) continue;
            victim = k, oldest = s.lastWanted;
        }
        if (victim == 0) return false;
        scene_->removeTile(ctx_, victim);
        state_[victim].resident = false;
        dropFacts(placedFacts_, victim);
        ++evictionsTotal_;
        ++u.evicted;
        ++totals_.evictedTotal;
    }
    return true;
}

// Places what arrived (coarse first: a child placed before its parent
// could not show yet), within the per-frame upload bound; refusals that a
// coarser view could have avoided (not a tile with the eye inside it: that
// one is wanted at any threshold) raise the threshold.
void TileStreamer::placeReady(StreamUpdate& u, const std::function<void()>& idle) {
    std::stable_sort(ready_.begin(), ready_.end(), [&](const render::PreparedTile& a, const render::PreparedTile& b) {
        return tileset_.tiles[a.tile].depth < tileset_.tiles[b.tile].depth;
    });
    bool idled = false;
    auto beforeWrite = [&] {
        if (!idled && idle) idle();
        idled = true;
    };
    for (uint32_t t : failedTiles_) {
        beforeWrite();
        scene_->markTileEmpty(ctx_, t);
        state_[t].content = false;
        state_[t].resident = true;
    }
    failedTiles_.clear();
    uint32_t coarsenable = 0;
    size_t k = 0;
    uint64_t freed = 0;
    for (; k < ready_.size() && u.uploadedBytes < budgets_.uploadBytesPerFrame; ++k) {
        render::PreparedTile& t = ready_[k];
        TileState& s = state_[t.tile];
        freed += t.hostBytes();
        if (!s.wanted || s.resident) {  // the view moved on: loaded again when wanted
            dropFacts(arrivedFacts_, t.tile);
            continue;
        }
        beforeWrite();
        if (!makeRoom(t, u) || !scene_->placeTile(ctx_, t)) {
            dropFacts(arrivedFacts_, t.tile);
            s.refused = true;
            s.refusedFor = wantedHash_;
            lastRefused_ = sizesOf(t);
            ++u.refused;
            coarsenable += std::isfinite(s.sse) ? 1u : 0u;
            continue;
        }
        s.resident = true;
        s.refused = false;
        s.objects = t.objects;
        if (auto f = arrivedFacts_.find(t.tile); f != arrivedFacts_.end()) {
            placedFactsBytes_ += f->second.bytes();
            placedFacts_[t.tile] = std::move(f->second);
            arrivedFacts_.erase(f);
        }
        ++u.placed;
        ++totals_.placedTotal;
        u.uploadedBytes += t.gpuBytes();
    }
    ready_.erase(ready_.begin(), ready_.begin() + ptrdiff_t(k));
    loader_->release(freed);
    capPlacedFacts();
    adaptLevelOfDetail(coarsenable);
}

// When the view wants more than the GPU budget holds, it wants coarser
// tiles everywhere (the screen-space error threshold raised by a quarter
// at each update with a refusal, as 3D Tiles clients do over their memory
// budget) instead of a ragged mix decided by arrival order; after 60 calm
// updates, with every pool under three quarters full and room for the last
// refused tile, finer again.
void TileStreamer::adaptLevelOfDetail(uint32_t coarsenable) {
    constexpr float kStep = 1.25f, kMaxScale = 64.0f;
    constexpr uint32_t kCalmUpdates = 60;
    if (coarsenable > 0) {
        sseScale_ = std::min(sseScale_ * kStep, kMaxScale);
        calmUpdates_ = 0;
        return;
    }
    if (++calmUpdates_ < kCalmUpdates || sseScale_ <= 1.0f) return;
    const render::ScenePools& pools = *scene_->pools();
    const render::PoolCapacity c = pools.capacity(), used = pools.used();
    auto share = [](uint64_t u, uint64_t cap) { return cap ? double(u) / double(cap) : 0.0; };
    const double fullest = std::max({share(used.vertices, c.vertices), share(used.indices, c.indices),
                                     share(used.edges, c.edges), share(used.records, c.records),
                                     share(used.clusters, c.clusters)});
    if (fullest >= 0.75 || (lastRefused_ && !pools.fits(*lastRefused_))) return;
    sseScale_ = std::max(1.0f, sseScale_ / kStep);
    calmUpdates_ = 0;
}

StreamUpdate TileStreamer::update(const render::Camera& cam, uint32_t width, uint32_t height, float maxSse,
                                  const std::function<void()>& idle) {
    const auto t0 = Clock::now();
    ++frame_;
    StreamUpdate u;
    wantTiles(cam, width, height, maxSse);
    takeArrivals(u);
    placeReady(u, idle);
    // The new tiles' children may be wanted now, or a coarser view: asked for at once.
    if (u.placed > 0 || u.refused > 0) {
        wantTiles(cam, width, height, maxSse);
        StreamUpdate again;
        takeArrivals(again);
        u.waited |= again.waited;
    }
    refreshEmptyTiles(idle);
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
    bool busy = !ready_.empty() || !failedTiles_.empty() || loader_->arrivalsWaiting();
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
    s.hostBytes = tileset_.hostBytes() + loader_->heldBytes();
    s.hostPeakBytes = std::max(totals_.hostPeakBytes, s.hostBytes);
    s.gpuBytes = scene_->bytes();
    s.deviceBytes = ctx_.allocatedBytes();
    s.gpuBytesUsed = scene_->pools()->usedBytes();
    s.poolUsed = scene_->pools()->used();
    s.poolCapacity = scene_->pools()->capacity();
    s.settled = !busy;
    s.sseScale = sseScale_;
    return s;
}

// The facts of `tile` dropped, their bytes given back to the loaders' budget.
void TileStreamer::dropFacts(std::unordered_map<uint32_t, TileFacts>& facts, uint32_t tile) {
    const auto f = facts.find(tile);
    if (f == facts.end()) return;
    const uint64_t bytes = f->second.bytes();
    loader_->release(bytes);
    if (&facts == &placedFacts_) placedFactsBytes_ -= bytes;
    facts.erase(f);
}

// The placed tiles' facts take at most a quarter of the loaders' host
// budget (they are freed only by eviction, and eviction only makes room on
// the GPU: uncapped they could hold the loaders back for good); past it the
// least recently wanted tiles' go first (their objects are then unnamed).
void TileStreamer::capPlacedFacts() {
    const uint64_t cap = factsLimit_ / 4;
    while (placedFactsBytes_ > cap && !placedFacts_.empty()) {
        uint32_t oldest = placedFacts_.begin()->first;
        for (const auto& [tile, f] : placedFacts_)
            if (state_[tile].lastWanted < state_[oldest].lastWanted) oldest = tile;
        dropFacts(placedFacts_, oldest);
    }
}

std::optional<StreamedObject> TileStreamer::object(uint32_t identity) const {
    const std::optional<uint32_t> tile = scene_->pools()->tileOfRecord(identity);
    if (!tile) return std::nullopt;
    const render::TileRanges* r = scene_->pools()->rangesOf(*tile);
    StreamedObject o;
    o.tile = *tile;
    o.tileName = tileset_.names[*tile];
    o.index = uint32_t(identity - r->firstRecord);
    if (o.index >= state_[*tile].objects) return std::nullopt;  // a part's record, not an object's
    const auto f = placedFacts_.find(*tile);
    if (f == placedFacts_.end() || o.index >= f->second.names.size()) return o;
    o.name = f->second.names[o.index];
    o.attributes = f->second.attributes.of(o.index);
    return o;
}

std::vector<std::string> TileStreamer::takeWarnings() {
    std::vector<std::string> w;
    w.swap(warnings_);
    return w;
}

}  // namespace vedute::stream
