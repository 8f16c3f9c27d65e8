// The streamer's background loaders (issue 15): threads that load the
// tiles of a queue the render thread replaces, and prepare them for the
// GPU (render::prepareTile). The render thread never blocks on them: it
// only tries their lock, and an update that finds it held leaves the
// exchange to the next one.
#pragma once

#include "models/model.hpp"
#include "models/tileset_stream.hpp"
#include "render/tile_content.hpp"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace vedute::stream {

// What a tile's file says of its objects, by object in the tile (the
// viewer's selection window): kept only when asked for (StreamBudgets::keepObjectFacts).
struct TileFacts {
    std::vector<std::string> names;
    models::ObjectAttributes attributes;
    uint64_t bytes() const;
};

class TileLoader {
public:
    struct Arrival {
        uint32_t tile = 0;
        std::optional<render::PreparedTile> prepared;  // empty: failed
        std::string error;                             // why, one line naming the tile
        std::vector<std::string> warnings;
        std::optional<TileFacts> facts;                // when kept (its bytes held until released)
    };

    // limit: host bytes of tiles loaded and not yet released that the
    // loaders stop at (each thread may hold one more while loading it).
    // Throws vedute::Error when a thread cannot be started.
    TileLoader(const models::StreamedTileset& tileset, const models::LoadOptions& opts, uint64_t limit,
               unsigned threads, bool keepFacts = false);
    ~TileLoader();
    TileLoader(const TileLoader&) = delete;
    TileLoader& operator=(const TileLoader&) = delete;

    // Without waiting: what arrived (appended to `out`), and the queue
    // replaced by `queue` less the tiles being loaded now (the old queue's
    // tiles `queue` leaves out go to `dropped`). False, and nothing done,
    // when a loader holds the lock. blocked: whether the try slept (the
    // render thread's only possible wait on the loaders).
    bool tryExchange(std::vector<Arrival>& out, const std::vector<uint32_t>* queue, std::vector<uint32_t>& dropped,
                     bool* blocked = nullptr);
    // Host bytes of arrivals given back (placed or dropped): the loaders may load more.
    void release(uint64_t bytes);
    uint64_t heldBytes() const { return held_.load(); }  // arrived, not yet released
    bool arrivalsWaiting() const { return waiting_.load() > 0; }

private:
    void run();
    void stopThreads();
    Arrival load(uint32_t tile) const;

    const models::StreamedTileset& tileset_;
    models::LoadOptions opts_;
    uint64_t limit_;
    bool keepFacts_;
    std::mutex m_;
    std::condition_variable wake_;
    std::deque<uint32_t> queue_;
    std::vector<Arrival> arrivals_;
    std::vector<uint32_t> inFlight_;  // being loaded
    bool stop_ = false;
    std::atomic<uint64_t> held_{0};
    std::atomic<size_t> waiting_{0};
    std::vector<std::thread> threads_;
};

}  // namespace vedute::stream
