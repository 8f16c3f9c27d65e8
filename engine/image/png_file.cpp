#include "image/png_file.hpp"

#include <png.h>

#include <bit>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace vedute::image::png {

namespace {

constexpr size_t kMessageSize = 256;

}  // namespace

// What a libpng read or write holds: the file, libpng's structs and the
// error buffer its error handler writes to.
struct PngHandles {
    FILE* file = nullptr;
    png_structp png = nullptr;
    png_infop info = nullptr;
    char message[kMessageSize] = {};
};

struct PngReader::State : PngHandles {};

namespace {

// libpng reports an error by calling onError, which longjmps back to the
// setjmp in guarded(). Everything between the two -- the step functions
// below and libpng itself -- is plain C: no C++ object with a destructor is
// alive in those frames, so the jump skips no cleanup.
void onError(png_structp png, png_const_charp msg) {
    char* out = static_cast<char*>(png_get_error_ptr(png));
    std::snprintf(out, kMessageSize, "%s", msg && *msg ? msg : "libpng failed without a reason");
    png_longjmp(png, 1);
}

// As with OpenImageIO: warnings (a bad CRC in an ancillary chunk, say) do
// not stop the read.
void onWarning(png_structp, png_const_charp) {}

void readFromFile(png_structp png, png_bytep data, size_t n) {
    FILE* f = static_cast<FILE*>(png_get_io_ptr(png));
    if (std::fread(data, 1, n, f) == n) return;
    png_error(png, std::ferror(f) ? std::strerror(errno) : "the file ends early (truncated)");
}

void writeToFile(png_structp png, png_bytep data, size_t n) {
    if (std::fwrite(data, 1, n, static_cast<FILE*>(png_get_io_ptr(png))) != n) png_error(png, std::strerror(errno));
}

void flushFile(png_structp png) {
    if (std::fflush(static_cast<FILE*>(png_get_io_ptr(png))) != 0) png_error(png, std::strerror(errno));
}

// The one setjmp frame: runs `step(job)` and returns false if libpng failed
// inside it (the reason is in the error buffer given at creation).
bool guarded(png_structp png, void (*step)(void*), void* job) {
    if (setjmp(png_jmpbuf(png))) return false;
    step(job);
    return true;
}

struct HeaderJob {
    png_structp png;
    png_infop info;
    PngInfo* out;
};

void readHeaderStep(void* p) {
    auto* job = static_cast<HeaderJob*>(p);
    png_structp png = job->png;
    png_infop info = job->info;
    png_read_info(png, info);
    png_set_expand(png);  // palette -> RGB, grey < 8 bits -> 8, tRNS -> alpha
    if constexpr (std::endian::native == std::endian::little) png_set_swap(png);
    const bool interlaced = png_get_interlace_type(png, info) != PNG_INTERLACE_NONE;
    if (interlaced) png_set_interlace_handling(png);
    png_read_update_info(png, info);
    PngInfo& o = *job->out;
    o.width = int(png_get_image_width(png, info));
    o.height = int(png_get_image_height(png, info));
    o.channels = png_get_channels(png, info);
    o.bitDepth = png_get_bit_depth(png, info);
    o.interlaced = interlaced;
    o.gamma = 1.0f;
    int intent = 0;
    double fileGamma = 0.0;
    if (!png_get_sRGB(png, info, &intent) && png_get_gAMA(png, info, &fileGamma) && fileGamma > 0.0) {
        const float g = float(1.0 / fileGamma);  // rounded to 0.01 as OpenImageIO does
        o.gamma = std::roundf(float(100.0 * double(g))) / 100.0f;
    }
}

struct RowsJob {
    png_structp png;
    png_bytep first;
    size_t rowBytes;
    int count;
};

void readRowsStep(void* p) {
    auto* job = static_cast<RowsJob*>(p);
    for (int i = 0; i < job->count; ++i) png_read_row(job->png, job->first + size_t(i) * job->rowBytes, nullptr);
}

struct ImageJob {
    png_structp png;
    png_bytepp rows;
};

void readImageStep(void* p) {
    auto* job = static_cast<ImageJob*>(p);
    png_read_image(job->png, job->rows);
    png_read_end(job->png, nullptr);
}

struct WriteJob {
    png_structp png;
    png_infop info;
    uint32_t width, height;
    int channels;
    const uint8_t* pixels;
};

void writeStep(void* p) {
    auto* job = static_cast<WriteJob*>(p);
    static const int kColourType[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
                                      PNG_COLOR_TYPE_RGB_ALPHA};
    png_set_IHDR(job->png, job->info, job->width, job->height, 8, kColourType[job->channels - 1], PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // The sRGB, gAMA and cHRM chunks OpenImageIO wrote for sRGB pixels.
    png_set_sRGB_gAMA_and_cHRM(job->png, job->info, PNG_sRGB_INTENT_ABSOLUTE);
    png_write_info(job->png, job->info);
    const size_t stride = size_t(job->width) * size_t(job->channels);
    for (uint32_t y = 0; y < job->height; ++y) png_write_row(job->png, job->pixels + size_t(y) * stride);
    png_write_end(job->png, job->info);
}

struct WriteState {
    FILE* file = nullptr;
    png_structp png = nullptr;
    png_infop info = nullptr;
    char message[kMessageSize] = {};
};

}  // namespace

PngReader::PngReader(const std::string& path) : path_(path) { opened_ = open(); }

PngReader::~PngReader() { close(); }

bool PngReader::fail(const std::string& why) {
    error_ = why;
    close();
    return false;
}

bool PngReader::open() {
    FILE* f = std::fopen(path_.c_str(), "rb");
    if (!f) return fail(std::strerror(errno));
    png_byte sig[8];
    const size_t got = std::fread(sig, 1, sizeof sig, f);
    if (got != sizeof sig || png_sig_cmp(sig, 0, sizeof sig) != 0) {
        const int err = std::ferror(f) ? errno : 0;
        std::fclose(f);
        return fail(err ? std::strerror(err) : got == 0 ? "empty file" : "not a PNG file");
    }
    state_ = new State;
    state_->file = f;
    state_->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, state_->message, onError, onWarning);
    if (state_->png) state_->info = png_create_info_struct(state_->png);
    if (!state_->info) return fail("out of memory");
    png_set_read_fn(state_->png, f, readFromFile);
    png_set_sig_bytes(state_->png, int(sizeof sig));
    HeaderJob job{state_->png, state_->info, &info_};
    if (!guarded(state_->png, readHeaderStep, &job)) return fail(state_->message);
    nextRow_ = 0;
    return true;
}

