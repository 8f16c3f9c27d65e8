// PNG through libpng (engine/image/png_file.cpp): every kind of PNG reads
// to exactly the values OpenImageIO gave before PNG moved off it, written
// PNGs read back equal, and damaged files give one line naming the file.
#include "test_support.hpp"

#include "core/error.hpp"
#include "image/image_io.hpp"
#include "image/image_reader.hpp"
#include "image/png_file.hpp"
#include "png_test_util.hpp"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>

using namespace vedute;
using vedute::test::TestPng;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
    fs::path d = fs::temp_directory_path() / ("vedute_png_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

// A PNG of the given kind filled with noise (and, for 16-bit grey at
// 256 x 256, every sample value once), so every conversion is exercised.
TestPng noisePng(int w, int h, int colourType, int bitDepth) {
    TestPng p;
    p.width = w, p.height = h, p.colourType = colourType, p.bitDepth = bitDepth;
    p.rows.assign(p.rowBytes() * size_t(h), 0);
    const unsigned max = (1u << bitDepth) - 1;
    const size_t perRow = size_t(w) * size_t(p.channels());
    uint64_t state = 0x9e3779b97f4a7c15ull * unsigned(colourType * 17 + bitDepth);
    for (int y = 0; y < h; ++y) {
        std::vector<uint8_t> row(p.rowBytes(), 0);
        for (size_t i = 0; i < perRow; ++i) {
            state = state * 6364136223846793005ull + 1442695040888963407ull;
            unsigned v = unsigned(state >> 40) & max;
            if (bitDepth == 16 && w == 256 && h == 256 && perRow == 256) v = unsigned(y) * 256 + unsigned(i);
            vedute::test::putSample(row, bitDepth, i, v);
        }
        std::memcpy(p.rows.data() + size_t(y) * p.rowBytes(), row.data(), row.size());
    }
    return p;
}

TestPng palettePng(int bitDepth, bool withAlpha) {
    TestPng p = noisePng(37, 23, PNG_COLOR_TYPE_PALETTE, bitDepth);
    const int entries = 1 << bitDepth;
    for (int i = 0; i < entries; ++i)
        p.palette.push_back(png_color{uint8_t(i * 37), uint8_t(255 - i * 11), uint8_t(i * 101)});
    if (withAlpha)
        for (int i = 0; i < entries - 2; ++i) p.paletteAlpha.push_back(uint8_t(i * 53));
    return p;
}

struct Kind {
    std::string name;
    TestPng png;
};

std::vector<Kind> everyKind() {
    std::vector<Kind> k;
    k.push_back({"rgb8", noisePng(61, 29, PNG_COLOR_TYPE_RGB, 8)});
    k.push_back({"rgba8", noisePng(64, 64, PNG_COLOR_TYPE_RGB_ALPHA, 8)});
    k.push_back({"grey8", noisePng(33, 17, PNG_COLOR_TYPE_GRAY, 8)});
    k.push_back({"grey_alpha8", noisePng(40, 40, PNG_COLOR_TYPE_GRAY_ALPHA, 8)});
    for (int bits : {1, 2, 4})
        k.push_back({"grey" + std::to_string(bits), noisePng(45, 13, PNG_COLOR_TYPE_GRAY, bits)});
    k.push_back({"palette8", palettePng(8, false)});
    k.push_back({"palette4_trns", palettePng(4, true)});
    k.push_back({"rgb16", noisePng(31, 19, PNG_COLOR_TYPE_RGB, 16)});
    k.push_back({"rgba16", noisePng(64, 64, PNG_COLOR_TYPE_RGB_ALPHA, 16)});
    k.push_back({"grey16_every_value", noisePng(256, 256, PNG_COLOR_TYPE_GRAY, 16)});
    k.push_back({"grey_alpha16", noisePng(30, 30, PNG_COLOR_TYPE_GRAY_ALPHA, 16)});
    Kind key{"rgb8_colour_key", noisePng(20, 20, PNG_COLOR_TYPE_RGB, 8)};
    key.png.colourKey = true;
    key.png.key.red = key.png.rows[0], key.png.key.green = key.png.rows[1], key.png.key.blue = key.png.rows[2];
    k.push_back(key);
    Kind greyKey{"grey8_colour_key", noisePng(20, 20, PNG_COLOR_TYPE_GRAY, 8)};
    greyKey.png.colourKey = true;
    greyKey.png.key.gray = greyKey.png.rows[0];
    k.push_back(greyKey);
    for (Kind i : {Kind{"interlaced_rgba8", noisePng(41, 27, PNG_COLOR_TYPE_RGB_ALPHA, 8)},
                   Kind{"interlaced_rgb16", noisePng(19, 11, PNG_COLOR_TYPE_RGB, 16)},
                   Kind{"interlaced_palette", palettePng(8, true)}}) {
        i.png.interlaced = true;
        k.push_back(i);
    }
    Kind gamma{"rgba8_gamma_only", noisePng(50, 50, PNG_COLOR_TYPE_RGB_ALPHA, 8)};
    gamma.png.gamma = 0.45455;  // alpha associated through gamma 2.2
    k.push_back(gamma);
    Kind srgb{"rgba16_srgb", noisePng(25, 25, PNG_COLOR_TYPE_RGB_ALPHA, 16)};
    srgb.png.srgb = true;
    k.push_back(srgb);
    return k;
}

// OpenImageIO's reading of `path`: whole image as `type`, alpha associated
// unless `straight`.
std::vector<uint8_t> oiioPixels(const std::string& path, OIIO::TypeDesc type, bool straight, OIIO::ImageSpec& spec) {
    OIIO::ImageSpec config;
    if (straight) config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) return {};
    spec = in->spec();
    std::vector<uint8_t> px(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels) * type.size());
    if (!in->read_image(0, 0, 0, spec.nchannels, type, px.data())) return {};
    return px;
}

