// loadTileset: the tile tree read (tileset_reader, tileset_implicit), its
// finest available tiles chosen and their contents loaded
// (tileset_content), merged into one model.
#include "models/tileset_loader.hpp"

#include "core/error.hpp"
#include "models/gltf_common.hpp"
#include "models/tileset_content.hpp"
#include "models/tileset_levels.hpp"
#include "models/tileset_tree.hpp"

#include <new>

namespace vedute::models {

namespace {

using tiles::Tile;
using tiles::TileContent;

size_t countContents(const Tile& t) {
    size_t n = t.contents.size();
    for (const auto& c : t.children) n += countContents(c);
    return n;
}

struct Selector {
    const LoadOptions& opts;
    std::vector<TileContent>& loaded;
    std::vector<std::string>& warnings;
    size_t total, tried = 0;
    uint64_t triangles = 0;  // of the contents loaded so far: the merge's 32-bit indices and memory
    bool overBudget = false;

    // The tile's own contents; whether any loaded.
    bool loadOwn(const Tile& t) {
        bool any = false;
        for (const auto& file : t.contents) {
            reportProgress(opts, 0.9f * float(++tried) / float(std::max<size_t>(total, 1)));
            if (overBudget) return any;
            try {
                LoadedModel m = tiles::loadTileContent(file, opts);
                if (triangles + m.mesh.indices.size() / 3 > gltf::kMaxTriangles) {
                    overBudget = true;
                    warnings.push_back(t.name + ": " + file + ": and the contents after it left out: the tileset has more than " +
                                       std::to_string(gltf::kMaxTriangles) + " triangles");
                    return any;
                }
                triangles += m.mesh.indices.size() / 3;
                loaded.push_back(TileContent{std::move(m), t.transform, file});
                any = true;
            } catch (const Error& e) {
                warnings.push_back(t.name + ": " + e.what());
            }
        }
        return any;
    }

    // The finest available content under t (see loadTileset); whether any loaded.
    bool select(const Tile& t) {
        bool any = t.add && loadOwn(t);
        bool below = false;
        for (const auto& c : t.children) below |= select(c);
        if (!t.add && !below) any = loadOwn(t);
        return any || below;
    }
};

}  // namespace

bool isTileset(const std::string& path) { return tiles::looksLikeTileset(path); }

namespace {

// The merged model with the reader's warnings before its own.
LoadedModel finish(const std::string& path, LoadedModel model, std::vector<std::string>& warnings) {
    warnings.insert(warnings.end(), model.warnings.begin(), model.warnings.end());
    model.warnings = std::move(warnings);
    if (model.mesh.indices.empty()) throw Error(path + ": the tiles hold no triangles, nothing to draw");
    return model;
}

LoadedModel loadWhole(const std::string& path, const LoadOptions& opts) {
    std::vector<std::string> warnings;
    const Tile root = tiles::readTileset(path, warnings);
    if (opts.tileLod) {
        LoadedModel model = tiles::loadTileLevels(root, path, opts, warnings);
        return finish(path, std::move(model), warnings);
    }
    std::vector<TileContent> loaded;
    Selector s{opts, loaded, warnings, countContents(root)};
    s.select(root);
    if (loaded.empty()) {
        const std::string first = warnings.empty() ? std::string() : " (first: " + warnings.front() + ")";
        if (s.total == 0) throw Error(path + ": no tile has content, nothing to draw" + first);
        throw Error(path + ": none of the " + std::to_string(s.total) + " content files could be loaded" + first);
    }
    return finish(path, tiles::mergeTileContents(loaded), warnings);
}

}  // namespace

LoadedModel loadTileset(const std::string& path, const LoadOptions& opts) {
    try {
        return loadWhole(path, opts);
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw Error(path + ": out of memory while loading the tileset");
    } catch (const std::exception& e) {  // filesystem and JSON library errors; a cancellation passes through
        throw Error(path + ": cannot load the tileset: " + e.what());
    }
}

}  // namespace vedute::models