void PngReader::close() {
    if (!state_) return;
    if (state_->png) png_destroy_read_struct(&state_->png, state_->info ? &state_->info : nullptr, nullptr);
    if (state_->file) std::fclose(state_->file);
    delete state_;
    state_ = nullptr;
    whole_.clear();
    whole_.shrink_to_fit();
}

bool PngReader::readRows(int y0, int y1, void* out) {
    if (y0 < 0 || y1 > info_.height || y0 >= y1) return fail("rows " + std::to_string(y0) + ".." + std::to_string(y1) +
                                                             " are outside the image");
    const size_t rowBytes = info_.rowBytes();
    auto* dst = static_cast<png_bytep>(out);
    if (info_.interlaced && !whole_.empty()) {
        std::memcpy(dst, whole_.data() + size_t(y0) * rowBytes, size_t(y1 - y0) * rowBytes);
        return true;
    }
    if (!info_.interlaced && y0 < nextRow_) {
        close();  // rows come in file order: start again for an earlier one
        if (!open()) return false;
    }
    if (!state_) return false;  // an earlier failure closed the file; error_ says why
    if (info_.interlaced) {
        whole_.resize(rowBytes * size_t(info_.height));
        std::vector<png_bytep> rows(size_t(info_.height));
        for (size_t i = 0; i < rows.size(); ++i) rows[i] = whole_.data() + i * rowBytes;
        ImageJob job{state_->png, rows.data()};
        if (!guarded(state_->png, readImageStep, &job)) return fail(state_->message);
        return readRows(y0, y1, out);
    }
    RowsJob skip{state_->png, dst, rowBytes, 1};  // rows before y0 land in out and are overwritten
    for (; nextRow_ < y0; ++nextRow_)
        if (!guarded(state_->png, readRowsStep, &skip)) return fail(state_->message);
    RowsJob job{state_->png, dst, rowBytes, y1 - y0};
    if (!guarded(state_->png, readRowsStep, &job)) return fail(state_->message);
    nextRow_ = y1;
    return true;
}

