// Streaming beyond memory (issue 15): a tileset's tiles loaded on a
// background thread, placed in a streamed scene's fixed GPU pools (the GPU
// budget), evicted least-recently-wanted first, while the host holds only
// the tile table and the tiles loaded but not yet placed (the host budget).
// The frame never waits for I/O: update() takes what has arrived and asks
// for what the camera wants next; what is not resident yet is drawn from
// its resident parent (the GPU's tile selection refines a tile only when
// all its children are in).
#pragma once

#include "models/tileset_stream.hpp"
#include "stream/tile_loader.hpp"
#include "render/camera.hpp"
#include "render/scene_buffers.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace vedute::vk { class Context; }

namespace vedute::stream {

struct StreamBudgets {
    uint64_t gpuBytes = 1ull << 30;    // the scene: pools, tile table, colour hints
    uint64_t hostBytes = 2ull << 30;   // the tile table and the tiles loaded, not yet placed
    uint64_t uploadBytesPerFrame = 32ull << 20;  // bounds the time a frame spends placing tiles
    unsigned loaderThreads = 1;
    // Keep what the files say of the placed tiles' objects (names,
    // attributes: TileStreamer::object), within a quarter of the host
    // budget while their tiles are placed, the least recently wanted
    // dropped past that (the viewer's selection window).
    bool keepObjectFacts = false;
};

// A placed object, as its tile's file describes it.
struct StreamedObject {
    uint32_t tile = 0;
    std::string tileName;  // where the tileset names it ("/root/children/0/children/1")
    uint32_t index = 0;    // in the tile's content
    std::string name;      // the file's id of it ("" when facts are not kept)
    std::vector<models::ObjectAttributes::Entry> attributes;  // valid while its tile stays placed
};

// What one update() did.
struct StreamUpdate {
    uint32_t placed = 0;        // tiles written into the pools
    uint32_t evicted = 0;       // tiles taken out to make room
    uint32_t refused = 0;       // tiles that did not fit even after evicting (held coarser)
    uint64_t uploadedBytes = 0;
    double seconds = 0.0;       // the whole update, on the render thread
    // It slept on the loader (its lock, I/O): never, by design (the loader's lock is
    // only tried; an update that finds it held leaves the exchange to the
    // next): counted so that a regression shows.
    bool waited = false;
};

struct StreamStats {
    uint32_t tiles = 0;         // of the tileset
    uint32_t resident = 0;      // with content, placed
    uint32_t wanted = 0;        // wanted by the last update's camera (with content)
    uint32_t missing = 0;       // of them not resident (loading, queued, refused or failed)
    uint32_t failed = 0;        // content that could not be loaded (warned once each)
    uint32_t refused = 0;       // wanted but held coarser by the GPU budget
    uint64_t loadedTotal = 0, evictedTotal = 0, placedTotal = 0;
    uint64_t gpuBytes = 0;      // the scene's buffers (never above the budget)
    uint64_t deviceBytes = 0;   // everything allocated on the device now (the renderer's buffers too)
    uint64_t gpuBytesUsed = 0;  // of the pools, by resident tiles
    render::PoolCapacity poolUsed, poolCapacity;  // elements per pool: which one fills first
    uint64_t hostBytes = 0;     // the tile table and the tiles waiting (never above the budget)
    uint64_t hostPeakBytes = 0;
    bool settled = false;       // everything wanted is resident, refused or failed
    // The screen-space error the wanted tiles are chosen by, over the one
    // asked for: above 1 while the GPU budget cannot hold the view's finer tiles.
    float sseScale = 1.0f;
};

class TileStreamer {
public:
    // Throws vedute::Error when the budgets cannot hold the tile table (and
    // on the GPU a first tile), naming the budget and what it must hold, or
    // when the GPU budget is more than the device's memory. Pools larger
    // than the device allows in one buffer are cut to its limit.
    TileStreamer(vk::Context& ctx, models::StreamedTileset tileset, const StreamBudgets& budgets,
                 const models::LoadOptions& opts);
    ~TileStreamer();
    TileStreamer(const TileStreamer&) = delete;
    TileStreamer& operator=(const TileStreamer&) = delete;

