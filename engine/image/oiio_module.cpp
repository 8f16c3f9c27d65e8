// libvedute_image_oiio.so: every image format but PNG, through OpenImageIO,
// behind the C table of image/oiio_module.hpp. Built as a MODULE library and
// loaded with dlopen by image/oiio_loader.cpp on first use; nothing else of
// the engine is linked into it. Exceptions stop here.
#include "image/oiio_module.hpp"

#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <cstdio>
#include <exception>
#include <memory>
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

}  // namespace

struct VeduteOiioWriter {
    std::unique_ptr<OIIO::ImageOutput> out;
    int channels = 0;
    bool tiled = false, failed = false;
};

namespace {

VeduteOiioWriter* openWriter(const char* path, int width, int height, int channels, int fileType,
                             const char* colorSpace, int tileSize, int* tiled, char* err, size_t errSize,
                             int* errnoOut) try {
    *errnoOut = 0;
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        *errnoOut = errno;
        say(err, errSize, OIIO::geterror());
        return nullptr;
    }
    OIIO::ImageSpec spec(width, height, channels, typeOf(fileType));
    spec.attribute("oiio:ColorSpace", colorSpace);
    const bool tiles = tileSize > 0 && out->supports("tiles");
    if (tiles) {
        spec.tile_width = tileSize;
        spec.tile_height = tileSize;
        spec.tile_depth = 1;
    }
    if (!out->open(path, spec)) {
        *errnoOut = errno;
        say(err, errSize, out->geterror());
        return nullptr;
    }
    *tiled = tiles ? 1 : 0;
    auto* w = new VeduteOiioWriter{std::move(out), channels, tiles, false};
    return w;
} catch (const std::exception& e) {
    say(err, errSize, e.what());
    return nullptr;
}

int writeRegion(VeduteOiioWriter* w, int x0, int x1, int y0, int y1, int dataType, const void* pixels, char* err,
                size_t errSize, int* errnoOut) try {
    *errnoOut = 0;
    const OIIO::TypeDesc type = typeOf(dataType);
    const bool ok = w->tiled ? w->out->write_tiles(x0, x1, y0, y1, 0, 1, type, pixels)
                             : x0 == 0 && x1 == w->out->spec().width && w->out->write_scanlines(y0, y1, 0, type, pixels);
    if (!ok) {
        w->failed = true;
        *errnoOut = errno;
        say(err, errSize, w->out->has_error() ? w->out->geterror() : std::string("a region not on the file's grid"));
    }
    return ok ? 1 : 0;
} catch (const std::exception& e) {
    w->failed = true;
    say(err, errSize, e.what());
    return 0;
}

int closeWriter(VeduteOiioWriter* w, char* err, size_t errSize, int* errnoOut) try {
    *errnoOut = 0;
    if (!w) return 0;
    bool ok = w->out->close() && !w->failed;
    if (!ok && w->out->has_error()) {
        *errnoOut = errno;
        say(err, errSize, w->out->geterror());
    }
    delete w;
    return ok ? 1 : 0;
} catch (const std::exception& e) {
    delete w;
    say(err, errSize, e.what());
    return 0;
}

const VeduteOiioApi kApi = {VEDUTE_OIIO_ABI_VERSION, libraryVersion, writeImage, openImage, readRows, closeImage,
                            openWriter, writeRegion, closeWriter};

}  // namespace

extern "C" __attribute__((visibility("default"))) const VeduteOiioApi* vedute_image_oiio_api(void) { return &kApi; }
