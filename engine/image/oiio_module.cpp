// libvedute_image_oiio.so: every image format but PNG, through OpenImageIO,
// behind the C table of image/oiio_module.hpp. Built as a MODULE library and
// loaded with dlopen by image/oiio_loader.cpp on first use; nothing else of
// the engine is linked into it. Exceptions stop here.
#include "image/oiio_module.hpp"

#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <cstdio>
#include <exception>
#include <string>

namespace {

OIIO::TypeDesc typeOf(int t) {
    switch (t) {
        case VEDUTE_OIIO_UINT8: return OIIO::TypeDesc::UINT8;
        case VEDUTE_OIIO_UINT16: return OIIO::TypeDesc::UINT16;
        case VEDUTE_OIIO_HALF: return OIIO::TypeDesc::HALF;
        default: return OIIO::TypeDesc::FLOAT;
    }
}

void say(char* err, size_t errSize, const std::string& why) {
    if (err && errSize) std::snprintf(err, errSize, "%s", why.c_str());
}

const char* libraryVersion() { return OIIO_VERSION_STRING; }

int writeImage(const char* path, int width, int height, int channels, int fileType, int dataType,
               const char* colorSpace, const void* pixels, char* err, size_t errSize, int* errnoOut) try {
    *errnoOut = 0;
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        *errnoOut = errno;
        say(err, errSize, OIIO::geterror());
        return 0;
    }
    OIIO::ImageSpec spec(width, height, channels, typeOf(fileType));
    spec.attribute("oiio:ColorSpace", colorSpace);
    bool ok = out->open(path, spec) && out->write_image(typeOf(dataType), pixels);
    ok = out->close() && ok;
    if (!ok) {
        *errnoOut = errno;
        say(err, errSize, out->geterror());
    }
    return ok ? 1 : 0;
} catch (const std::exception& e) {
    say(err, errSize, e.what());
    return 0;
}

}  // namespace

struct VeduteOiioReader {
    OIIO::ImageInput::unique_ptr in;
    OIIO::ImageSpec spec;
};

namespace {

VeduteOiioReader* openImage(const char* path, int straightAlpha, VeduteOiioLayout* layout, char* err,
                            size_t errSize) try {
    OIIO::ImageSpec config;
    if (straightAlpha) config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) {
        say(err, errSize, OIIO::geterror());
        return nullptr;
    }
    auto* r = new VeduteOiioReader{std::move(in), {}};
    r->spec = r->in->spec();
    const OIIO::ImageSpec& spec = r->spec;
    *layout = {spec.width,
               spec.height,
               spec.nchannels,
               spec.alpha_channel,
               spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0 ? 1 : 0,
               spec.tile_width > 0 ? 1 : 0};
    return r;
} catch (const std::exception& e) {
    say(err, errSize, e.what());
    return nullptr;
}

int readRows(VeduteOiioReader* r, int y0, int y1, int dataType, void* out, char* err, size_t errSize) try {
    const OIIO::ImageSpec& spec = r->spec;
    const int nch = spec.nchannels;
    const OIIO::TypeDesc type = typeOf(dataType);
    const bool ok = spec.tile_width > 0
                        ? r->in->read_image(0, 0, 0, nch, type, out)
                        : r->in->read_scanlines(0, 0, spec.y + y0, spec.y + y1, spec.z, 0, nch, type, out);
    if (!ok) say(err, errSize, r->in->geterror());
    return ok ? 1 : 0;
} catch (const std::exception& e) {
    say(err, errSize, e.what());
    return 0;
}

void closeImage(VeduteOiioReader* r) {
    if (!r) return;
    if (r->in) r->in->close();
    delete r;
}

const VeduteOiioApi kApi = {VEDUTE_OIIO_ABI_VERSION, libraryVersion, writeImage, openImage, readRows, closeImage};

}  // namespace

extern "C" __attribute__((visibility("default"))) const VeduteOiioApi* vedute_image_oiio_api(void) { return &kApi; }
