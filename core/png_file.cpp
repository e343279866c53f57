// PNG through libpng: every bit depth and colour type read (palettes and low bit depths expanded,
// tRNS as alpha, 16-bit kept), channels as stored (grey, grey+alpha, RGB, RGBA); written as 8 bits,
// or 16 when the image says StoredPixels::UInt16.
// libpng reports errors by longjmp, so the calls live in functions whose frames hold no C++
// objects; the message is copied out and thrown afterwards.
#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/error.h"
#include "core/image_file.h"

namespace bendrt {

namespace {

struct PngErrorState {
    char message[256] = "";
};

void OnPngError(png_structp png, png_const_charp msg) {
    auto *state = static_cast<PngErrorState *>(png_get_error_ptr(png));
    std::snprintf(state->message, sizeof state->message, "%s", msg);
    png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}

struct PngHeader {
    png_uint_32 width = 0, height = 0;
    int channels = 0, bitDepth = 0;
};

// Reads the header into *h and, when rows != nullptr, the image into rows (allocated by the
// caller from the header: call twice). Returns false with state->message on error.
bool ReadPng(FILE *f, PngHeader *h, png_bytep *rows, PngErrorState *state) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, state, OnPngError, OnPngWarning);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
        return false;
    }
    png_init_io(png, f);
    png_read_info(png, info);
    png_set_expand(png);  // palette -> RGB, grey < 8 bits -> 8 bits, tRNS -> alpha
    if (png_get_bit_depth(png, info) == 16) png_set_swap(png);  // host (little-endian) order
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    h->width = png_get_image_width(png, info);
    h->height = png_get_image_height(png, info);
    h->channels = png_get_channels(png, info);
    h->bitDepth = png_get_bit_depth(png, info);
    if (rows) {
        png_read_image(png, rows);
        png_read_end(png, nullptr);
    }
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

bool WritePng(FILE *f, png_uint_32 w, png_uint_32 h, int channels, int bitDepth, png_bytep *rows, PngErrorState *state) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, state, OnPngError, OnPngWarning);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, info ? &info : nullptr);
        return false;
    }
    png_init_io(png, f);
    const int type = channels == 1   ? PNG_COLOR_TYPE_GRAY
                     : channels == 2 ? PNG_COLOR_TYPE_GRAY_ALPHA
                     : channels == 3 ? PNG_COLOR_TYPE_RGB
                                     : PNG_COLOR_TYPE_RGB_ALPHA;
    png_set_IHDR(png, info, w, h, bitDepth, type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    if (bitDepth == 16) png_set_swap(png);  // rows are in host (little-endian) order
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

namespace {

// Reads a PNG from `f` (closed here); errors are "NAME: cannot read image: why".
ImageFile ReadPngStream(FILE *f, const std::string &name) {
    PngErrorState state;
    PngHeader h;
    if (!ReadPng(f, &h, nullptr, &state)) {
        std::fclose(f);
        throw UserError(name + ": cannot read image: " + state.message);
    }
    if (h.width == 0 || h.height == 0 || uint64_t(h.width) * h.height > (uint64_t(1) << 31)) {
        std::fclose(f);
        throw UserError(name + ": cannot read image: " + std::to_string(h.width) + "x" + std::to_string(h.height) + " pixels");
    }
    const size_t bytes = h.bitDepth / 8, rowBytes = size_t(h.width) * h.channels * bytes;
    std::vector<png_byte> data(rowBytes * h.height);
    std::vector<png_bytep> rows(h.height);
    for (png_uint_32 y = 0; y < h.height; ++y) rows[y] = data.data() + y * rowBytes;
    std::rewind(f);
    const bool ok = ReadPng(f, &h, rows.data(), &state);
    std::fclose(f);
    if (!ok) throw UserError(name + ": cannot read image: " + state.message);
    ImageFile img;
    img.width = int(h.width);
    img.height = int(h.height);
    img.channels = h.channels;
    img.stored = bytes == 2 ? StoredPixels::UInt16 : StoredPixels::UInt8;
    const size_t n = size_t(h.width) * h.height * h.channels;
    img.pixels.resize(n);
    if (bytes == 2) {
        for (size_t i = 0; i < n; ++i) {
            uint16_t v;
            std::memcpy(&v, data.data() + 2 * i, 2);
            img.pixels[i] = float(v) / 65535.f;
        }
    } else {
        for (size_t i = 0; i < n; ++i) img.pixels[i] = float(data[i]) / 255.f;
    }
    return img;
}

// Writes `img` to `f` (not closed); errors are "NAME: cannot write image: why".
void WritePngStream(FILE *f, const ImageFile &img, const std::string &name) {
    if (img.channels < 1 || img.channels > 4)
        throw UserError(name + ": cannot write image: PNG holds 1 to 4 channels, not " + std::to_string(img.channels));
    const bool sixteen = img.stored == StoredPixels::UInt16;
    const size_t n = size_t(img.width) * img.height * img.channels, rowBytes = size_t(img.width) * img.channels * (sixteen ? 2 : 1);
    std::vector<png_byte> data(rowBytes * img.height);
    for (size_t i = 0; i < n; ++i) {
        const float v = std::isnan(img.pixels[i]) ? 0.f : std::clamp(img.pixels[i], 0.f, 1.f);
        if (sixteen) {
            const uint16_t q = uint16_t(v * 65535.f + 0.5f);
            std::memcpy(&data[2 * i], &q, 2);
        } else {
            data[i] = png_byte(v * 255.f + 0.5f);
        }
    }
    std::vector<png_bytep> rows(size_t(img.height));
    for (int y = 0; y < img.height; ++y) rows[size_t(y)] = data.data() + size_t(y) * rowBytes;
    PngErrorState state;
    if (!WritePng(f, png_uint_32(img.width), png_uint_32(img.height), img.channels, sixteen ? 16 : 8, rows.data(), &state))
        throw UserError(name + ": cannot write image: " + state.message);
}

}  // namespace

ImageFile ReadPngFile(const std::string &path) {
    FILE *f = std::fopen(path.c_str(), "rb");
    if (!f) throw UserError(path + ": cannot read image: " + std::strerror(errno), OpenFailureCause(path));
    return ReadPngStream(f, path);
}

void WritePngFile(const std::string &path, const ImageFile &img) {
    FILE *f = std::fopen(path.c_str(), "wb");
    if (!f) throw UserError(path + ": cannot write image: " + std::strerror(errno));
    try {
        WritePngStream(f, img, path);
    } catch (...) {
        std::fclose(f);
        throw;
    }
    if (std::fclose(f) != 0) throw UserError(path + ": cannot write image: " + std::strerror(errno));
}

ImageFile DecodePngBytes(const std::string &bytes, const std::string &name) {
    if (bytes.empty()) throw UserError(name + ": cannot read image: no data");
    FILE *f = fmemopen(const_cast<char *>(bytes.data()), bytes.size(), "rb");
    if (!f) throw UserError(name + ": cannot read image: " + std::strerror(errno));
    return ReadPngStream(f, name);
}

std::string EncodePngBytes(const ImageFile &img) {
    char *buffer = nullptr;
    size_t size = 0;
    FILE *f = open_memstream(&buffer, &size);
    if (!f) throw UserError(std::string("cannot encode PNG: ") + std::strerror(errno));
    try {
        WritePngStream(f, img, "<png in memory>");
    } catch (...) {
        std::fclose(f);
        std::free(buffer);
        throw;
    }
    std::fclose(f);
    std::string out(buffer, size);
    std::free(buffer);
    return out;
}

}  // namespace bendrt
