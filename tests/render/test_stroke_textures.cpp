// Stroke textures (start cap, repeating middle, end cap): the procedural
// sets, user PNG images, and flat test textures.
#include "test_support.hpp"

#include "core/error.hpp"
#include "image/png_file.hpp"
#include "render/stroke_textures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

using namespace vedute;
using render::StrokeImage;
using render::StrokeSet;
namespace fs = std::filesystem;

namespace {

constexpr uint32_t kW = render::kStrokeTexWidth, kH = render::kStrokeTexHeight;

// Mean alpha of a column (coverage across the stroke).
float columnCoverage(const StrokeImage& img, uint32_t x) {
    float s = 0.0f;
    for (uint32_t y = 0; y < img.height; ++y) s += img.alpha(x, y);
    return s / float(img.height);
}

// Mean coverage of columns [x0, x1).
float coverage(const StrokeImage& img, uint32_t x0, uint32_t x1) {
    float s = 0.0f;
    for (uint32_t x = x0; x < x1; ++x) s += columnCoverage(img, x);
    return s / float(x1 - x0);
}

float rowMean(const StrokeImage& img, uint32_t y) {
    float s = 0.0f;
    for (uint32_t x = 0; x < img.width; ++x) s += img.alpha(x, y);
    return s / float(img.width);
}

float rowMax(const StrokeImage& img, uint32_t y) {
    float m = 0.0f;
    for (uint32_t x = 0; x < img.width; ++x) m = std::max(m, img.alpha(x, y));
    return m;
}

// Mean abs alpha difference between column xa of a and column xb of b.
float columnDiff(const StrokeImage& a, uint32_t xa, const StrokeImage& b, uint32_t xb) {
    float s = 0.0f;
    for (uint32_t y = 0; y < a.height; ++y) s += std::abs(a.alpha(xa, y) - b.alpha(xb, y));
    return s / float(a.height);
}

// Mean abs difference between neighbouring columns inside one image.
float meanNeighbourDiff(const StrokeImage& img) {
    float s = 0.0f;
    for (uint32_t x = 0; x + 1 < img.width; ++x) s += columnDiff(img, x, img, x + 1);
    return s / float(img.width - 1);
}

// Alpha of the centre rows (v = 0.5 lies between rows kH/2 - 1 and kH/2).
float centreAlpha(const StrokeImage& img, uint32_t x) {
    return 0.5f * (img.alpha(x, kH / 2 - 1) + img.alpha(x, kH / 2));
}

float centreRowMean(const StrokeImage& img) {
    float s = 0.0f;
    for (uint32_t x = 0; x < img.width; ++x) s += centreAlpha(img, x);
    return s / float(img.width);
}

float centreRowVariance(const StrokeImage& img) {
    const float m = centreRowMean(img);
    float s = 0.0f;
    for (uint32_t x = 0; x < img.width; ++x) s += (centreAlpha(img, x) - m) * (centreAlpha(img, x) - m);
    return s / float(img.width);
}

// Rows whose mean alpha over the image is above 0.2.
int coveredRows(const StrokeImage& img) {
    int n = 0;
    for (uint32_t y = 0; y < img.height; ++y) n += rowMean(img, y) > 0.2f ? 1 : 0;
    return n;
}

float meanAbsAlphaDiff(const StrokeImage& a, const StrokeImage& b) {
    float s = 0.0f;
    for (size_t i = 3; i < a.rgba.size(); i += 4) s += std::abs(float(a.rgba[i]) - float(b.rgba[i])) / 255.0f;
    return s / float(a.rgba.size() / 4);
}

fs::path tempDir() {
    fs::path d = fs::temp_directory_path() / ("vedute_stroke_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

void writePng(const fs::path& p, int w, int h, int channels, const std::vector<uint8_t>& px) {
    // PNG alpha is straight: the bytes are stored as given.
    ASSERT_EQ(image::png::writePng8(p.string(), uint32_t(w), uint32_t(h), channels, px.data()), "") << p;
}

const std::vector<std::string> kSolidKinds = {"ink", "pencil", "brush", "charcoal"};

TEST(StrokeTextures, EveryProceduralKindBuildsAtTheSharedSize) {
    const auto names = render::proceduralStrokeNames();
    EXPECT_EQ(names, (std::vector<std::string>{"ink", "pencil", "brush", "dashed", "charcoal"}));
    for (const auto& name : names) {
        StrokeSet set = render::proceduralStroke(name);
        for (const StrokeImage* img : {&set.start, &set.middle, &set.end}) {
            EXPECT_EQ(img->width, kW) << name;
            EXPECT_EQ(img->height, kH) << name;
            ASSERT_EQ(img->rgba.size(), size_t(kW) * kH * 4) << name;
            // White ink: the shape lives in alpha, the edge pass tints it.
            bool white = true;
            for (size_t i = 0; i < img->rgba.size(); i += 4)
                white = white && img->rgba[i] == 255 && img->rgba[i + 1] == 255 && img->rgba[i + 2] == 255;
            EXPECT_TRUE(white) << name;
            EXPECT_GT(coverage(*img, 0, kW), 0.05f) << name;  // not empty
        }
    }
}

TEST(StrokeTextures, ProceduralStrokesAreDeterministic) {
    for (const auto& name : render::proceduralStrokeNames()) {
        StrokeSet a = render::proceduralStroke(name), b = render::proceduralStroke(name);
        EXPECT_EQ(a.start.rgba, b.start.rgba) << name;
        EXPECT_EQ(a.middle.rgba, b.middle.rgba) << name;
        EXPECT_EQ(a.end.rgba, b.end.rgba) << name;
    }
}

TEST(StrokeTextures, KindsDifferFromEachOther) {
    const auto names = render::proceduralStrokeNames();
    std::vector<StrokeSet> sets;
    for (const auto& n : names) sets.push_back(render::proceduralStroke(n));
    for (size_t i = 0; i < sets.size(); ++i)
        for (size_t j = i + 1; j < sets.size(); ++j) {
            EXPECT_GT(meanAbsAlphaDiff(sets[i].middle, sets[j].middle), 0.05f) << names[i] << " vs " << names[j];
            EXPECT_GT(meanAbsAlphaDiff(sets[i].start, sets[j].start), 0.03f) << names[i] << " vs " << names[j];
        }
}

TEST(StrokeTextures, MiddleTilesSeamlessly) {
    for (const auto& name : render::proceduralStrokeNames()) {
        StrokeSet set = render::proceduralStroke(name);
        const float seam = columnDiff(set.middle, kW - 1, set.middle, 0);
        // The wrap-around step is no bigger than a typical step inside the
        // image (grainy kinds have large steps everywhere).
        EXPECT_LE(seam, 1.5f * meanNeighbourDiff(set.middle) + 0.01f) << name;
        // The caps continue the middle without a jump.
        EXPECT_LE(columnDiff(set.start, kW - 1, set.middle, 0), 1.5f * meanNeighbourDiff(set.middle) + 0.01f) << name;
        EXPECT_LE(columnDiff(set.middle, kW - 1, set.end, 0), 1.5f * meanNeighbourDiff(set.middle) + 0.01f) << name;
    }
    // Smooth kinds must match almost exactly.
    for (const char* name : {"ink", "dashed", "brush"}) {
        StrokeSet set = render::proceduralStroke(name);
        EXPECT_LT(columnDiff(set.middle, kW - 1, set.middle, 0), 0.03f) << name;
    }
}

TEST(StrokeTextures, MiddleCoverageIsRoughlyConstantAlongTheStroke) {
    for (const auto& name : kSolidKinds) {
        StrokeSet set = render::proceduralStroke(name);
        const float mean = coverage(set.middle, 0, kW);
        // Averaged over 8 columns (a few px of grain), the coverage stays near the mean.
        for (uint32_t x = 0; x < kW; x += 8) {
            const float c = coverage(set.middle, x, x + 8);
            EXPECT_GT(c, 0.6f * mean) << name << " at x " << x;
            EXPECT_LT(c, 1.4f * mean) << name << " at x " << x;
        }
    }
    StrokeSet ink = render::proceduralStroke("ink");
    const float mean = coverage(ink.middle, 0, kW);
    for (uint32_t x = 0; x < kW; ++x) EXPECT_NEAR(columnCoverage(ink.middle, x), mean, 0.1f * mean) << x;
}

TEST(StrokeTextures, DashedMiddleHasRegularGaps) {
    StrokeSet set = render::proceduralStroke("dashed");
    std::vector<float> cov(kW);
    float peak = 0.0f;
    for (uint32_t x = 0; x < kW; ++x) peak = std::max(peak, cov[x] = columnCoverage(set.middle, x));
    ASSERT_GT(peak, 0.3f);
    int gapColumns = 0, fullColumns = 0;
    for (float c : cov) {
        gapColumns += c < 0.02f * peak ? 1 : 0;
        fullColumns += c > 0.9f * peak ? 1 : 0;
    }
    EXPECT_GT(gapColumns, int(kW) / 8);
    EXPECT_GT(fullColumns, int(kW) / 4);
    // Where dashes begin (gap -> ink, wrapping around): evenly spaced.
    std::vector<int> rises;
    for (uint32_t x = 0; x < kW; ++x)
        if (cov[(x + kW - 1) % kW] < 0.5f * peak && cov[x] >= 0.5f * peak) rises.push_back(int(x));
    ASSERT_GE(rises.size(), 2u);
    const int period = int(kW) / int(rises.size());
    for (size_t i = 0; i < rises.size(); ++i) {
        const int next = i + 1 < rises.size() ? rises[i + 1] : rises[0] + int(kW);
        EXPECT_NEAR(next - rises[i], period, 2) << "dash " << i;
    }
    // The caps are dash ends: empty at the outer end, inked where they join the middle.
    EXPECT_LT(coverage(set.start, 0, 8), 0.01f);
    EXPECT_GT(columnCoverage(set.start, kW - 1), 0.9f * peak);
    EXPECT_GT(columnCoverage(set.end, 0), 0.9f * peak);
    EXPECT_LT(coverage(set.end, kW - 8, kW), 0.01f);
}

TEST(StrokeTextures, BodyIsCentredWithTransparentBorderRows) {
    for (const auto& name : render::proceduralStrokeNames()) {
        StrokeSet set = render::proceduralStroke(name);
        for (const StrokeImage* img : {&set.start, &set.middle, &set.end}) {
            EXPECT_EQ(rowMax(*img, 0), 0.0f) << name;
            EXPECT_EQ(rowMax(*img, kH - 1), 0.0f) << name;
            EXPECT_LT(rowMean(*img, 1), 0.1f) << name;
            EXPECT_LT(rowMean(*img, kH - 2), 0.1f) << name;
        }
        // Symmetric about v = 0.5: as much ink above the centre as below.
        float above = 0.0f, below = 0.0f;
        for (uint32_t y = 0; y < kH / 2; ++y) above += rowMean(set.middle, y), below += rowMean(set.middle, kH - 1 - y);
        EXPECT_NEAR(above, below, 0.15f * (above + below)) << name;
    }
    EXPECT_GT(centreRowMean(render::proceduralStroke("ink").middle), 0.95f);
    EXPECT_GT(centreRowMean(render::proceduralStroke("brush").middle), 0.7f);
    EXPECT_GT(centreRowMean(render::proceduralStroke("pencil").middle), 0.45f);
    EXPECT_GT(centreRowMean(render::proceduralStroke("charcoal").middle), 0.45f);
}

TEST(StrokeTextures, InkFillsMostOfTheQuadAndBrushIsWiderThanPencil) {
    // "ink" on a W px quad reads as a W px line.
    const int ink = coveredRows(render::proceduralStroke("ink").middle);
    EXPECT_GE(ink, int(kH) * 3 / 4);
    EXPECT_LE(ink, int(kH) - 2);
    const int brush = coveredRows(render::proceduralStroke("brush").middle);
    const int pencil = coveredRows(render::proceduralStroke("pencil").middle);
    EXPECT_GE(brush, 2 * pencil);
    EXPECT_GE(pencil, 4);
}

TEST(StrokeTextures, CapsTaperInAndOut) {
    for (const auto& name : render::proceduralStrokeNames()) {
        StrokeSet set = render::proceduralStroke(name);
        EXPECT_LT(coverage(set.start, 0, 8), 0.5f * coverage(set.start, kW - 8, kW)) << name;
        EXPECT_LT(coverage(set.end, kW - 8, kW), 0.5f * coverage(set.end, 0, 8)) << name;
    }
    StrokeSet ink = render::proceduralStroke("ink");
    EXPECT_LT(coverage(ink.start, 0, 8), 0.1f * coverage(ink.start, kW - 8, kW));
    EXPECT_LT(coverage(ink.end, kW - 8, kW), 0.1f * coverage(ink.end, 0, 8));
    // The taper grows steadily: a quarter of the way in it is thinner than at the join.
    EXPECT_LT(columnCoverage(ink.start, kW / 4), 0.9f * columnCoverage(ink.start, kW - 1));
    EXPECT_LT(columnCoverage(ink.start, kW / 16), columnCoverage(ink.start, kW / 4));
}

TEST(StrokeTextures, PencilAndCharcoalAreGrainy) {
    const float ink = centreRowVariance(render::proceduralStroke("ink").middle);
    for (const char* name : {"pencil", "charcoal"}) {
        const float v = centreRowVariance(render::proceduralStroke(name).middle);
        EXPECT_GT(v, 0.005f) << name;  // standard deviation above ~0.07
        EXPECT_GT(v, 10.0f * ink + 0.001f) << name;
    }
}

TEST(StrokeTextures, UnknownProceduralNameIsAnError) {
    const std::string msg = vedute::test::errorOf([] { render::proceduralStroke("crayon"); });
    EXPECT_NE(msg.find("'crayon'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("ink"), std::string::npos) << msg;
    EXPECT_NE(msg.find("charcoal"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(StrokeTextures, SolidStrokeKeepsItsColourInTheBand) {
    StrokeImage img = render::solidStroke(255, 0, 0, 0.25f, 0.75f);
    ASSERT_EQ(img.rgba.size(), size_t(kW) * kH * 4);
    for (uint32_t y = 0; y < kH; ++y) {
        const float v = (float(y) + 0.5f) / float(kH);
        const uint8_t want = v >= 0.25f && v <= 0.75f ? 255 : 0;
        for (uint32_t x : {0u, kW / 2, kW - 1}) {
            EXPECT_EQ(img.at(x, y)[3], want) << x << "," << y;
            EXPECT_EQ(img.at(x, y)[0], 255);
            EXPECT_EQ(img.at(x, y)[1], 0);
        }
    }
    EXPECT_EQ(coveredRows(img), int(kH) / 2);
    StrokeImage full = render::solidStroke(0, 0, 255);
    EXPECT_EQ(rowMax(full, 0), 1.0f);
    EXPECT_EQ(full.at(7, 7)[2], 255);
}

TEST(StrokeTextures, LoadsAndResamplesAnRgbaPng) {
    // 64 x 8: left half opaque red on rows 2..5, right half transparent blue.
    const int w = 64, h = 8;
    std::vector<uint8_t> px(size_t(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            uint8_t* p = &px[(size_t(y) * w + x) * 4];
            const bool ink = x < w / 2 && y >= 2 && y <= 5;
            p[0] = ink ? 255 : 0, p[1] = 0, p[2] = ink ? 0 : 255, p[3] = ink ? 255 : 0;
        }
    // And a half-transparent grey patch: straight alpha must stay straight.
    for (int y = 2; y <= 5; ++y)
        for (int x = 40; x < 56; ++x) {
            uint8_t* p = &px[(size_t(y) * w + x) * 4];
            p[0] = p[1] = p[2] = 100, p[3] = 128;
        }
    const fs::path path = tempDir() / "stroke_rgba.png";
    writePng(path, w, h, 4, px);
    StrokeImage img = render::loadStrokeImage(path.string());
    ASSERT_EQ(img.width, kW);
    ASSERT_EQ(img.height, kH);
    ASSERT_EQ(img.rgba.size(), size_t(kW) * kH * 4);
    // Source (16, 3.5) is the middle of the red block: output (64, 14..17).
    for (uint32_t y = 12; y < 20; ++y)
        for (uint32_t x = 16; x < 112; x += 8) {
            const uint8_t* p = img.at(x, y);
            EXPECT_EQ(p[0], 255) << x << "," << y;
            EXPECT_EQ(p[1], 0);
            EXPECT_EQ(p[2], 0);
            EXPECT_EQ(p[3], 255);
        }
    // Rows 0..1 of the source (output rows 0..7) are transparent.
    for (uint32_t x = 0; x < kW; x += 16) EXPECT_EQ(img.at(x, 2)[3], 0) << x;
    // Transparent right half.
    EXPECT_EQ(img.at(240, 16)[3], 0);
    // The half-covered patch: alpha ~128 and the grey as stored, neither
    // darkened (premultiplied) nor brightened (unpremultiplied twice).
    const uint8_t* p = img.at(192, 16);
    EXPECT_NEAR(p[3], 128, 2);
    EXPECT_NEAR(p[0], 100, 2);
    EXPECT_NEAR(p[1], 100, 2);
}

TEST(StrokeTextures, LoadsAGreyAlphaPngAndShrinksIt) {
    // 512 x 64 grey 200 with a centre band of full alpha.
    const int w = 512, h = 64;
    std::vector<uint8_t> px(size_t(w) * h * 2);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            px[(size_t(y) * w + x) * 2] = 200;
            px[(size_t(y) * w + x) * 2 + 1] = y >= 16 && y < 48 ? 255 : 0;
        }
    const fs::path path = tempDir() / "stroke_ga.png";
    writePng(path, w, h, 2, px);
    StrokeImage img = render::loadStrokeImage(path.string());
    ASSERT_EQ(img.width, kW);
    ASSERT_EQ(img.height, kH);
    for (uint32_t y = 0; y < kH; ++y) {
        const uint8_t want = y >= 8 && y < 24 ? 255 : 0;
        EXPECT_EQ(img.at(100, y)[3], want) << y;
    }
    const uint8_t* c = img.at(100, 16);
    EXPECT_EQ(c[0], 200);
    EXPECT_EQ(c[1], 200);
    EXPECT_EQ(c[2], 200);
}

TEST(StrokeTextures, RgbPngWithoutAlphaIsAnError) {
    const int w = 16, h = 4;
    const fs::path path = tempDir() / "stroke_rgb.png";
    writePng(path, w, h, 3, std::vector<uint8_t>(size_t(w) * h * 3, 90));
    const std::string msg = vedute::test::errorOf([&] { render::loadStrokeImage(path.string()); });
    EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("no alpha channel"), std::string::npos) << msg;
}

TEST(StrokeTextures, MissingFileIsAnError) {
    const std::string path = (tempDir() / "no_such_stroke.png").string();
    const std::string msg = vedute::test::errorOf([&] { render::loadStrokeImage(path); });
    EXPECT_EQ(msg.rfind(path + ": cannot read stroke texture", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(StrokeTextures, GarbageAndTruncatedPngsAreErrors) {
    const fs::path garbage = tempDir() / "garbage.png";
    {
        std::ofstream f(garbage, std::ios::binary);
        f << "this is not a png at all, just some text pretending to be one";
    }
    std::string msg = vedute::test::errorOf([&] { render::loadStrokeImage(garbage.string()); });
    EXPECT_NE(msg.find(garbage.string()), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;

    // A valid RGBA PNG cut in half: the header reads, the pixels don't.
    const int w = 128, h = 64;
    std::vector<uint8_t> px(size_t(w) * h * 4);
    uint64_t state = 12345;
    for (auto& v : px) {  // incompressible noise, so the file is large
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        v = uint8_t(state >> 56);
    }
    const fs::path whole = tempDir() / "whole.png", cut = tempDir() / "truncated.png";
    writePng(whole, w, h, 4, px);
    std::ifstream in(whole, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 1000u);
    {
        std::ofstream f(cut, std::ios::binary);
        f.write(bytes.data(), std::streamsize(bytes.size() / 2));
    }
    msg = vedute::test::errorOf([&] { render::loadStrokeImage(cut.string()); });
    EXPECT_NE(msg.find(cut.string()), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(StrokeTextures, AbsurdlyLargeImageIsAnError) {
    const int w = 9000, h = 1;
    const fs::path path = tempDir() / "huge.png";
    writePng(path, w, h, 4, std::vector<uint8_t>(size_t(w) * h * 4, 255));
    const std::string msg = vedute::test::errorOf([&] { render::loadStrokeImage(path.string()); });
    EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("8192"), std::string::npos) << msg;
}

}  // namespace
