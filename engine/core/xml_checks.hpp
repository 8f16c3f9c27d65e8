// Checks run on XML text before pugixml builds its tree (the OSM loader):
// a nesting-depth limit found in one pass, without recursion, so a file of
// a few hundred KB with 200,000 nested elements fails at once with a
// message instead of being parsed into a useless tree.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace vedute::xml_checks {

// Deepest element nesting an XML file we read may have. OpenStreetMap XML
// needs 3 (<osm><way><nd/>); 64 leaves room for any wrapper a tool adds.
inline constexpr int kMaxXmlDepth = 64;

// Byte offset of the '<' of the first element that opens level maxDepth + 1,
// or std::string_view::npos. Skips comments, CDATA sections, processing
// instructions, declarations (<!DOCTYPE ...>) and quoted attribute values;
// end tags close a level, empty-element tags (<nd/>) open none. Does not
// validate the XML otherwise (pugixml reports malformed files).
size_t findXmlDepthExcess(std::string_view text, int maxDepth = kMaxXmlDepth);

// Throws vedute::Error (kExitUsage) "<file>: XML nested deeper than <N>
// levels (line L, column C)" when text nests deeper than maxDepth.
void checkXmlDepth(std::string_view text, const std::string& file, int maxDepth = kMaxXmlDepth);

}  // namespace vedute::xml_checks