// readImage8: 8 bits, alpha associated, the first three channels.
void expectImage8AsOiio(const std::string& path) {
    OIIO::ImageSpec spec;
    const std::vector<uint8_t> want = oiioPixels(path, OIIO::TypeDesc::UINT8, false, spec);
    ASSERT_FALSE(want.empty()) << OIIO::geterror();
    const image::Image8 got = image::readImage8(path);
    ASSERT_EQ(got.width, uint32_t(spec.width));
    ASSERT_EQ(got.height, uint32_t(spec.height));
    const size_t nch = size_t(spec.nchannels);
    size_t wrong = 0;
    for (size_t i = 0; i < size_t(spec.width) * size_t(spec.height); ++i)
        for (size_t c = 0; c < 3; ++c) wrong += got.rgb[i * 3 + c] != want[i * nch + std::min(c, nch - 1)];
    EXPECT_EQ(wrong, 0u) << "8-bit samples differ";
}

// ImageReader: the same layout, straight-alpha floats, read in two bands.
void expectReaderAsOiio(const std::string& path) {
    OIIO::ImageSpec spec;
    const std::vector<uint8_t> want = oiioPixels(path, OIIO::TypeDesc::FLOAT, true, spec);
    ASSERT_FALSE(want.empty()) << OIIO::geterror();
    image::ImageReader in(path);
    ASSERT_TRUE(in.ok()) << in.error();
    const image::ImageLayout& l = in.layout();
    EXPECT_EQ(l.width, spec.width);
    EXPECT_EQ(l.height, spec.height);
    ASSERT_EQ(l.channels, spec.nchannels);
    EXPECT_EQ(l.alphaChannel, spec.alpha_channel);
    EXPECT_EQ(l.straightAlpha, spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0);
    EXPECT_FALSE(l.tiled);
    std::vector<float> got(size_t(l.width) * size_t(l.height) * size_t(l.channels));
    const int split = l.height / 3;
    const size_t rowFloats = size_t(l.width) * size_t(l.channels);
    ASSERT_TRUE(in.readRows(0, split, got.data())) << in.error();
    ASSERT_TRUE(in.readRows(split, l.height, got.data() + size_t(split) * rowFloats)) << in.error();
    EXPECT_EQ(std::memcmp(got.data(), want.data(), want.size()), 0) << "float samples differ";
}

TEST(PngIo, EveryKindReadsAsOpenImageIoReadIt) {
    for (const Kind& k : everyKind()) {
        SCOPED_TRACE(k.name);
        const std::string path = (tempDir() / (k.name + ".png")).string();
        ASSERT_TRUE(test::writeTestPng(path, k.png));
        expectImage8AsOiio(path);
        expectReaderAsOiio(path);
    }
}

TEST(PngIo, RowsAskedAgainStartTheFileOver) {
    const std::string path = (tempDir() / "again.png").string();
    ASSERT_TRUE(test::writeTestPng(path, noisePng(16, 12, PNG_COLOR_TYPE_RGB_ALPHA, 8)));
    image::ImageReader in(path);
    ASSERT_TRUE(in.ok()) << in.error();
    std::vector<float> first(16 * 4 * 3), again(16 * 4 * 3), tail(16 * 4 * 2);
    ASSERT_TRUE(in.readRows(4, 7, first.data()));
    ASSERT_TRUE(in.readRows(10, 12, tail.data()));
    ASSERT_TRUE(in.readRows(4, 7, again.data())) << in.error();
    EXPECT_EQ(first, again);
}

