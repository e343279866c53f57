// ImageFile: an image file's pixels as floats with what the renderer keeps of its header
// (channel names, data and display windows, attributes). EXR is read and written through
// OpenEXR and PNG through libpng, directly: loading OpenImageIO costs about half a second of
// dynamic linking (261 libraries), more than most commands run. Every other format goes through
// OpenImageIO in the on-demand library (heavy_library.h), loaded only when such a file is met.
// Semantics follow OpenImageIO's, which the project used before (tests/image_file_test.cpp
// compares the two): 8- and 16-bit values scaled to [0, 1], no colour conversion, EXR channels
// in OpenImageIO's order (R G B A first, then by layer), PNG alpha as stored (unassociated).
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace bendrt {

enum class StoredPixels { UInt8, UInt16, Half, Float, Other };

struct ImageFile {
    int width = 0, height = 0, channels = 0;
    // The data window's origin inside the display window, and the display window's size
    // (EXR crops; 0 = the data window's size).
    int x = 0, y = 0, fullWidth = 0, fullHeight = 0;
    std::vector<std::string> channelNames;  // empty: R, G, B, A / Y by count
    std::vector<float> pixels;              // interleaved channels, rows from the top
    StoredPixels stored = StoredPixels::Float;
    std::map<std::string, std::string> strings;  // string attributes
    std::map<std::string, float> floats;         // numeric attributes (e.g. mmPerTexel)
    // EXR's chromaticities (red, green, blue, white; x, y each): the colour space of the values.
    std::optional<std::array<float, 8>> chromaticities;
    float At(int px, int py, int c) const { return pixels[(size_t(py) * width + px) * channels + c]; }
    bool EightOrSixteenBit() const { return stored == StoredPixels::UInt8 || stored == StoredPixels::UInt16; }
    // An attribute, or "" / `otherwise` when the file has none.
    std::string String(const std::string &name) const {
        auto it = strings.find(name);
        return it == strings.end() ? std::string() : it->second;
    }
    float Float(const std::string &name, float otherwise) const {
        auto it = floats.find(name);
        return it == floats.end() ? otherwise : it->second;
    }
};

// An 8-bit image (w x h x channels interleaved bytes) to write: values / 255, which the
// writers round back exactly.
ImageFile ImageFromBytes(int width, int height, int channels, const uint8_t *bytes);

// Throws UserError "path: cannot read image: why".
ImageFile ReadImageFile(const std::string &path);
// The same with "path: cannot read WHAT: why" (what: "strokes", "SVBRDF EXR", ...).
ImageFile ReadImageFileAs(const std::string &path, const std::string &what);
// Writes the format the extension names (.exr: float, zip-compressed; .png: 8 bits, or 16 when
// `stored` is UInt16, values clamped to [0, 1] and rounded, unencoded; others via OpenImageIO:
// float, or 8/16 bits as `stored` says), through a temporary file and a rename, creating missing
// directories. Throws UserError naming the file.
void WriteImageFile(const std::string &path, const ImageFile &image);

// Backends (image_file.cpp dispatches): OpenEXR, libpng.
ImageFile ReadExrFile(const std::string &path);
void WriteExrFile(const std::string &path, const ImageFile &image);
ImageFile ReadPngFile(const std::string &path);
void WritePngFile(const std::string &path, const ImageFile &image);
// PNG in memory (the studio's previews and strokes): errors name `name`.
ImageFile DecodePngBytes(const std::string &bytes, const std::string &name);
std::string EncodePngBytes(const ImageFile &image);
// The order OpenImageIO gives EXR channels (as far as tests/image_file_test.cpp compares): by
// layer (the text before the last '.', the unlayered first), within a layer R/Red, G/Green,
// B/Blue, X, Y (Z here too when X and Y are there), real, imag, A/Alpha, AR, AG, AB, Z, Depth,
// Zback, then the rest in the file's (alphabetical) order. Returns the permutation of `names`.
std::vector<int> ExrChannelOrder(const std::vector<std::string> &names);

}  // namespace bendrt
