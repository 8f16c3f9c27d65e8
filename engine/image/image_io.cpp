#include "image/image_io.hpp"

#include "core/error.hpp"
#include "image/oiio_loader.hpp"
#include "image/png_file.hpp"
#include "image/png_samples.hpp"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <optional>
#include <system_error>
#include <unistd.h>

namespace fs = std::filesystem;

namespace vedute::image {

namespace {

enum class Kind { Png, Jpeg, Tiff, Exr };

std::string extensionOf(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

Kind kindOf(const std::string& path) {
    const std::string ext = extensionOf(path);
    if (ext == ".png") return Kind::Png;
    if (ext == ".jpg" || ext == ".jpeg") return Kind::Jpeg;
    if (ext == ".tif" || ext == ".tiff") return Kind::Tiff;
    if (ext == ".exr") return Kind::Exr;
    throw Error(path + ": unknown image format '" + (ext.empty() ? std::string("(no extension)") : ext) +
                    "' (use .png, .jpg, .tif or .exr)",
                kExitOutput);
}

}  // namespace

std::string formatOf(const std::string& path) {
    const std::string ext = extensionOf(path);
    if (ext == ".png") return "PNG";
    if (ext == ".jpg" || ext == ".jpeg") return "JPEG";
    if (ext == ".tif" || ext == ".tiff") return "TIFF";
    if (ext.size() < 2) return "image";
    std::string name = ext.substr(1);
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::toupper(c)); });
    return name;
}

