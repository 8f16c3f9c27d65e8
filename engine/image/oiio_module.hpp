// The narrow C interface of libvedute_image_oiio.so: OpenImageIO behind a
// table of plain functions, so the executables do not link OpenImageIO and
// its dependency tree (OpenVDB, GDAL, FFmpeg, OpenCV, ...) and load it only
// when a file in a format other than PNG is read or written.
//
// C types only: no exception, std::string or OIIO type crosses it. Every
// function that can fail returns 0 (or null) and writes one line of reason
// into `err` (errSize bytes, NUL-terminated).
#pragma once

#include <cstddef>

extern "C" {

// Bumped whenever the table below changes, so a stale module is refused.
enum { VEDUTE_OIIO_ABI_VERSION = 2 };

// Pixel sample types, in memory and in the file.
enum VeduteOiioType { VEDUTE_OIIO_UINT8 = 1, VEDUTE_OIIO_UINT16 = 2, VEDUTE_OIIO_HALF = 3, VEDUTE_OIIO_FLOAT = 4 };

struct VeduteOiioLayout {
    int width, height, channels;
    int alphaChannel;   // -1: none
    int straightAlpha;  // 1: alpha stored unassociated and given as stored
    int tiled;          // 1: read whole, whatever rows are asked for
};

struct VeduteOiioReader;  // an open image file (opaque)
struct VeduteOiioWriter;  // an image file being written in parts (opaque)

struct VeduteOiioApi {
    int abiVersion;  // VEDUTE_OIIO_ABI_VERSION
    const char* (*libraryVersion)(void);

    // Writes width x height pixels of `channels` samples of `dataType` as
    // `fileType` samples into `path`, in the format its extension names,
    // tagged with `colorSpace`. Returns 1 on success; on failure 0, with the
    // library's reason in err (possibly empty) and *errnoOut set to errno
    // as it was when the write failed.
    int (*write)(const char* path, int width, int height, int channels, int fileType, int dataType,
                 const char* colorSpace, const void* pixels, char* err, size_t errSize, int* errnoOut);

    // Opens `path` for reading; straightAlpha 1 asks for alpha as stored.
    // Returns null (reason in err) when it cannot.
    VeduteOiioReader* (*open)(const char* path, int straightAlpha, VeduteOiioLayout* layout, char* err,
                              size_t errSize);
    // Rows [y0, y1) as `channels` samples of `dataType` a pixel into `out`
    // (all rows for a tiled file). Returns 1 on success.
    int (*readRows)(VeduteOiioReader* reader, int y0, int y1, int dataType, void* out, char* err, size_t errSize);
    void (*close)(VeduteOiioReader* reader);

    // Streaming writes (posters larger than memory): opens `path` for a
    // width x height image of `channels` samples of `fileType`, in tiles of
    // tileSize (a multiple of 16) where the format has tiles (TIFF, EXR;
    // *tiled set to 1), else in scanlines (*tiled 0). Null on failure.
    VeduteOiioWriter* (*openWriter)(const char* path, int width, int height, int channels, int fileType,
                                    const char* colorSpace, int tileSize, int* tiled, char* err, size_t errSize,
                                    int* errnoOut);
    // Pixels [x0, x1) x [y0, y1) as `channels` samples of `dataType`, rows
    // packed. Tiled: the bounds fall on tile borders (or the image's end);
    // scanlines: whole rows (x0 = 0, x1 = width), top to bottom, each once.
    int (*writeRegion)(VeduteOiioWriter* writer, int x0, int x1, int y0, int y1, int dataType, const void* pixels,
                       char* err, size_t errSize, int* errnoOut);
    // Closes the file and frees the writer (also after a failure); 1 when
    // the file was completed.
    int (*closeWriter)(VeduteOiioWriter* writer, char* err, size_t errSize, int* errnoOut);
};

// The module's one exported symbol.
const VeduteOiioApi* vedute_image_oiio_api(void);
typedef const VeduteOiioApi* (*VeduteOiioApiFn)(void);

}  // extern "C"
