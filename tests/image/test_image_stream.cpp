// Images written tile by tile (image/image_stream.hpp, a poster's output):
// the same samples as the image written whole, TIFF and EXR stored tiled,
// and nothing left behind by a writer that did not finish.
#include "core/error.hpp"
#include "image/image_io.hpp"
#include "image/image_stream.hpp"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <glm/gtc/packing.hpp>

#include <filesystem>
#include <random>

using namespace vedute;
namespace fs = std::filesystem;

namespace {

// Noise, stored as half floats the way a render target holds its pixels.
image::ImageRGBA noise(uint32_t w, uint32_t h) {
    image::ImageRGBA img{w, h, std::vector<float>(size_t(w) * h * 4, 1.0f)};
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (size_t i = 0; i < img.pixels.size(); ++i)
        if (i % 4 != 3) img.pixels[i] = glm::unpackHalf1x16(glm::packHalf1x16(u(rng)));
    return img;
}

// The tile (column, row) of `img`, tile x tile, zero past its edge.
image::ImageRGBA tileOf(const image::ImageRGBA& img, uint32_t column, uint32_t row, uint32_t tile) {
    image::ImageRGBA t{tile, tile, std::vector<float>(size_t(tile) * tile * 4, 0.0f)};
    for (uint32_t y = 0; y < tile && row * tile + y < img.height; ++y)
        for (uint32_t x = 0; x < tile && column * tile + x < img.width; ++x)
            for (int c = 0; c < 4; ++c)
                t.pixels[(size_t(y) * tile + x) * 4 + size_t(c)] = img.at(column * tile + x, row * tile + y)[c];
    return t;
}

class ImageStream : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("vedute_stream_test_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

TEST_F(ImageStream, TilesGiveTheSamplesOfTheWholeImageInEveryFormat) {
    const uint32_t W = 300, H = 200, T = 64;  // the last column and row cut at the edge
    const image::ImageRGBA img = noise(W, H);
    for (const char* ext : {".png", ".tif", ".exr"}) {
        SCOPED_TRACE(ext);
        const std::string whole = path(std::string("whole") + ext), tiled = path(std::string("tiled") + ext);
        image::writeImage(whole, img);
        image::ImageStreamWriter out(tiled, W, H, T);
        EXPECT_EQ(out.tiled(), std::string(ext) != ".png");
        EXPECT_EQ(out.bufferedBytes(), out.tiled() ? 0u : size_t(T) * W * 3);  // one band of a scanline file
        for (uint32_t row = 0; row * T < H; ++row)
            for (uint32_t column = 0; column * T < W; ++column) out.writeTile(column, row, tileOf(img, column, row, T));
        EXPECT_FALSE(fs::exists(tiled));  // written under a temporary name until finished
        out.finish();
        ASSERT_TRUE(fs::exists(tiled));
        if (std::string(ext) == ".png") {
            EXPECT_EQ(image::readImage8(tiled).rgb, image::readImage8(whole).rgb);
            continue;
        }
        const image::ImageRGBA a = image::readImageRGBA(whole), b = image::readImageRGBA(tiled);
        ASSERT_EQ(b.width, W);
        ASSERT_EQ(b.height, H);
        EXPECT_EQ(a.pixels, b.pixels);
        auto in = OIIO::ImageInput::open(tiled);
        ASSERT_TRUE(in);
        EXPECT_EQ(in->spec().tile_width, int(T));  // stored tiled: no whole-image buffer anywhere
    }
}

TEST_F(ImageStream, AnUnfinishedWriterLeavesNothingAndBandsComeInOrder) {
    for (const char* ext : {".png", ".tif"}) {
        SCOPED_TRACE(ext);
        {
            image::ImageStreamWriter out(path(std::string("part") + ext), 100, 100, 32);
            out.writeTile(0, 0, tileOf(noise(100, 100), 0, 0, 32));
        }
        EXPECT_TRUE(fs::is_empty(dir_));
    }
    image::ImageStreamWriter png(path("order.png"), 100, 100, 32);
    try {
        png.writeTile(0, 1, tileOf(noise(100, 100), 0, 1, 32));
        ADD_FAILURE() << "a band before the first";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("band by band"), std::string::npos) << e.what();
    }
}

TEST_F(ImageStream, AnUnwritableFolderIsAnOutputError) {
    try {
        image::ImageStreamWriter out(path("missing/poster.tif"), 64, 64, 32);
        ADD_FAILURE() << "opened";
    } catch (const Error& e) {
        EXPECT_EQ(e.exitCode(), kExitOutput);
        EXPECT_NE(std::string(e.what()).find("poster.tif: cannot write"), std::string::npos) << e.what();
    }
}

}  // namespace