namespace {

fs::path folderOf(const std::string& path) {
    fs::path dir = fs::path(path).parent_path();
    return dir.empty() ? fs::path(".") : dir;
}

std::string oneLine(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

}  // namespace

float linearToSrgb(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

void checkImageOutput(const std::string& path) {
    if (path.empty()) throw Error("--out: no file name given", kExitOutput);
    const Kind kind = kindOf(path);
    fs::path dir = folderOf(path);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        // The nearest existing ancestor says why: a file in the way, or nothing there.
        for (fs::path p = dir; !p.empty() && p != p.parent_path(); p = p.parent_path())
            if (fs::exists(p, ec) && !fs::is_directory(p, ec))
                throw Error(path + ": cannot write: " + p.string() + " is a file, not a folder", kExitOutput);
        throw Error(path + ": cannot write: folder " + dir.string() + " does not exist", kExitOutput);
    }
    if (fs::is_directory(path, ec)) throw Error(path + ": cannot write: is a folder", kExitOutput);
    if (::access(dir.c_str(), W_OK) != 0)
        throw Error(path + ": cannot write: " + std::strerror(errno), kExitOutput);
    // Formats other than PNG need the OpenImageIO module: say so now, not
    // after the render.
    if (kind != Kind::Png) oiioModule(path + ": cannot write " + formatOf(path), kExitOutput);
}

Image8 toSrgb8(const ImageRGBA& img) {
    Image8 out{img.width, img.height, std::vector<uint8_t>(size_t(img.width) * img.height * 3)};
    for (size_t i = 0, n = size_t(img.width) * img.height; i < n; ++i)
        for (int c = 0; c < 3; ++c)
            out.rgb[i * 3 + c] = uint8_t(std::lround(linearToSrgb(img.pixels[i * 4 + c]) * 255.0f));
    return out;
}

Image8 toSrgb8FromHalf(const uint16_t* rgbaHalf, uint32_t width, uint32_t height) {
    // A half has 65536 values: one table, filled as toSrgb8 converts each.
    static const std::vector<uint8_t> kTable = [] {
        std::vector<uint8_t> t(65536);
        for (uint32_t h = 0; h < t.size(); ++h)
            t[h] = uint8_t(std::lround(linearToSrgb(glm::unpackHalf1x16(uint16_t(h))) * 255.0f));
        return t;
    }();
    Image8 out{width, height, std::vector<uint8_t>(size_t(width) * height * 3)};
    for (size_t i = 0, n = size_t(width) * height; i < n; ++i)
        for (int c = 0; c < 3; ++c) out.rgb[i * 3 + c] = kTable[rgbaHalf[i * 4 + c]];
    return out;
}

bool isEightBitFormat(const std::string& path) {
    const std::string ext = extensionOf(path);
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

namespace {

// Why a write failed: the library's words (maybe none) and errno then.
struct WriteFailure {
    std::string why;
    int err = 0;
};
using FileWriter = std::function<std::optional<WriteFailure>(const std::string& file)>;

// Writes through a temporary file beside `path` and renames it into place,
// so a failed write never leaves a half-written image behind.
void writeAtomically(const std::string& path, const FileWriter& write) {
    fs::path final(path);
    fs::path tmp = final.parent_path() / ("." + final.stem().string() + ".tmp" + std::to_string(::getpid()) +
                                          final.extension().string());
    std::error_code ec;
    if (std::optional<WriteFailure> failed = write(tmp.string())) {
        fs::remove(tmp, ec);
        std::string why = oneLine(failed->why);
        // The reason, without the temporary file's name (the user never gave it).
        for (size_t at; (at = why.find(tmp.string())) != std::string::npos;) why.replace(at, tmp.string().size(), path);
        if (why.empty() || why.find_first_not_of(path + ": \"'") == std::string::npos)
            why = failed->err ? std::strerror(failed->err) : "the image library gave no reason";
        throw Error(path + ": cannot write: " + why, kExitOutput);
    }
    fs::rename(tmp, final, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw Error(path + ": cannot write: " + ec.message(), kExitOutput);
    }
}

// JPEG, TIFF and EXR: through the OpenImageIO module.
void writeThroughModule(const std::string& path, uint32_t width, uint32_t height, int channels,
                        VeduteOiioType fileType, VeduteOiioType dataType, const char* colorSpace, const void* px) {
    const VeduteOiioApi& oiio = oiioModule(path + ": cannot write " + formatOf(path), kExitOutput);
    writeAtomically(path, [&](const std::string& file) -> std::optional<WriteFailure> {
        char why[512] = {};
        int err = 0;
        if (oiio.write(file.c_str(), int(width), int(height), channels, fileType, dataType, colorSpace, px, why,
                       sizeof why, &err))
            return std::nullopt;
        return WriteFailure{why, err};
    });
}

}  // namespace

void writeImage8(const std::string& path, const Image8& img) {
    checkImageOutput(path);
    const Kind kind = kindOf(path);
    if (kind != Kind::Png) {
        writeThroughModule(path, img.width, img.height, 3, VEDUTE_OIIO_UINT8, VEDUTE_OIIO_UINT8, "sRGB",
                           img.rgb.data());
        return;
    }
    writeAtomically(path, [&](const std::string& file) -> std::optional<WriteFailure> {
        std::string why = png::writePng8(file, img.width, img.height, 3, img.rgb.data());
        if (why.empty()) return std::nullopt;
        return WriteFailure{why, 0};
    });
}

void writeImage(const std::string& path, const ImageRGBA& img) {
    checkImageOutput(path);
    const Kind kind = kindOf(path);
    if (kind == Kind::Png || kind == Kind::Jpeg) {
        writeImage8(path, toSrgb8(img));
    } else if (kind == Kind::Exr) {
        writeThroughModule(path, img.width, img.height, 4, VEDUTE_OIIO_HALF, VEDUTE_OIIO_FLOAT, "Linear",
                           img.pixels.data());
    } else {  // TIFF: 16-bit sRGB for print work
        std::vector<uint16_t> px(size_t(img.width) * img.height * 3);
        for (size_t i = 0, n = size_t(img.width) * img.height; i < n; ++i)
            for (int c = 0; c < 3; ++c)
                px[i * 3 + c] = uint16_t(std::lround(linearToSrgb(img.pixels[i * 4 + c]) * 65535.0f));
        writeThroughModule(path, img.width, img.height, 3, VEDUTE_OIIO_UINT16, VEDUTE_OIIO_UINT16, "sRGB",
                           px.data());
    }
}

bool isPngFile(const std::string& path) {
    if (extensionOf(path) == ".png") return true;
    static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    uint8_t head[8] = {};
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return false;
    const bool png = std::fread(head, 1, sizeof head, f) == sizeof head && std::memcmp(head, kSignature, 8) == 0;
    std::fclose(f);
    return png;
}

namespace {

// The first three channels, the last one repeated where there are fewer
// (grey + alpha gives grey, alpha, alpha), as readImage8 always did.
Image8 firstThreeChannels(uint32_t width, uint32_t height, int channels, const std::vector<uint8_t>& all) {
    Image8 img{width, height, std::vector<uint8_t>(size_t(width) * height * 3)};
    for (size_t i = 0, n = size_t(width) * height; i < n; ++i)
        for (int c = 0; c < 3; ++c) img.rgb[i * 3 + c] = all[i * size_t(channels) + size_t(std::min(c, channels - 1))];
    return img;
}

Image8 readPng8(const std::string& path) {
    png::PngReader in(path);
    if (!in.ok()) throw Error(path + ": cannot read image: " + in.error());
    const png::PngInfo& info = in.info();
    std::vector<uint8_t> rows(info.rowBytes() * size_t(info.height));
    if (!in.readRows(0, info.height, rows.data())) throw Error(path + ": cannot read image: " + in.error());
    const size_t pixels = size_t(info.width) * size_t(info.height);
    png::associateAlpha(info, rows.data(), pixels);  // colour premultiplied, as OpenImageIO gave it
    std::vector<uint8_t> all(pixels * size_t(info.channels));
    png::samplesTo8(info, rows.data(), all.size(), all.data());
    return firstThreeChannels(uint32_t(info.width), uint32_t(info.height), info.channels, all);
}

Image8 readThroughModule(const std::string& path) {
    const VeduteOiioApi& oiio = oiioModule(path + ": cannot read " + formatOf(path), kExitUsage);
    char why[512] = {};
    VeduteOiioLayout layout{};
    VeduteOiioReader* in = oiio.open(path.c_str(), 0, &layout, why, sizeof why);
    if (!in) throw Error(path + ": cannot read image: " + oneLine(why));
    std::vector<uint8_t> all(size_t(layout.width) * size_t(layout.height) * size_t(layout.channels));
    const bool ok = oiio.readRows(in, 0, layout.height, VEDUTE_OIIO_UINT8, all.data(), why, sizeof why);
    oiio.close(in);
    if (!ok) throw Error(path + ": cannot read image: " + oneLine(why));
    return firstThreeChannels(uint32_t(layout.width), uint32_t(layout.height), layout.channels, all);
}

}  // namespace

Image8 readImage8(const std::string& path) { return isPngFile(path) ? readPng8(path) : readThroughModule(path); }

}  // namespace vedute::image