TEST(PngIo, WrittenPngsReadBackEqual) {
    // RGB through the public API, sRGB-converted from linear.
    image::ImageRGBA img{23, 11, std::vector<float>(23 * 11 * 4)};
    for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = float((i * 7919) % 1000) / 999.0f;
    const std::string rgb = (tempDir() / "rgb.png").string();
    image::writeImage(rgb, img);
    EXPECT_EQ(image::readImage8(rgb).rgb, image::toSrgb8(img).rgb);

    // Every channel count through the writer, read back as stored floats.
    for (int channels = 1; channels <= 4; ++channels) {
        SCOPED_TRACE(channels);
        std::vector<uint8_t> px(size_t(19) * 7 * size_t(channels));
        for (size_t i = 0; i < px.size(); ++i) px[i] = uint8_t(i * 31 + 5);
        const std::string path = (tempDir() / ("c" + std::to_string(channels) + ".png")).string();
        ASSERT_EQ(image::png::writePng8(path, 19, 7, channels, px.data()), "");
        image::ImageReader in(path);
        ASSERT_TRUE(in.ok()) << in.error();
        ASSERT_EQ(in.layout().channels, channels);
        std::vector<float> back(px.size());
        ASSERT_TRUE(in.readRows(0, 7, back.data()));
        for (size_t i = 0; i < px.size(); ++i) ASSERT_EQ(back[i], float(px[i]) * (1.0f / 255.0f)) << i;
        // And OpenImageIO agrees (its straight reading of what we wrote).
        OIIO::ImageSpec spec;
        const std::vector<uint8_t> theirs = oiioPixels(path, OIIO::TypeDesc::UINT8, true, spec);
        EXPECT_EQ(theirs, px);
    }
}

TEST(PngIo, WrittenPngsAreTaggedSrgb) {
    const std::string path = (tempDir() / "tagged.png").string();
    image::writeImage8(path, image::Image8{2, 2, std::vector<uint8_t>(12, 128)});
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().get_string_attribute("oiio:ColorSpace"), "sRGB");
}

// Everything a reader says about a broken file: the path, a reason, one line.
void expectOneLineNaming(const std::string& msg, const std::string& path, const std::string& reason) {
    EXPECT_EQ(msg.rfind(path + ": cannot read image: ", 0), 0u) << msg;
    EXPECT_NE(msg.find(reason), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(PngIo, DamagedPngsAreOneLineErrors) {
    const std::string whole = (tempDir() / "whole.png").string();
    ASSERT_TRUE(test::writeTestPng(whole, noisePng(128, 64, PNG_COLOR_TYPE_RGB_ALPHA, 8)));
    std::ifstream f(whole, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 10000u);
    auto variant = [&](const std::string& name, const std::string& content) {
        const std::string path = (tempDir() / name).string();
        std::ofstream(path, std::ios::binary) << content;
        return path;
    };
    const std::string cut = variant("cut.png", bytes.substr(0, bytes.size() / 2));
    expectOneLineNaming(test::errorOf([&] { image::readImage8(cut); }), cut, "truncated");
    std::string flipped = bytes;
    flipped[bytes.size() / 2] = char(flipped[bytes.size() / 2] ^ 0x55);  // inside IDAT: its CRC fails
    const std::string bad = variant("crc.png", flipped);
    expectOneLineNaming(test::errorOf([&] { image::readImage8(bad); }), bad, "CRC");
    const std::string header = variant("header_only.png", bytes.substr(0, 20));
    expectOneLineNaming(test::errorOf([&] { image::readImage8(header); }), header, "truncated");
    const std::string text = variant("text.png", "not a png, only text pretending");
    expectOneLineNaming(test::errorOf([&] { image::readImage8(text); }), text, "not a PNG file");
    const std::string empty = variant("empty.png", "");
    expectOneLineNaming(test::errorOf([&] { image::readImage8(empty); }), empty, "empty file");
    const std::string missing = (tempDir() / "missing.png").string();
    expectOneLineNaming(test::errorOf([&] { image::readImage8(missing); }), missing, "No such file");

    // The band reader says the same, as a reason of its own.
    image::ImageReader in(cut);
    ASSERT_TRUE(in.ok()) << in.error();  // the header is whole
    std::vector<float> rows(size_t(128) * 64 * 4);
    EXPECT_FALSE(in.readRows(0, 64, rows.data()));
    EXPECT_NE(in.error().find("truncated"), std::string::npos) << in.error();
}

}  // namespace
