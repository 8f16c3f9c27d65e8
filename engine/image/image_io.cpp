#include "image/image_io.hpp"

#include "core/error.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace fs = std::filesystem;

namespace vedute::image {

namespace {

enum class Kind { Png, Jpeg, Tiff, Exr };

Kind kindOf(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".png") return Kind::Png;
    if (ext == ".jpg" || ext == ".jpeg") return Kind::Jpeg;
    if (ext == ".tif" || ext == ".tiff") return Kind::Tiff;
    if (ext == ".exr") return Kind::Exr;
    throw Error(path + ": unknown image format '" + (ext.empty() ? std::string("(no extension)") : ext) +
                    "' (use .png, .jpg, .tif or .exr)",
                kExitOutput);
}

fs::path folderOf(const std::string& path) {
    fs::path dir = fs::path(path).parent_path();
    return dir.empty() ? fs::path(".") : dir;
}

}  // namespace

float linearToSrgb(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

void checkImageOutput(const std::string& path) {
    if (path.empty()) throw Error("--out: no file name given", kExitOutput);
    kindOf(path);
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
}

Image8 toSrgb8(const ImageRGBA& img) {
    Image8 out{img.width, img.height, std::vector<uint8_t>(size_t(img.width) * img.height * 3)};
    for (size_t i = 0, n = size_t(img.width) * img.height; i < n; ++i)
        for (int c = 0; c < 3; ++c)
            out.rgb[i * 3 + c] = uint8_t(std::lround(linearToSrgb(img.pixels[i * 4 + c]) * 255.0f));
    return out;
}

namespace {

// Writes through a temporary file beside `path` and renames it into place,
// so a failed write never leaves a half-written image behind.
void writeAtomically(const std::string& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc type, const void* data) {
    checkImageOutput(path);
    fs::path final(path);
    fs::path tmp = final.parent_path() / ("." + final.stem().string() + ".tmp" + std::to_string(::getpid()) +
                                          final.extension().string());
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) throw Error(path + ": cannot write: " + OIIO::geterror(), kExitOutput);
    bool ok = out->open(tmp.string(), spec) && out->write_image(type, data);
    ok = out->close() && ok;
    std::error_code ec;
    if (!ok) {
        const int err = errno;
        std::string why = out->geterror();
        fs::remove(tmp, ec);
        // The reason, without the temporary file's name (the user never gave it).
        for (size_t at; (at = why.find(tmp.string())) != std::string::npos;) why.replace(at, tmp.string().size(), path);
        if (why.empty() || why.find_first_not_of(path + ": \"'") == std::string::npos)
            why = err ? std::strerror(err) : "the image library gave no reason";
        throw Error(path + ": cannot write: " + why, kExitOutput);
    }
    fs::rename(tmp, final, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw Error(path + ": cannot write: " + ec.message(), kExitOutput);
    }
}

}  // namespace

void writeImage8(const std::string& path, const Image8& img) {
    OIIO::ImageSpec spec(int(img.width), int(img.height), 3, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    writeAtomically(path, spec, OIIO::TypeDesc::UINT8, img.rgb.data());
}

void writeImage(const std::string& path, const ImageRGBA& img) {
    Kind kind = kindOf(path);
    if (kind == Kind::Png || kind == Kind::Jpeg) {
        writeImage8(path, toSrgb8(img));
    } else if (kind == Kind::Exr) {
        OIIO::ImageSpec spec(int(img.width), int(img.height), 4, OIIO::TypeDesc::HALF);
        spec.attribute("oiio:ColorSpace", "Linear");
        writeAtomically(path, spec, OIIO::TypeDesc::FLOAT, img.pixels.data());
    } else {  // TIFF: 16-bit sRGB for print work
        std::vector<uint16_t> px(size_t(img.width) * img.height * 3);
        for (size_t i = 0, n = size_t(img.width) * img.height; i < n; ++i)
            for (int c = 0; c < 3; ++c)
                px[i * 3 + c] = uint16_t(std::lround(linearToSrgb(img.pixels[i * 4 + c]) * 65535.0f));
        OIIO::ImageSpec spec(int(img.width), int(img.height), 3, OIIO::TypeDesc::UINT16);
        spec.attribute("oiio:ColorSpace", "sRGB");
        writeAtomically(path, spec, OIIO::TypeDesc::UINT16, px.data());
    }
}

Image8 readImage8(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw Error(path + ": cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    Image8 img{uint32_t(spec.width), uint32_t(spec.height), {}};
    std::vector<uint8_t> all(size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, all.data()))
        throw Error(path + ": cannot read image: " + in->geterror());
    img.rgb.resize(size_t(spec.width) * spec.height * 3);
    for (size_t i = 0, n = size_t(spec.width) * spec.height; i < n; ++i)
        for (int c = 0; c < 3; ++c) img.rgb[i * 3 + c] = all[i * spec.nchannels + std::min(c, spec.nchannels - 1)];
    return img;
}

}  // namespace vedute::image
