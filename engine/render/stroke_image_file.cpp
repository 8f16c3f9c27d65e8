// loadStrokeImage (render/stroke_textures.hpp): a user stroke image read
// through the image module and resampled to the stroke texture size. Apart
// from the procedural strokes so that what parses style files (the fuzz
// build included) needs no image library.
#include "render/stroke_textures.hpp"

#include "core/error.hpp"
#include "image/image_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <utility>

namespace fs = std::filesystem;

namespace vedute::render {

namespace {

constexpr int kW = int(kStrokeTexWidth);
constexpr int kH = int(kStrokeTexHeight);

float clamp01(float x) { return std::clamp(x, 0.0f, 1.0f); }

StrokeImage blankImage() {
    StrokeImage img;
    img.rgba.assign(size_t(img.width) * img.height * 4, 255);
    return img;
}

std::string oneLine(std::string s) {
    for (size_t i = 0; (i = s.find('\n', i)) != std::string::npos;) {
        s.replace(i, 1, "; ");
        i += 2;
    }
    while (!s.empty() && (s.back() == ' ' || s.back() == ';' || s.back() == '\r')) s.pop_back();
    return s.empty() ? std::string("unknown error") : s;
}

// Resampling weights from `src` samples to `dst`: an area (box) filter when
// shrinking, linear interpolation when enlarging.
std::vector<std::vector<std::pair<int, float>>> resampleWeights(int src, int dst) {
    std::vector<std::vector<std::pair<int, float>>> w(static_cast<size_t>(dst));
    const double scale = double(src) / double(dst);
    for (int i = 0; i < dst; ++i) {
        auto& taps = w[size_t(i)];
        if (scale >= 1.0) {
            const double lo = i * scale, hi = (i + 1) * scale;
            for (int j = int(std::floor(lo)); j < int(std::ceil(hi)) && j < src; ++j) {
                const double overlap = std::min(hi, double(j + 1)) - std::max(lo, double(j));
                if (overlap > 0.0) taps.emplace_back(j, float(overlap / scale));
            }
        } else {
            const double c = (i + 0.5) * scale - 0.5;
            const double fl = std::floor(c);
            const float f = float(c - fl);
            const int j0 = std::clamp(int(fl), 0, src - 1), j1 = std::clamp(int(fl) + 1, 0, src - 1);
            taps.emplace_back(j0, 1.0f - f);
            taps.emplace_back(j1, f);
        }
    }
    return w;
}

// Which source channels give colour and alpha: the first three that aren't
// alpha are colour; one (grey) is repeated; none (-1) means white.
struct Channels {
    int count = 0, alpha = -1;
    int colour[3] = {-1, -1, -1};
    bool straight = false;  // alpha not premultiplied
};

// The layout checked for a stroke texture (size, alpha channel).
Channels strokeChannels(const std::string& path, const image::ImageLayout& spec) {
    const int sw = spec.width, sh = spec.height, nch = spec.channels;
    if (sw <= 0 || sh <= 0 || nch <= 0) throw Error(path + ": stroke texture has zero size");
    if (sw > 8192 || sh > 8192)
        throw Error(path + ": stroke texture is too large (" + std::to_string(sw) + "x" + std::to_string(sh) +
                    ", at most 8192 px a side)");
    const int ach = spec.alphaChannel;
    if (ach < 0 || ach >= nch)
        throw Error(path + ": stroke texture has no alpha channel (RGBA or grey+alpha PNG needed)");
    Channels ch;
    ch.count = nch;
    ch.alpha = ach;
    ch.straight = spec.straightAlpha;
    int found = 0;
    for (int c = 0; c < nch && found < 3; ++c)
        if (c != ach) ch.colour[found++] = c;
    for (int c = found; c < 3 && found > 0; ++c) ch.colour[c] = ch.colour[0];
    return ch;
}

// One source row premultiplied into `pre` (RGBA), then resampled to kW
// pixels added into `out`.
void resampleRow(const float* s, int sw, const Channels& ch, const std::vector<std::vector<std::pair<int, float>>>& wx,
                 std::vector<float>& pre, float* out) {
    for (int x = 0; x < sw; ++x) {
        const float* p = s + size_t(x) * size_t(ch.count);
        const float a = clamp01(p[ch.alpha]);
        for (int c = 0; c < 3; ++c) {
            const float v = ch.colour[c] < 0 ? (ch.straight ? 1.0f : a) : clamp01(p[ch.colour[c]]);
            pre[size_t(x) * 4 + size_t(c)] = ch.straight ? v * a : std::min(v, a);
        }
        pre[size_t(x) * 4 + 3] = a;
    }
    for (int x = 0; x < kW; ++x)
        for (const auto& [j, w] : wx[size_t(x)])
            for (int c = 0; c < 4; ++c) out[x * 4 + c] += w * pre[size_t(j) * 4 + size_t(c)];
}

// The columns of the row-resampled image (sh rows of kW premultiplied
// RGBA) resampled to kH and unpremultiplied.
StrokeImage resampleColumns(const std::vector<float>& rows, int sh) {
    const auto wy = resampleWeights(sh, kH);
    StrokeImage img = blankImage();
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            float acc[4] = {0, 0, 0, 0};
            for (const auto& [j, w] : wy[size_t(y)])
                for (int c = 0; c < 4; ++c) acc[c] += w * rows[(size_t(j) * kW + size_t(x)) * 4 + size_t(c)];
            const float a = clamp01(acc[3]);
            uint8_t* p = img.at(uint32_t(x), uint32_t(y));
            for (int c = 0; c < 3; ++c) {
                // Fully transparent pixels keep white so filtering never
                // pulls dark fringes into the stroke.
                const float v = a > 1e-6f ? clamp01(acc[c] / a) : 1.0f;
                p[c] = uint8_t(std::lround(v * 255.0f));
            }
            p[3] = uint8_t(std::lround(a * 255.0f));
        }
    return img;
}

}  // namespace

