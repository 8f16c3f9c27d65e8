#include "core/xml_checks.hpp"

#include "core/error.hpp"
#include "core/text_position.hpp"

namespace vedute::xml_checks {

namespace {

constexpr size_t kNone = std::string_view::npos;

// The offset just past `end` searched from `from` (text.size() when absent:
// the rest is inside the construct, for pugixml to call unterminated).
size_t pastNext(std::string_view text, size_t from, std::string_view end) {
    const size_t at = text.find(end, from);
    return at == kNone ? text.size() : at + end.size();
}

// The offset just past the '>' closing the tag or declaration whose '<' is
// at `at`: quoted strings skipped, and for declarations '[' ... ']' (a
// DOCTYPE's internal subset, whose own declarations hold '>') too.
size_t pastTag(std::string_view text, size_t at, bool declaration) {
    int brackets = 0;
    for (size_t i = at + 1; i < text.size(); ++i) {
        const char ch = text[i];
        if (ch == '"' || ch == '\'') {
            const size_t close = text.find(ch, i + 1);
            if (close == kNone) return text.size();
            i = close;
        } else if (declaration && ch == '[') {
            ++brackets;
        } else if (declaration && ch == ']' && brackets > 0) {
            --brackets;
        } else if (ch == '>' && brackets == 0) {
            return i + 1;
        }
    }
    return text.size();
}

}  // namespace

size_t findXmlDepthExcess(std::string_view text, int maxDepth) {
    int depth = 0;
    size_t i = 0;
    while ((i = text.find('<', i)) != kNone) {
        const std::string_view rest = text.substr(i);
        if (rest.starts_with("<!--")) {
            i = pastNext(text, i + 4, "-->");
        } else if (rest.starts_with("<![CDATA[")) {
            i = pastNext(text, i + 9, "]]>");
        } else if (rest.starts_with("<?")) {
            i = pastNext(text, i + 2, "?>");
        } else if (rest.starts_with("<!")) {
            i = pastTag(text, i, true);
        } else if (rest.starts_with("</")) {
            if (depth > 0) --depth;  // an unmatched end tag is pugixml's error to report
            i = pastTag(text, i, false);
        } else {
            if (++depth > maxDepth) return i;
            const size_t end = pastTag(text, i, false);
            if (end >= 2 && end <= text.size() && text[end - 1] == '>' && text[end - 2] == '/') --depth;  // <nd/>
            i = end;
        }
    }
    return kNone;
}

void checkXmlDepth(std::string_view text, const std::string& file, int maxDepth) {
    const size_t at = findXmlDepthExcess(text, maxDepth);
    if (at == kNone) return;
    throw Error(file + ": XML nested deeper than " + std::to_string(maxDepth) + " levels (" +
                    lineAndColumn(text, at) + ")",
                kExitUsage);
}

}  // namespace vedute::xml_checks
