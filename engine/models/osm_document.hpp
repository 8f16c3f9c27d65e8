// The OSM XML file read and parsed, with its limits checked first: the file
// size, then the nesting depth (xml_checks, no recursion) before pugixml
// builds its tree. Internal to engine/models.
#pragma once

#include <pugixml.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

namespace vedute::models::osm {

// Largest .osm file read: it is held whole, and pugixml's tree takes a few
// times its size again. Far above a city's building extract (tens of MB);
// a country's full extract is for osmium to cut first.
inline constexpr uint64_t kMaxFileBytes = uint64_t(1) << 30;

// The file's bytes; throws "<path>: ..." for a folder, a file that cannot
// be opened or read, and one larger than maxBytes (checked before reading
// where the size is known, else as it is read: pipes, devices).
std::string readText(const std::string& path, uint64_t maxBytes = kMaxFileBytes);

// The <osm> root of text parsed into doc; throws "<path>: ..." for an empty
// file, nesting deeper than xml_checks::kMaxXmlDepth, malformed XML or
// another root element.
pugi::xml_node parseDocument(const std::string& path, const std::string& text, pugi::xml_document& doc);

// Most building ring corners (over all buildings, relation members counted
// in each relation that lists them) a file of `fileBytes` may ask for: no
// extract comes near one per 8 bytes (each corner is a <nd ref="..."/> of
// 13 bytes at least; real extracts carry 30 to 900 bytes a corner), but a
// way listed by thousands of relations does.
size_t maxRingPoints(size_t fileBytes);

}  // namespace vedute::models::osm