namespace {

void writeHeaderStep(void* p) {
    auto* job = static_cast<WriteJob*>(p);
    static const int kColourType[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
                                      PNG_COLOR_TYPE_RGB_ALPHA};
    png_set_IHDR(job->png, job->info, job->width, job->height, 8, kColourType[job->channels - 1], PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_sRGB_gAMA_and_cHRM(job->png, job->info, PNG_sRGB_INTENT_ABSOLUTE);  // as writePng8
    png_write_info(job->png, job->info);
}

void writeRowsStep(void* p) {
    auto* job = static_cast<WriteJob*>(p);  // height: the rows to write
    const size_t stride = size_t(job->width) * size_t(job->channels);
    for (uint32_t y = 0; y < job->height; ++y) png_write_row(job->png, job->pixels + size_t(y) * stride);
}

void writeEndStep(void* p) {
    auto* job = static_cast<WriteJob*>(p);
    png_write_end(job->png, job->info);
}

}  // namespace

struct PngRowWriter::State : PngHandles {};

PngRowWriter::PngRowWriter(const std::string& path, uint32_t width, uint32_t height, int channels)
    : width_(width), height_(height), channels_(channels) {
    if (channels < 1 || channels > 4) {
        fail("PNG holds 1 to 4 channels, not " + std::to_string(channels));
        return;
    }
    state_ = new State;
    state_->file = std::fopen(path.c_str(), "wb");
    if (!state_->file) {
        fail(std::strerror(errno));
        return;
    }
    state_->png = png_create_write_struct(PNG_LIBPNG_VER_STRING, state_->message, onError, onWarning);
    if (state_->png) state_->info = png_create_info_struct(state_->png);
    if (!state_->info) {
        fail("out of memory");
        return;
    }
    png_set_write_fn(state_->png, state_->file, writeToFile, flushFile);
    WriteJob job{state_->png, state_->info, width, height, channels, nullptr};
    if (!guarded(state_->png, writeHeaderStep, &job)) fail(state_->message);
}

PngRowWriter::~PngRowWriter() { release(); }

void PngRowWriter::release() {
    if (!state_) return;
    if (state_->png) png_destroy_write_struct(&state_->png, state_->info ? &state_->info : nullptr);
    if (state_->file) std::fclose(state_->file);
    delete state_;
    state_ = nullptr;
}

bool PngRowWriter::fail(const std::string& why) {
    if (error_.empty()) error_ = why;
    release();
    return false;
}

bool PngRowWriter::writeRows(const uint8_t* rows, uint32_t count) {
    if (!state_) return false;
    if (written_ + count > height_) return fail("more rows than the image's " + std::to_string(height_));
    WriteJob job{state_->png, state_->info, width_, count, channels_, rows};
    if (!guarded(state_->png, writeRowsStep, &job)) return fail(state_->message);
    written_ += count;
    return true;
}

bool PngRowWriter::finish() {
    if (!state_) return false;
    if (written_ != height_) return fail(std::to_string(written_) + " of " + std::to_string(height_) + " rows written");
    WriteJob job{state_->png, state_->info, width_, height_, channels_, nullptr};
    if (!guarded(state_->png, writeEndStep, &job)) return fail(state_->message);
    png_destroy_write_struct(&state_->png, &state_->info);
    const int closeError = std::fclose(state_->file) != 0 ? errno : 0;
    state_->file = nullptr;
    release();
    if (closeError) return fail(std::strerror(closeError));
    return true;
}

std::string writePng8(const std::string& path, uint32_t width, uint32_t height, int channels, const uint8_t* pixels) {
    if (channels < 1 || channels > 4) return "PNG holds 1 to 4 channels, not " + std::to_string(channels);
    WriteState s;
    s.file = std::fopen(path.c_str(), "wb");
    if (!s.file) return std::strerror(errno);
    s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, s.message, onError, onWarning);
    if (s.png) s.info = png_create_info_struct(s.png);
    bool ok = s.info != nullptr;
    if (!ok) std::snprintf(s.message, kMessageSize, "out of memory");
    if (ok) {
        png_set_write_fn(s.png, s.file, writeToFile, flushFile);
        WriteJob job{s.png, s.info, width, height, channels, pixels};
        ok = guarded(s.png, writeStep, &job);
    }
    if (s.png) png_destroy_write_struct(&s.png, s.info ? &s.info : nullptr);
    const int closeError = std::fclose(s.file) != 0 ? errno : 0;
    if (!ok) return s.message;
    if (closeError) return std::strerror(closeError);
    return "";
}

}  // namespace vedute::image::png
