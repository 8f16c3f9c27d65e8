// tileset.json (3D Tiles 1.0 and 1.1) into the tile tree: the explicit
// tree, transforms composed down it in double, content.uri (1.0: url) and
// contents[] (1.1), external tilesets (a content that is itself a tileset:
// read in place of that content, to a depth of kMaxExternalDepth, a cycle
// being a warning) and implicit tiling (tileset_implicit.cpp).
#include "models/tileset_tree.hpp"

#include "core/error.hpp"
#include "core/file_read.hpp"
#include "core/json_checks.hpp"
#include "models/gltf_common.hpp"
#include "models/tileset_implicit.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace vedute::models::tiles {

namespace fs = std::filesystem;
using json_checks::json;

bool TreeBudget::take(std::vector<std::string>& warnings) {
    if (tiles < kMaxTiles) {
        ++tiles;
        return true;
    }
    if (!cutOff) warnings.push_back("more than " + std::to_string(kMaxTiles) + " tiles: the rest left out");
    cutOff = true;
    return false;
}

namespace {

inline constexpr uint64_t kMaxTilesetBytes = uint64_t(512) << 20;

struct Reader {
    std::vector<std::string>& warnings;
    TreeBudget budget;
    std::vector<std::string> chain;  // canonical paths of the tilesets being read (cycle check)
};

glm::dmat4 readTransform(const json_checks::Ctx& c, const json& j, const std::string& path) {
    if (!j.is_array() || j.size() != 16)
        c.fail(path, "must be an array of 16 numbers (a column-major 4x4 matrix), got " +
                         (j.is_array() ? std::to_string(j.size()) + " numbers" : std::string(j.type_name())));
    glm::dmat4 m(1.0);
    for (int k = 0; k < 16; ++k) {
        const json& v = j[size_t(k)];
        if (!v.is_number() || !std::isfinite(v.get<double>()))
            c.fail(path + "/" + std::to_string(k), "must be a finite number");
        m[k / 4][k % 4] = v.get<double>();
    }
    return m;
}

bool readRefine(const json_checks::Ctx& c, const json& tile, const std::string& path, bool inherited) {
    if (!tile.contains("refine")) return inherited;
    const std::string r = json_checks::string(c, tile["refine"], path + "/refine");
    if (r == "ADD" || r == "add") return true;
    if (r == "REPLACE" || r == "replace") return false;
    c.fail(path + "/refine", "must be \"ADD\" or \"REPLACE\", got \"" + r + "\"");
}

// A tile's geometricError (0 when missing, as for a leaf).
double readGeometricError(const json_checks::Ctx& c, const json& tile, const std::string& path) {
    if (!tile.contains("geometricError")) return 0.0;
    const json& v = tile["geometricError"];
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0.0)
        c.fail(path + "/geometricError", "must be a finite number, at least 0");
    return v.get<double>();
}

// A URI relative to the tileset as a file path: %XX decoded, query and
// fragment dropped.
std::string uriPath(const std::string& uri) {
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        const char ch = uri[i];
        if (ch == '?' || ch == '#') break;
        if (ch == '%' && i + 2 < uri.size() && std::isxdigit((unsigned char)uri[i + 1]) &&
            std::isxdigit((unsigned char)uri[i + 2])) {
            out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += ch;
        }
    }
    return out;
}

// content (uri, or 1.0's url) and contents[]: the URIs with their JSON paths.
std::vector<std::pair<std::string, std::string>> contentUris(const json_checks::Ctx& c, const json& tile,
                                                             const std::string& path) {
    std::vector<std::pair<std::string, std::string>> out;
    auto one = [&](const json& content, const std::string& at) {
        if (!content.is_object()) c.fail(at, std::string("expected an object, got ") + content.type_name());
        const char* key = content.contains("uri") ? "uri" : content.contains("url") ? "url" : nullptr;
        if (!key) c.fail(at, "has no \"uri\"");
        out.emplace_back(json_checks::string(c, content[key], at + "/" + key), at);
    };
    if (tile.contains("content")) one(tile["content"], path + "/content");
    if (tile.contains("contents")) {
        const json& list = tile["contents"];
        if (!list.is_array()) c.fail(path + "/contents", std::string("expected an array, got ") + list.type_name());
        for (size_t k = 0; k < list.size(); ++k) one(list[k], path + "/contents/" + std::to_string(k));
    }
    return out;
}

bool isJsonUri(const std::string& uri) {
    const std::string p = gltf::lower(uriPath(uri));
    return p.size() >= 5 && p.compare(p.size() - 5, 5, ".json") == 0;
}

Tile readFile(Reader& r, const std::string& file, const glm::dmat4& parent, bool parentAdd, const std::string& prefix);

