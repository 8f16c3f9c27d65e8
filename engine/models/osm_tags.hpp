// OpenStreetMap tag values as the OSM loader reads them: building tags,
// lengths ("12 m", "40 ft", "12'6\""), level counts, and the heights of
// one building. Internal to engine/models.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>

namespace vedute::models::osm {

using Tags = std::map<std::string, std::string>;

std::string trim(std::string s);
std::string lower(std::string s);

// building=* or building:part=*: any value but "no".
bool isBuildingValue(const Tags& t, const char* key);
// A length tag in metres: "12", "12 m", "12.5m", "40 ft", "40'", "12'6\"".
std::optional<double> parseLength(const std::string& raw);
// A count such as building:levels, 0..500.
std::optional<double> parseCount(const std::string& raw);

// The tag's value, when present and not blank.
std::optional<std::string> tag(const Tags& t, const char* key);

// The height tags of a building; unreadable values count in `badTags`.
struct Heights {
    std::optional<double> height, levels, minHeight, minLevel, roofHeight, roofLevels;
};
Heights readHeights(const Tags& t, size_t& badTags);

}  // namespace vedute::models::osm
