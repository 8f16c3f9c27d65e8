#include "render/stroke_textures.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>

namespace vedute::render {

namespace {

constexpr int kW = int(kStrokeTexWidth);
constexpr int kH = int(kStrokeTexHeight);
constexpr float kCentre = float(kH) * 0.5f;  // pixel-space y of v = 0.5

// ---------------------------------------------------------------------------
// Deterministic noise. Everything is a pure function of integer lattice
// coordinates, so a texture is the same bytes on every run. Noise along u is
// periodic with the texture width, so the middle image tiles seamlessly and
// the caps (which sample the same field) join it without a seam.

uint32_t mix32(uint32_t h) {  // "lowbias32" finaliser
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

uint32_t hash3(uint32_t x, uint32_t y, uint32_t seed) {
    uint32_t h = mix32(seed + 0x9e3779b9u);
    h = mix32(h ^ (x + 0x7f4a7c15u));
    return mix32(h ^ (y + 0x632be5abu));
}

float unit(uint32_t h) { return float(h >> 8) * (1.0f / 16777216.0f); }  // [0, 1)

float clamp01(float x) { return std::clamp(x, 0.0f, 1.0f); }
float smooth01(float x) {
    x = clamp01(x);
    return x * x * (3.0f - 2.0f * x);
}
float smoothstep(float e0, float e1, float x) { return smooth01((x - e0) / (e1 - e0)); }

int wrapX(int i, int period) { return ((i % period) + period) % period; }

// Per-pixel white noise in [0, 1); x wraps with the texture width.
float white(int x, int y, uint32_t seed) { return unit(hash3(uint32_t(wrapX(x, kW)), uint32_t(y + 4096), seed)); }

// Value noise in [0, 1) on a lattice of cellX x cellY pixels, periodic in x
// with the texture width (cellX must divide it).
float valueNoise(float x, float y, int cellX, float cellY, uint32_t seed) {
    const int period = kW / cellX;
    const float fx = x / float(cellX), fy = y / cellY;
    const float flx = std::floor(fx), fly = std::floor(fy);
    const int ix = int(flx), iy = int(fly);
    const float tx = smooth01(fx - flx), ty = smooth01(fy - fly);
    const uint32_t x0 = uint32_t(wrapX(ix, period)), x1 = uint32_t(wrapX(ix + 1, period));
    const uint32_t y0 = uint32_t(iy + 4096), y1 = uint32_t(iy + 4097);
    const float a = unit(hash3(x0, y0, seed)), b = unit(hash3(x1, y0, seed));
    const float c = unit(hash3(x0, y1, seed)), d = unit(hash3(x1, y1, seed));
    const float top = a + (b - a) * tx, bottom = c + (d - c) * tx;
    return top + (bottom - top) * ty;
}

// 1-D periodic noise along u, in [-1, 1].
float snoise1(float x, int cell, uint32_t seed) { return 2.0f * valueNoise(x, 0.5f, cell, 1.0f, seed) - 1.0f; }

// Coverage of a band of half-width hw at distance d from its centre line,
// antialiased over `soft` pixels.
float band(float d, float hw, float soft) { return clamp01(0.5f + (hw - d) / soft); }

// ---------------------------------------------------------------------------
// The strokes. Each fills one column of alpha (kH values, row 0 first) for
// the pixel-centre position px along the texture and the image it is for.
// Per-column quantities (width, centre line, pressure) are computed once per
// column. `t` is the distance from the stroke's tip in cap lengths: 0 at the
// outer end of a cap, 1 where the cap joins the middle (and in the middle).

enum class Part { Start, Middle, End };

float tipDistance(float px, Part part) {
    const float u = px / float(kW);
    switch (part) {
    case Part::Start: return u;
    case Part::End: return 1.0f - u;
    case Part::Middle: break;
    }
    return 1.0f;
}

float rowCentre(int y) { return float(y) + 0.5f; }

// Clean technical pen: crisp, near-constant width, pointed tapers.
void inkColumn(float px, Part part, float* a) {
    const float t = tipDistance(px, part);
    const float s = clamp01((t - 0.03f) / 0.6f);
    const float wf = 1.0f - std::pow(1.0f - s, 2.5f);
    const float hw = 12.4f * (1.0f + 0.035f * snoise1(px, 64, 11)) * wf;
    const float centre = kCentre + 0.35f * snoise1(px, 128, 12);
    const float fade = clamp01(hw);  // sub-pixel tip fades out
    for (int y = 0; y < kH; ++y) a[y] = band(std::abs(rowCentre(y) - centre), hw, 1.0f) * fade;
}

// Graphite: thin, light, grainy paper tooth, slightly wandering and uneven.
void pencilColumn(float px, Part part, float* a) {
    const int x = int(px);
    const float t = tipDistance(px, part);
    const float wf = 0.35f + 0.65f * smooth01(t / 0.75f);
    const float capPressure = smooth01((t - 0.01f) / 0.6f);
    const float hw = 4.6f * (1.0f + 0.15f * snoise1(px, 64, 21)) * wf;
    const float centre = kCentre + 1.0f * snoise1(px, 128, 22) + 0.35f * snoise1(px, 16, 23);
    const float pressure = (0.84f + 0.14f * snoise1(px, 64, 24)) * capPressure;
    const float invHw = 1.0f / std::max(hw, 0.5f);
    for (int y = 0; y < kH; ++y) {
        const float py = rowCentre(y);
        const float d = std::abs(py - centre);
        const float body = band(d, hw + 0.6f, 2.0f);
        if (body <= 0.0f) {
            a[y] = 0.0f;
            continue;
        }
        // Paper tooth: fine isotropic grain plus faint streaks along the stroke.
        const float tooth = 0.55f * white(x, y, 25) + 0.25f * valueNoise(px, py, 4, 1.0f, 26) +
                            0.2f * valueNoise(px, py, 16, 1.5f, 27);
        const float r = d * invHw;
        const float cover = pressure * (1.0f - 0.3f * r * r);  // lighter at the edges
        const float thr = 1.2f - cover;
        a[y] = body * (0.2f + 0.8f * smoothstep(thr - 0.22f, thr + 0.22f, tooth)) * cover;
    }
}

// Wet brush: wide, pressure-varying body, bristle streaks along the stroke,
// a round touch-down at the start and a long, dry, feathered lift-off.
void brushColumn(float px, Part part, float* a) {
    const float t = tipDistance(px, part);
    float wf = 1.0f, feather = 1.0f, dry = 0.0f;
    if (part == Part::Start) {
        const float s = clamp01((t - 0.02f) / 0.3f);
        wf = std::sqrt(1.0f - (1.0f - s) * (1.0f - s));
        feather = smoothstep(0.0f, 0.08f, t);
        dry = 0.2f * (1.0f - smooth01(t / 0.3f));
    } else if (part == Part::End) {
        const float s = clamp01((t - 0.01f) / 0.85f);
        wf = std::pow(s, 0.7f);
        feather = smoothstep(0.0f, 0.25f, t);
        dry = 0.75f * (1.0f - smooth01(t / 0.95f));
    }
    const float centre = kCentre + 0.6f * snoise1(px, 128, 31);
    const float hw = 13.0f * (1.0f + 0.07f * snoise1(px, 128, 32) + 0.03f * snoise1(px, 32, 33)) * wf;
    const float ragged = 0.7f * std::min(1.0f, hw);
    const float edgeTop = hw + ragged * snoise1(px, 8, 34), edgeBottom = hw + ragged * snoise1(px, 8, 35);
    const float pressure = 0.95f + 0.05f * snoise1(px, 64, 37);
    const float invHw = 1.0f / std::max(hw, 0.5f);
    for (int y = 0; y < kH; ++y) {
        const float py = rowCentre(y);
        const float d = std::abs(py - centre);
        const float body = band(d, py < centre ? edgeTop : edgeBottom, 1.3f);
        if (body <= 0.0f) {
            a[y] = 0.0f;
            continue;
        }
        // Bristles: narrow across the stroke, long along it.
        const float bristle = 0.6f * valueNoise(px, py, 64, 1.3f, 38) + 0.4f * valueNoise(px, py, 32, 0.8f, 39);
        const float r = d * invHw;
        const float dryThr = dry + 0.3f * r * r * r * r;  // the flanks and the tail dry out first
        const float dryMask = smoothstep(dryThr - 0.07f, dryThr + 0.07f, bristle);
        a[y] = body * pressure * (0.68f + 0.32f * smoothstep(0.2f, 0.75f, bristle)) * dryMask * feather;
    }
}

// Clean dashes with round ends: four 40-px dashes per 256-px tile, centred on
// x = 0, 64, 128, 192 (and 256), so the tile seam cuts a dash in half. The
// start cap drops the dash at x = 0 (the line begins with a dash end), the
// end cap drops the one at x = 256.
void dashedColumn(float px, Part part, float* a) {
    constexpr float kPeriod = 64.0f, kHalfLen = 20.0f;
    const int k = int(std::floor(px / kPeriod + 0.5f));
    const bool dropped = (part == Part::Start && k == 0) || (part == Part::End && k == kW / int(kPeriod));
    const float hw = 9.0f * (1.0f + 0.02f * snoise1(px, 64, 41));
    const float centre = kCentre + 0.25f * snoise1(px, 128, 42);
    const float along = std::max(0.0f, std::abs(px - float(k) * kPeriod) - (kHalfLen - hw));
    for (int y = 0; y < kH; ++y) {
        const float dy = rowCentre(y) - centre;
        a[y] = dropped ? 0.0f : band(std::sqrt(along * along + dy * dy), hw, 1.0f);
    }
}

// Dry charcoal: ragged edges, heavy grain, broken patches.
void charcoalColumn(float px, Part part, float* a) {
    const int x = int(px);
    const float t = tipDistance(px, part);
    const float wf = 0.45f + 0.55f * smooth01(t / 0.55f);
    const float capDensity = smooth01((t - 0.02f) / 0.65f);
    const float hw = 11.0f * (1.0f + 0.1f * snoise1(px, 128, 51)) * wf;
    const float centre = kCentre + 0.8f * snoise1(px, 64, 52);
    float pressure = 0.9f + 0.1f * snoise1(px, 64, 55);
    const float brk = valueNoise(px, 0.5f, 32, 1.0f, 56);  // dry skips across the stroke
    pressure *= 1.0f - 0.55f * smoothstep(0.6f, 0.85f, brk);
    const float invHw = 1.0f / std::max(hw, 0.5f);
    for (int y = 0; y < kH; ++y) {
        const float py = rowCentre(y);
        const float d = std::abs(py - centre);
        const float ragged =
            2.0f * (2.0f * valueNoise(px, py, 4, 2.0f, 53) - 1.0f) + 0.8f * (2.0f * white(x, y, 54) - 1.0f);
        const float body = band(d, hw + ragged, 1.5f);
        if (body <= 0.0f) {
            a[y] = 0.0f;
            continue;
        }
        const float r = d * invHw;
        const float cover = pressure * (0.86f - 0.45f * r * r) * capDensity;
        const float tooth = 0.3f * white(x, y, 57) + 0.4f * valueNoise(px, py, 2, 2.0f, 58) +
                            0.3f * valueNoise(px, py, 32, 1.0f, 59);
        const float thr = 1.15f - cover;
        a[y] = body * smoothstep(thr - 0.12f, thr + 0.12f, tooth);
    }
}

using ColumnFn = void (*)(float px, Part part, float* alpha);

struct Kind {
    const char* name;
    ColumnFn column;
};

constexpr Kind kKinds[] = {
    {"ink", inkColumn}, {"pencil", pencilColumn}, {"brush", brushColumn},
    {"dashed", dashedColumn}, {"charcoal", charcoalColumn},
};

StrokeImage blankImage() {
    StrokeImage img;
    img.rgba.assign(size_t(img.width) * img.height * 4, 255);
    return img;
}

StrokeImage buildImage(ColumnFn fn, Part part) {
    StrokeImage img = blankImage();
    float a[kH];
    for (int x = 0; x < kW; ++x) {
        fn(float(x) + 0.5f, part, a);
        a[0] = a[kH - 1] = 0.0f;  // always a transparent row at the top and bottom
        for (int y = 0; y < kH; ++y) img.at(uint32_t(x), uint32_t(y))[3] = uint8_t(std::lround(clamp01(a[y]) * 255.0f));
    }
    return img;
}

}  // namespace

std::vector<std::string> proceduralStrokeNames() {
    std::vector<std::string> names;
    for (const Kind& k : kKinds) names.emplace_back(k.name);
    return names;
}

StrokeSet proceduralStroke(const std::string& name) {
    for (const Kind& k : kKinds)
        if (name == k.name)
            return StrokeSet{buildImage(k.column, Part::Start), buildImage(k.column, Part::Middle),
                             buildImage(k.column, Part::End)};
    std::string have;
    for (const Kind& k : kKinds) have += (have.empty() ? "" : ", ") + std::string(k.name);
    throw Error("stroke texture: unknown procedural stroke '" + name + "' (have " + have + ")");
}

StrokeImage solidStroke(uint8_t r, uint8_t g, uint8_t b, float v0, float v1) {
    StrokeImage img = blankImage();
    for (uint32_t y = 0; y < img.height; ++y) {
        const float v = (float(y) + 0.5f) / float(img.height);
        const uint8_t a = v >= v0 && v <= v1 ? 255 : 0;
        for (uint32_t x = 0; x < img.width; ++x) {
            uint8_t* p = img.at(x, y);
            p[0] = r, p[1] = g, p[2] = b, p[3] = a;
        }
    }
    return img;
}

}  // namespace vedute::render
