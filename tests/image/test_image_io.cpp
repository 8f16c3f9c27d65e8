// Image output: formats by extension (PNG through libpng, the others through
// the OpenImageIO module), clear errors, and nothing half-written left behind.
#include "core/error.hpp"
#include "image/image_io.hpp"
#include "image/image_reader.hpp"
#include "image/oiio_loader.hpp"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <glm/gtc/packing.hpp>

#include <filesystem>
#include <fstream>

using namespace vedute;
namespace fs = std::filesystem;

namespace {

image::ImageRGBA gradient(uint32_t w, uint32_t h) {
    image::ImageRGBA img{w, h, std::vector<float>(size_t(w) * h * 4)};
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            float* p = &img.pixels[(size_t(y) * w + x) * 4];
            p[0] = float(x) / float(w - 1);
            p[1] = float(y) / float(h - 1);
            p[2] = 0.25f;
            p[3] = 1.0f;
        }
    return img;
}

fs::path tempDir() {
    fs::path d = fs::temp_directory_path() / ("vedute_io_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

int exitCodeOf(const std::function<void()>& f, std::string* msg = nullptr) {
    try {
        f();
    } catch (const Error& e) {
        if (msg) *msg = e.what();
        return e.exitCode();
    }
    return 0;
}

TEST(ImageIo, PngRoundTripIsSrgb8) {
    fs::path p = tempDir() / "g.png";
    auto img = gradient(17, 9);
    image::writeImage(p.string(), img);
    image::Image8 back = image::readImage8(p.string());
    ASSERT_EQ(back.width, 17u);
    ASSERT_EQ(back.height, 9u);
    image::Image8 want = image::toSrgb8(img);
    EXPECT_EQ(back.rgb, want.rgb);
    // Linear 0.25 encodes to sRGB ~137.
    EXPECT_EQ(back.at(0, 0)[2], 137);
}

TEST(ImageIo, HalfReadBackConvertsAsTheFloatPathForEveryHalf) {
    // 65536 pixels: every half value in each of R, G and B once.
    const uint32_t w = 256, h = 256;
    std::vector<uint16_t> half(size_t(w) * h * 4);
    image::ImageRGBA floats{w, h, std::vector<float>(half.size())};
    for (uint32_t i = 0; i < w * h; ++i) {
        const uint16_t v[4] = {uint16_t(i), uint16_t(65535 - i), uint16_t(i ^ 0x5555), uint16_t(i)};
        for (int c = 0; c < 4; ++c) {
            half[size_t(i) * 4 + size_t(c)] = v[c];
            floats.pixels[size_t(i) * 4 + size_t(c)] = glm::unpackHalf1x16(v[c]);
        }
    }
    const image::Image8 direct = image::toSrgb8FromHalf(half.data(), w, h);
    const image::Image8 viaFloat = image::toSrgb8(floats);
    ASSERT_EQ(direct.width, w);
    ASSERT_EQ(direct.height, h);
    EXPECT_EQ(direct.rgb, viaFloat.rgb);
    EXPECT_EQ(direct.at(0, 0)[0], 0);          // +0
    EXPECT_EQ(direct.at(0, 60)[0], 255);       // 0x3c00 = 1.0
    EXPECT_EQ(direct.at(0, 56)[0], 188);       // 0x3800 = 0.5 linear -> sRGB 188
}

TEST(ImageIo, ExrIsHalfFloatLinear) {
    fs::path p = tempDir() / "g.exr";
    auto img = gradient(8, 8);
    image::writeImage(p.string(), img);
    auto in = OIIO::ImageInput::open(p.string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::HALF);
    EXPECT_EQ(in->spec().nchannels, 4);
    std::vector<float> px(8 * 8 * 4);
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data()));
    for (size_t i = 0; i < px.size(); ++i) EXPECT_NEAR(px[i], img.pixels[i], 1e-3f);
}