StrokeImage loadStrokeImage(const std::string& path) {
    auto cannotRead = [&](const std::string& why) {
        return Error(path + ": cannot read stroke texture: " + oneLine(why));
    };
    std::error_code ec;
    if (!fs::exists(path, ec)) throw cannotRead("no such file");
    if (fs::is_directory(path, ec)) throw cannotRead("is a folder");

    // Straight alpha as stored, where the format has it (image::ImageReader
    // asks for it); the reader closes the file on every way out.
    image::ImageReader in(path);
    if (!in.ok()) throw cannotRead(in.error());
    const image::ImageLayout& spec = in.layout();
    const Channels ch = strokeChannels(path, spec);
    const int sw = spec.width, sh = spec.height, nch = spec.channels;

    // Premultiply, resample separably (rows as they are read, then columns),
    // unpremultiply. Scanline files are read in bands so a large image never
    // sits in memory as floats; tiled files are read whole.
    const auto wx = resampleWeights(sw, kW);
    std::vector<float> rows(size_t(sh) * kW * 4, 0.0f);
    std::vector<float> pre(size_t(sw) * 4);
    const int chunk = spec.tiled ? sh : std::max(1, (1 << 20) / std::max(1, sw * nch));
    std::vector<float> src(size_t(sw) * size_t(std::min(chunk, sh)) * size_t(nch));
    for (int y0 = 0; y0 < sh; y0 += chunk) {
        const int y1 = std::min(sh, y0 + chunk);
        if (!in.readRows(y0, y1, src.data())) throw cannotRead(in.error());
        for (int y = y0; y < y1; ++y)
            resampleRow(&src[size_t(y - y0) * size_t(sw) * size_t(nch)], sw, ch, wx, pre, &rows[size_t(y) * kW * 4]);
    }
    in.close();
    return resampleColumns(rows, sh);
}

}  // namespace vedute::render