Tile readTile(Reader& r, const json_checks::Ctx& c, const json& j, const std::string& path, const glm::dmat4& parent,
              bool parentAdd, const std::string& prefix) {
    if (!j.is_object()) c.fail(path, std::string("a tile must be an object, got ") + j.type_name());
    Tile t;
    t.name = prefix + path;
    t.transform = j.contains("transform") ? parent * readTransform(c, j["transform"], path + "/transform") : parent;
    t.add = readRefine(c, j, path, parentAdd);
    t.geometricError = readGeometricError(c, j, path);
    if (j.contains("boundingVolume")) t.volume = readBoundingVolume(c, j["boundingVolume"], path + "/boundingVolume");
    const fs::path dir = fs::path(c.origin).parent_path();
    const auto uris = contentUris(c, j, path);
    if (j.contains("implicitTiling")) {
        std::vector<std::string> templates;
        for (const auto& [uri, at] : uris) templates.push_back(uriPath(uri));
        const ImplicitTiling tiling = readImplicitTiling(c, j["implicitTiling"], path + "/implicitTiling",
                                                         std::move(templates), dir.string());
        expandImplicit(tiling, t, r.budget, r.warnings);
        return t;  // an implicit root's children are all implicit
    }
    for (const auto& [uri, at] : uris) {
        const std::string file = (dir / uriPath(uri)).lexically_normal().string();
        if (!isJsonUri(uri)) {
            t.contents.push_back(file);
            continue;
        }
        try {  // an external tileset: its root is this tile's child
            if (r.budget.take(r.warnings)) t.children.push_back(readFile(r, file, t.transform, t.add, file + ": "));
        } catch (const Error& e) {
            r.warnings.push_back(t.name + ": external tileset " + file + " left out: " + e.what());
        }
    }
    if (j.contains("children")) {
        const json& kids = j["children"];
        if (!kids.is_array()) c.fail(path + "/children", std::string("expected an array, got ") + kids.type_name());
        for (size_t k = 0; k < kids.size(); ++k) {
            if (!r.budget.take(r.warnings)) break;
            t.children.push_back(readTile(r, c, kids[k], path + "/children/" + std::to_string(k), t.transform, t.add, prefix));
        }
    }
    return t;
}

void checkAsset(const json_checks::Ctx& c, const json& doc) {
    if (!doc.is_object()) c.fail("/", std::string("a tileset must be a JSON object, got ") + doc.type_name());
    if (!doc.contains("root")) c.fail("/root", "missing (not a 3D Tiles tileset)");
    if (!doc.contains("asset") || !doc["asset"].is_object()) c.fail("/asset", "missing or not an object");
    const json& asset = doc["asset"];
    if (!asset.contains("version")) c.fail("/asset/version", "missing");
    const std::string v = json_checks::string(c, asset["version"], "/asset/version");
    if (v != "1.0" && v != "1.1" && v != "0.0")
        c.fail("/asset/version", "3D Tiles " + v + " is not supported (only 1.0 and 1.1)");
}

Tile readFile(Reader& r, const std::string& file, const glm::dmat4& parent, bool parentAdd, const std::string& prefix) {
    std::error_code ec;
    const std::string canonical = fs::weakly_canonical(file, ec).string();
    if (std::find(r.chain.begin(), r.chain.end(), canonical) != r.chain.end())
        throw Error(file + ": external tilesets form a cycle (it includes itself)");
    if (int(r.chain.size()) > kMaxExternalDepth)
        throw Error(file + ": external tilesets nested deeper than " + std::to_string(kMaxExternalDepth));
    if (!fs::exists(file, ec)) throw Error(file + ": no such file");
    const json doc = json_checks::parse(readSmallFile(file, "tileset", kMaxTilesetBytes), file);
    const json_checks::Ctx c{file};
    checkAsset(c, doc);
    r.chain.push_back(canonical);
    Tile root = readTile(r, c, doc["root"], "/root", parent, parentAdd, prefix);
    r.chain.pop_back();
    return root;
}

}  // namespace

bool looksLikeTileset(const std::string& path) {
    const std::string name = gltf::lower(fs::path(path).filename().string());
    if (name.size() < 5 || name.compare(name.size() - 5, 5, ".json") != 0) return false;
    if (name.find("tileset") != std::string::npos) return true;
    // The top level's keys: a tileset's "asset" and "root" come early; CityJSON has neither "root" nor an asset object.
    std::ifstream in(path, std::ios::binary);
    std::string head(64 * 1024, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(size_t(in.gcount()));
    if (in.gcount() < std::streamsize(64 * 1024)) {  // whole file read: parse it
        if (json_checks::findJsonDepthExcess(head) != std::string_view::npos) return false;
        try {
            const json doc = json::parse(head);
            return doc.is_object() && doc.contains("asset") && doc["asset"].is_object() && doc.contains("root") &&
                   doc["root"].is_object();
        } catch (const json::exception&) {
            return false;
        }
    }
    return head.find("\"asset\"") != std::string::npos && head.find("\"root\"") != std::string::npos &&
           head.find("\"CityJSON\"") == std::string::npos;
}

Tile readTileset(const std::string& path, std::vector<std::string>& warnings) {
    Reader r{warnings, {}, {}};
    r.budget.take(warnings);
    return readFile(r, path, glm::dmat4(1.0), false, "");
}

}  // namespace vedute::models::tiles
