#include "stream/tile_loader.hpp"

#include "core/error.hpp"
#include "core/thread_wait.hpp"

#include <algorithm>
#include <chrono>
#include <system_error>

namespace vedute::stream {

uint64_t TileFacts::bytes() const {
    uint64_t n = names.capacity() * sizeof(std::string) + attributes.bytes();
    for (const std::string& s : names) n += s.capacity() > 15 ? s.capacity() : 0;  // past the small-string buffer
    return n;
}

TileLoader::TileLoader(const models::StreamedTileset& tileset, const models::LoadOptions& opts, uint64_t limit,
                       unsigned threads, bool keepFacts)
    : tileset_(tileset), opts_(opts), limit_(limit), keepFacts_(keepFacts) {
    opts_.progress = {};
    try {
        for (unsigned k = 0; k < std::max(1u, threads); ++k) threads_.emplace_back([this] { run(); });
    } catch (const std::system_error& e) {
        stopThreads();  // those started so far
        throw Error(std::string("cannot start the tile loader threads: ") + e.what());
    }
}

TileLoader::~TileLoader() { stopThreads(); }

void TileLoader::stopThreads() {
    {
        std::lock_guard lock(m_);
        stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : threads_)
        if (t.joinable()) t.join();
    threads_.clear();
}

void TileLoader::run() {
    for (;;) {
        uint32_t tile = 0;
        {
            std::unique_lock lock(m_);
            // A timed wait: release() lowers held_ without the lock (the
            // render thread never waits for it), so its wake-up may come
            // between this check and the wait.
            while (!wake_.wait_for(lock, std::chrono::milliseconds(20),
                                   [&] { return stop_ || (!queue_.empty() && held_.load() < limit_); })) {
            }
            if (stop_) return;
            tile = queue_.front();
            queue_.pop_front();
            inFlight_.push_back(tile);
        }
        Arrival a = load(tile);
        std::lock_guard lock(m_);
        inFlight_.erase(std::find(inFlight_.begin(), inFlight_.end(), tile));
        held_ += (a.prepared ? a.prepared->hostBytes() : 0) + (a.facts ? a.facts->bytes() : 0);
        arrivals_.push_back(std::move(a));
        waiting_ = arrivals_.size();
    }
}

TileLoader::Arrival TileLoader::load(uint32_t tile) const {
    Arrival a;
    a.tile = tile;
    try {
        models::LoadedModel m = models::loadStreamedTile(tileset_, tile, opts_);
        a.warnings = std::move(m.warnings);
        a.prepared = render::prepareTile(m.mesh, tile);
        if (keepFacts_) {
            m.attributes.shrink();
            a.facts = TileFacts{std::move(m.objectNames), std::move(m.attributes)};
        }
    } catch (const Error& e) {
        a.error = e.what();
    } catch (const std::bad_alloc&) {
        a.error = tileset_.names[tile] + ": out of memory while loading its content";
    } catch (const std::exception& e) {
        a.error = tileset_.names[tile] + ": cannot load its content: " + e.what();
    } catch (...) {
        a.error = tileset_.names[tile] + ": cannot load its content";
    }
    return a;
}

bool TileLoader::tryExchange(std::vector<Arrival>& out, const std::vector<uint32_t>* queue,
                             std::vector<uint32_t>& dropped, bool* blocked) {
    const BlockingProbe probe;
    std::unique_lock lock(m_, std::try_to_lock);
    if (blocked) *blocked = probe.blocked();
    if (!lock.owns_lock()) return false;
    for (Arrival& a : arrivals_) out.push_back(std::move(a));
    arrivals_.clear();
    waiting_ = 0;
    if (queue) {
        // The old queue's tiles the new one leaves out; the new one without
        // those a loader is on already or that just arrived.
        for (uint32_t t : queue_)
            if (std::find(queue->begin(), queue->end(), t) == queue->end()) dropped.push_back(t);
        queue_.clear();
        auto arrived = [&](uint32_t t) {
            return std::any_of(out.begin(), out.end(), [&](const Arrival& a) { return a.tile == t; });
        };
        for (uint32_t t : *queue)
            if (std::find(inFlight_.begin(), inFlight_.end(), t) == inFlight_.end() && !arrived(t)) queue_.push_back(t);
    }
    lock.unlock();
    wake_.notify_all();
    return true;
}

void TileLoader::release(uint64_t bytes) {
    uint64_t now = held_.load();
    while (!held_.compare_exchange_weak(now, now - std::min(now, bytes))) {
    }
    wake_.notify_all();
}

}  // namespace vedute::stream