TEST(ImageIo, JpegAndTiffAreWritten) {
    auto img = gradient(16, 16);
    for (const char* name : {"g.jpg", "g.jpeg", "g.tif"}) {
        fs::path p = tempDir() / name;
        image::writeImage(p.string(), img);
        image::Image8 back = image::readImage8(p.string());
        EXPECT_EQ(back.width, 16u) << name;
    }
    auto in = OIIO::ImageInput::open((tempDir() / "g.tif").string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT16);
}

TEST(ImageIo, TiffAndExrReadBackThroughTheModule) {
    auto img = gradient(12, 7);
    const std::string tif = (tempDir() / "back.tif").string(), exr = (tempDir() / "back.exr").string();
    image::writeImage(tif, img);
    image::writeImage(exr, img);
    EXPECT_NE(image::oiioModulePath().find("libvedute_image_oiio.so"), std::string::npos) << image::oiioModulePath();
    for (const std::string& path : {tif, exr}) {
        SCOPED_TRACE(path);
        image::ImageReader in(path);
        ASSERT_TRUE(in.ok()) << in.error();
        const image::ImageLayout& l = in.layout();
        ASSERT_EQ(l.width, 12);
        ASSERT_EQ(l.height, 7);
        const bool isExr = path == exr;
        ASSERT_EQ(l.channels, isExr ? 4 : 3);
        std::vector<float> px(size_t(12) * 7 * size_t(l.channels));
        ASSERT_TRUE(in.readRows(0, 7, px.data())) << in.error();
        for (size_t i = 0; i < size_t(12) * 7; ++i)
            for (int c = 0; c < 3; ++c) {
                const float linear = img.pixels[i * 4 + size_t(c)];
                const float want = isExr ? linear : image::linearToSrgb(linear);
                ASSERT_NEAR(px[i * size_t(l.channels) + size_t(c)], want, isExr ? 1e-3f : 1.0f / 65535.0f) << i;
            }
    }
}

TEST(ImageIo, UnknownExtensionIsAnOutputError) {
    std::string msg;
    EXPECT_EQ(exitCodeOf([&] { image::writeImage((tempDir() / "x.bmpx").string(), gradient(2, 2)); }, &msg), kExitOutput);
    EXPECT_NE(msg.find("unknown image format '.bmpx'"), std::string::npos) << msg;
    EXPECT_EQ(exitCodeOf([&] { image::checkImageOutput("noextension"); }, &msg), kExitOutput);
}

TEST(ImageIo, UnwritablePathsAreOutputErrorsAndLeaveNothing) {
    std::string msg;
    EXPECT_EQ(exitCodeOf([&] { image::writeImage("/nonexistent/folder/a.png", gradient(2, 2)); }, &msg), kExitOutput);
    EXPECT_NE(msg.find("/nonexistent/folder/a.png: cannot write"), std::string::npos) << msg;
    fs::path dir = tempDir();
    EXPECT_EQ(exitCodeOf([&] { image::writeImage(dir.string(), gradient(2, 2)); }), kExitOutput);
    // No temporary files remain in the folder after successful or failed writes.
    image::writeImage((dir / "ok.png").string(), gradient(2, 2));
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(ImageIo, AFileInThePathIsNamed) {
    const fs::path file = tempDir() / "plain.txt";
    std::ofstream(file) << "x";
    std::string msg;
    EXPECT_EQ(exitCodeOf([&] { image::checkImageOutput((file / "sub" / "a.png").string()); }, &msg), kExitOutput);
    EXPECT_NE(msg.find(file.string() + " is a file, not a folder"), std::string::npos) << msg;
}

TEST(ImageIo, AFailedWriteNamesTheFileAndAReasonNotItsTemporary) {
    const std::string path = "/proc/vedute-test.png";  // a folder nobody can create files in
    std::string msg;
    EXPECT_EQ(exitCodeOf([&] { image::writeImage(path, gradient(2, 2)); }, &msg), kExitOutput);
    const std::string head = path + ": cannot write: ";
    ASSERT_EQ(msg.rfind(head, 0), 0u) << msg;
    EXPECT_GT(msg.size(), head.size() + 3) << "a reason: " << msg;
    EXPECT_EQ(msg.find(".tmp"), std::string::npos) << msg;
}

}  // namespace
