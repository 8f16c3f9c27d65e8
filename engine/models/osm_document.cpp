#include "models/osm_document.hpp"

#include "core/error.hpp"
#include "core/xml_checks.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace vedute::models::osm {

namespace {

namespace fs = std::filesystem;

std::string lineOf(const std::string& text, ptrdiff_t offset) {
    const auto end = text.begin() + std::clamp<ptrdiff_t>(offset, 0, static_cast<ptrdiff_t>(text.size()));
    return "line " + std::to_string(1 + std::count(text.begin(), end, '\n'));
}

Error tooLarge(const std::string& path, const std::string& size, uint64_t maxBytes) {
    return Error(path + ": file too large for an OSM extract (" + size + " bytes; at most " +
                 std::to_string(maxBytes) + ", read whole: cut a smaller extract)");
}

}  // namespace

std::string readText(const std::string& path, uint64_t maxBytes) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw Error(path + ": is a directory, not an OSM file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open file");
    std::string text;
    if (fs::is_regular_file(path, ec)) {
        const uint64_t size = fs::file_size(path, ec);
        if (!ec && size > maxBytes) throw tooLarge(path, std::to_string(size), maxBytes);
        if (!ec) text.reserve(static_cast<size_t>(size));
    }
    char chunk[1 << 16];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
        text.append(chunk, static_cast<size_t>(in.gcount()));
        if (text.size() > maxBytes) throw tooLarge(path, "more than " + std::to_string(maxBytes), maxBytes);
    }
    if (in.bad()) throw Error(path + ": cannot read file");
    return text;
}

pugi::xml_node parseDocument(const std::string& path, const std::string& text, pugi::xml_document& doc) {
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw Error(path + ": empty file (no OSM XML)");
    xml_checks::checkXmlDepth(text, path);
    const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
    if (!parsed)
        throw Error(path + ": malformed XML: " + parsed.description() + " (" + lineOf(text, parsed.offset) + ")");
    const pugi::xml_node root = doc.child("osm");
    if (!root) {
        const pugi::xml_node first = doc.first_child();
        throw Error(path + ": not an OSM XML file (root element <" + std::string(first ? first.name() : "") +
                    ">, expected <osm>)");
    }
    return root;
}

size_t maxRingPoints(size_t fileBytes) { return std::max<size_t>(100'000, fileBytes / 8); }

}  // namespace vedute::models::osm
