#include "core/json_checks.hpp"

#include "core/error.hpp"
#include "core/text_position.hpp"

#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>

namespace vedute::json_checks {

namespace {

// Bytes a terminal must not get raw as \xNN: control characters always,
// and with `ascii` every byte outside printable ASCII (a parser message
// quotes the input's bytes, which need not be UTF-8: a PNG renamed .json).
std::string printable(const std::string& s, bool ascii) {
    static const char* kHex = "0123456789abcdef";
    std::string out;
    out.reserve(s.size());
    for (unsigned char ch : s) {
        if (ch >= 0x20 && ch != 0x7f && (ch < 0x80 || !ascii)) {
            out += char(ch);
        } else {
            out += "\\x";
            out += kHex[ch >> 4];
            out += kHex[ch & 15];
        }
    }
    return out;
}

}  // namespace

size_t findJsonDepthExcess(std::string_view text, int maxDepth) {
    int depth = 0;
    bool inString = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char ch = text[i];
        if (inString) {
            if (ch == '\\') ++i;  // the escaped character (\" or \\) cannot end the string
            else if (ch == '"') inString = false;
        } else if (ch == '"') {
            inString = true;
        } else if (ch == '[' || ch == '{') {
            if (++depth > maxDepth) return i;
        } else if ((ch == ']' || ch == '}') && depth > 0) {
            --depth;  // an unmatched closer is the parser's error to report, not a reason to undercount
        }
    }
    return std::string_view::npos;
}

void checkJsonDepth(std::string_view text, const std::string& file, int maxDepth, const std::string& part) {
    const size_t at = findJsonDepthExcess(text, maxDepth);
    if (at == std::string_view::npos) return;
    throw Error(file + ": JSON nested deeper than " + std::to_string(maxDepth) + " levels (" +
                    (part.empty() ? std::string() : part + ", ") + lineAndColumn(text, at) + ")",
                kExitUsage);
}

// Keys and strings from the file are valid UTF-8 (the parser checks), but
// may hold escaped control characters ("a\nb"): kept off the one line.
void Ctx::fail(const std::string& path, const std::string& why) const {
    throw Error(origin + ": " + printable(path, false) + ": " + printable(why, false));
}

json parse(const std::string& text, const std::string& origin) {
    checkJsonDepth(text, origin);
    try {
        return json::parse(text);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for numbers like 1e400
        // nlohmann's message carries the byte position: keep just that part.
        std::string what = e.what();
        auto pos = what.find("parse error");
        throw Error(origin + ": malformed JSON: " + printable(pos != std::string::npos ? what.substr(pos) : what, true));
    }
}

const char* typeName(const json& j) { return j.type_name(); }

void allowKeys(const Ctx& c, const json& obj, const std::string& path, std::initializer_list<const char*> keys) {
    if (!obj.is_object()) c.fail(path.empty() ? "/" : path, std::string("expected an object, got ") + typeName(obj));
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        bool known = false;
        for (const char* k : keys) known |= it.key() == k;
        if (!known) {
            std::string list;
            for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
            c.fail(path + "/" + it.key(), "unknown key (expected one of: " + list + ")");
        }
    }
}

float number(const Ctx& c, const json& j, const std::string& path, float lo, float hi) {
    if (!j.is_number()) c.fail(path, std::string("expected a number, got ") + typeName(j));
    double v = j.get<double>();
    // Compared as the float it becomes: a bound such as 0.95f lies below the
    // decimal 0.95, which a written style holds for the float 0.95f.
    const bool fits = std::isfinite(v) && std::abs(v) <= double(std::numeric_limits<float>::max());
    const float f = fits ? float(v) : 0.0f;
    if (!fits || f < lo || f > hi) {
        std::ostringstream s;
        s << "must be between " << lo << " and " << hi << " (got " << v << ")";
        c.fail(path, s.str());
    }
    return f;
}

bool boolean(const Ctx& c, const json& j, const std::string& path) {
    if (!j.is_boolean()) c.fail(path, std::string("expected true or false, got ") + typeName(j));
    return j.get<bool>();
}

std::string string(const Ctx& c, const json& j, const std::string& path) {
    if (!j.is_string()) c.fail(path, std::string("expected a string, got ") + typeName(j));
    return j.get<std::string>();
}

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

glm::vec3 color(const Ctx& c, const json& j, const std::string& path) {
    if (j.is_string()) {
        const std::string s = j.get<std::string>();
        bool ok = s.size() == 7 && s[0] == '#';
        for (size_t i = 1; ok && i < s.size(); ++i) ok = std::isxdigit(static_cast<unsigned char>(s[i])) != 0;
        if (!ok) c.fail(path, "expected a colour \"#rrggbb\", got \"" + s + "\"");
        unsigned v = unsigned(std::stoul(s.substr(1), nullptr, 16));
        return {srgbToLinear(float((v >> 16) & 255) / 255.0f), srgbToLinear(float((v >> 8) & 255) / 255.0f),
                srgbToLinear(float(v & 255) / 255.0f)};
    }
    if (j.is_array() && j.size() == 3) {
        glm::vec3 out;
        for (int i = 0; i < 3; ++i) out[i] = srgbToLinear(number(c, j[i], path + "/" + std::to_string(i), 0.0f, 1.0f));
        return out;
    }
    // {"linear": [r, g, b]}: linear values as they are (what render::writeStyle
    // writes for a colour no sRGB value maps to exactly, such as a default).
    if (j.is_object()) {
        allowKeys(c, j, path, {"linear"});
        const json& l = j.contains("linear") ? j["linear"] : json();
        if (!l.is_array() || l.size() != 3) c.fail(path + "/linear", "expected [r, g, b] in 0..1 (linear)");
        glm::vec3 out;
        for (int i = 0; i < 3; ++i) out[i] = number(c, l[i], path + "/linear/" + std::to_string(i), 0.0f, 1.0f);
        return out;
    }
    c.fail(path, std::string("expected a colour \"#rrggbb\" or [r, g, b] in 0..1, got ") + typeName(j));
}

}  // namespace vedute::json_checks