    const render::SceneBuffers& scene() const { return *scene_; }
    // The scene as a shared handle (the viewer retires scenes through the renderer's deletion queue).
    std::shared_ptr<render::SceneBuffers> sharedScene() const { return scene_; }
    const models::StreamedTileset& tileset() const { return tileset_; }

    // Before each frame of `cam` (for an image width x height, a poster's
    // whole image): places the tiles that arrived (within the per-frame
    // upload bound, evicting where the pools are full), then asks the
    // loader for what this view wants, coarse levels first. idle() is
    // called once before the first write into the scene (the frames in
    // flight must finish: Renderer::finish).
    StreamUpdate update(const render::Camera& cam, uint32_t width, uint32_t height, float maxScreenSpaceError,
                        const std::function<void()>& idle);
    // update() until settled (or `timeoutSeconds` pass): stills and tests.
    // Returns whether it settled.
    bool settle(const render::Camera& cam, uint32_t width, uint32_t height, float maxScreenSpaceError,
                const std::function<void()>& idle, double timeoutSeconds);
    StreamStats stats() const;
    // The screen-space error the frame's tile selection should use for a
    // requested one: raised while the GPU budget holds no finer tiles (set
    // it in the renderer's FrameSettings before each frame).
    float maxScreenSpaceError(float requested) const { return requested * sseScale_; }
    // Warnings since the last call ("tile 3/1/2: content/x.glb: no such file").
    std::vector<std::string> takeWarnings();
    // The placed object with this identity (what picking returns); nullopt
    // when none is placed there (a part's record, an evicted tile's).
    std::optional<StreamedObject> object(uint32_t identity) const;
    // Tiles evicted so far: a pick from before the count last changed may
    // name records placed again since (the viewer drops it).
    uint64_t evictions() const { return evictionsTotal_; }

private:
    struct TileState;
    void wantTiles(const render::Camera& cam, uint32_t width, uint32_t height, float maxSse);
    void takeArrivals(StreamUpdate& u);
    void placeReady(StreamUpdate& u, const std::function<void()>& idle);
    bool makeRoom(const render::PreparedTile& t, StreamUpdate& u);
    bool refusedNow(const TileState& s) const;
    void adaptLevelOfDetail(uint32_t coarsenable);
    bool couldFit(const render::TileRanges& need) const;
    bool residentBelow(uint32_t tile) const;
    void refreshEmptyTiles(const std::function<void()>& idle);
    render::TileRanges sizesOf(const render::PreparedTile& t) const;
    void dropFacts(std::unordered_map<uint32_t, TileFacts>& facts, uint32_t tile);
    void capPlacedFacts();

    vk::Context& ctx_;
    models::StreamedTileset tileset_;
    StreamBudgets budgets_;
    std::shared_ptr<render::SceneBuffers> scene_;
    std::vector<TileState> state_;
    std::vector<uint32_t> wantedOrder_;  // this frame's wanted tiles, coarse and large first
    std::vector<render::PreparedTile> ready_;
    // What the files say of the objects (keepObjectFacts): of tiles
    // arrived and of tiles placed; their bytes stay held by the loader
    // until the tile is dropped or evicted.
    std::unordered_map<uint32_t, TileFacts> arrivedFacts_, placedFacts_;
    uint64_t placedFactsBytes_ = 0;
    uint64_t factsLimit_ = 0;  // the loaders' host budget (capPlacedFacts keeps placed facts to a quarter)
    uint64_t evictionsTotal_ = 0;
    std::vector<uint32_t> failedTiles_;  // arrived failed, not yet marked empty in the scene
    std::vector<std::string> warnings_;
    uint64_t frame_ = 0;
    uint64_t wantedHash_ = 0;  // of wantedOrder_
    float sseScale_ = 1.0f;    // the wanted tiles' threshold over the requested one (adaptLevelOfDetail)
    uint32_t calmUpdates_ = 0;
    std::optional<render::TileRanges> lastRefused_;  // the sizes of the last tile that did not fit
    std::vector<uint32_t> droppedRequests_;          // scratch: queued tiles the loader never started
    StreamStats totals_;
    std::unique_ptr<TileLoader> loader_;  // last: its threads stop first
};

}  // namespace vedute::stream
