// Implicit tiling expanded into explicit tiles: from the root subtree down,
// every available tile (tileAvailability) becomes a Tile with the contents
// its contentAvailability marks; the last level of a subtree leads into the
// child subtrees childSubtreeAvailability marks, down to availableLevels.
// Within a subtree, level L's tiles follow those of levels 0..L-1 and are
// in Morton order (x in bit 0, y in bit 1, z in bit 2 of each digit).
#include "models/tileset_implicit.hpp"

#include "core/error.hpp"

#include <filesystem>

namespace vedute::models::tiles {

namespace fs = std::filesystem;
using json_checks::json;

namespace {

int levels(const json_checks::Ctx& c, const json& j, const char* key, const std::string& path, int hi) {
    const std::string at = path + "/" + key;
    if (!j.contains(key)) c.fail(at, "missing");
    const json& v = j[key];
    if (!v.is_number_integer() || v.get<int64_t>() < 1 || v.get<int64_t>() > hi)
        c.fail(at, "must be an integer from 1 to " + std::to_string(hi));
    return int(v.get<int64_t>());
}

struct Expander {
    const ImplicitTiling& t;
    TreeBudget& budget;
    std::vector<std::string>& warnings;
    uint64_t n;  // children per tile

    std::string path(const std::string& uri, int level, uint64_t x, uint64_t y, uint64_t z) const {
        return (fs::path(t.baseDir) / fillTemplate(uri, level, x, y, z)).lexically_normal().string();
    }

    static std::string tileName(int level, uint64_t x, uint64_t y, uint64_t z, bool octree) {
        std::string s = "tile " + std::to_string(level) + "/" + std::to_string(x) + "/" + std::to_string(y);
        return octree ? s + "/" + std::to_string(z) : s;
    }

    // The subtree rooted at (level, x, y, z) into `root`; false when its file is
    // unreadable or its root tile is not available.
    bool subtree(int level, uint64_t x, uint64_t y, uint64_t z, Tile& root) {
        root.name = tileName(level, x, y, z, t.octree);
        const std::string file = path(t.subtreeUri, level, x, y, z);
        try {
            const Subtree s(file, t);
            if (!s.tile(0)) return false;
            fill(s, 0, 0, level, x, y, z, root);
            return true;
        } catch (const Error& e) {
            warnings.push_back(root.name + ": subtree left out: " + e.what());
            return false;
        }
    }

    // Tile `morton` of relative level `rel` of subtree s, at global (level, x, y, z).
    void fill(const Subtree& s, int rel, uint64_t morton, int level, uint64_t x, uint64_t y, uint64_t z, Tile& tile) {
        uint64_t first = 0;  // index of the first tile of level rel in the subtree
        for (int l = 0, count = 1; l < rel; ++l, count *= int(n)) first += uint64_t(count);
        tile.name = tileName(level, x, y, z, t.octree);
        for (size_t k = 0; k < t.contentUris.size(); ++k)
            if (s.content(k, first + morton)) tile.contents.push_back(path(t.contentUris[k], level, x, y, z));
        if (level + 1 >= t.availableLevels) return;
        for (uint64_t c = 0; c < n; ++c) {
            const uint64_t cx = 2 * x + (c & 1), cy = 2 * y + ((c >> 1) & 1), cz = 2 * z + ((c >> 2) & 1);
            const uint64_t childMorton = morton * n + c;
            Tile child;
            child.transform = tile.transform;
            child.add = tile.add;
            child.geometricError = 0.5 * tile.geometricError;
            child.volume = subdivide(tile.volume, int(c & 1), int((c >> 1) & 1), int((c >> 2) & 1), t.octree);
            if (rel + 1 < t.subtreeLevels) {
                const uint64_t childFirst = first * n + 1;  // first index of level rel + 1
                if (!s.tile(childFirst + childMorton) || !budget.take(warnings)) continue;
                fill(s, rel + 1, childMorton, level + 1, cx, cy, cz, child);
            } else {
                if (!s.childSubtree(childMorton) || !budget.take(warnings)) continue;
                if (!subtree(level + 1, cx, cy, cz, child)) continue;
            }
            tile.children.push_back(std::move(child));
        }
    }
};

}  // namespace

std::string fillTemplate(const std::string& uri, int level, uint64_t x, uint64_t y, uint64_t z) {
    std::string out;
    for (size_t i = 0; i < uri.size();) {
        auto take = [&](const char* key, const std::string& value) {
            const size_t len = std::char_traits<char>::length(key);
            if (uri.compare(i, len, key) != 0) return false;
            out += value;
            i += len;
            return true;
        };
        if (take("{level}", std::to_string(level)) || take("{x}", std::to_string(x)) || take("{y}", std::to_string(y)) ||
            take("{z}", std::to_string(z)))
            continue;
        out += uri[i++];
    }
    return out;
}

ImplicitTiling readImplicitTiling(const json_checks::Ctx& c, const json& j, const std::string& path,
                                  std::vector<std::string> contentUris, const std::string& baseDir) {
    if (!j.is_object()) c.fail(path, std::string("expected an object, got ") + j.type_name());
    ImplicitTiling t;
    if (!j.contains("subdivisionScheme")) c.fail(path + "/subdivisionScheme", "missing");
    const std::string scheme = json_checks::string(c, j["subdivisionScheme"], path + "/subdivisionScheme");
    if (scheme != "QUADTREE" && scheme != "OCTREE")
        c.fail(path + "/subdivisionScheme", "must be \"QUADTREE\" or \"OCTREE\", got \"" + scheme + "\"");
    t.octree = scheme == "OCTREE";
    // Subtree bitstreams hold n^levels bits: at most 2^30 (quadtree 15, octree 10 levels).
    t.subtreeLevels = levels(c, j, "subtreeLevels", path, t.octree ? 10 : 15);
    // Tile coordinates up to 2^31 (and the draft's "maximumLevel" = availableLevels - 1).
    if (!j.contains("availableLevels") && j.contains("maximumLevel") && j["maximumLevel"].is_number_integer()) {
        json copy = j;
        const int64_t maximum = j["maximumLevel"].get<int64_t>();  // -1 for an absurd one: the range check reports it
        copy["availableLevels"] = maximum < 0 || maximum > 1000 ? int64_t(-1) : maximum + 1;
        t.availableLevels = levels(c, copy, "availableLevels", path, 31);
    } else {
        t.availableLevels = levels(c, j, "availableLevels", path, 31);
    }
    const std::string at = path + "/subtrees";
    if (!j.contains("subtrees") || !j["subtrees"].is_object() || !j["subtrees"].contains("uri"))
        c.fail(at + "/uri", "missing");
    t.subtreeUri = json_checks::string(c, j["subtrees"]["uri"], at + "/uri");
    t.contentUris = std::move(contentUris);
    t.baseDir = baseDir;
    return t;
}

void expandImplicit(const ImplicitTiling& t, Tile& root, TreeBudget& budget, std::vector<std::string>& warnings) {
    Expander e{t, budget, warnings, t.octree ? 8u : 4u};
    const std::string name = root.name;
    e.subtree(0, 0, 0, 0, root);  // an unreadable root subtree leaves the tile empty (and warned of)
    root.name = name + " (" + root.name + ")";
}

}  // namespace vedute::models::tiles
