#include "core/image_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/file_path.h"
#include "core/heavy_library.h"

namespace bendrt {

namespace {

enum class Format { Exr, Png, Other };

// By content, so that a misnamed file still reads.
Format FormatOfFile(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UserError(path + ": cannot read image: no such file or not readable", OpenFailureCause(path));
    unsigned char m[8] = {};
    in.read(reinterpret_cast<char *>(m), 8);
    if (in.gcount() >= 4 && m[0] == 0x76 && m[1] == 0x2f && m[2] == 0x31 && m[3] == 0x01) return Format::Exr;
    static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
    if (in.gcount() == 8 && std::equal(m, m + 8, kPng)) return Format::Png;
    return Format::Other;
}

Format FormatOfName(const std::string &path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".exr" ? Format::Exr : ext == ".png" ? Format::Png : Format::Other;
}

}  // namespace

ImageFile ReadImageFile(const std::string &path) {
    switch (FormatOfFile(path)) {
    case Format::Exr: return ReadExrFile(path);
    case Format::Png: return ReadPngFile(path);
    default: return HeavyLibrary().ReadImage(path);
    }
}

ImageFile ImageFromBytes(int width, int height, int channels, const uint8_t *bytes) {
    ImageFile img;
    img.width = width;
    img.height = height;
    img.channels = channels;
    img.stored = StoredPixels::UInt8;
    img.pixels.resize(size_t(width) * height * channels);
    for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = bytes[i] / 255.f;
    return img;
}

ImageFile ReadImageFileAs(const std::string &path, const std::string &what) {
    try {
        return ReadImageFile(path);
    } catch (const UserError &e) {
        const std::string message = e.what(), prefix = path + ": cannot read image: ";
        if (message.rfind(prefix, 0) != 0) throw;
        throw UserError(path + ": cannot read " + what + ": " + message.substr(prefix.size()));
    }
}

void WriteImageFile(const std::string &path, const ImageFile &image) {
    if (image.width <= 0 || image.height <= 0 || image.channels <= 0 ||
        image.pixels.size() != size_t(image.width) * image.height * image.channels)
        throw UserError(path + ": cannot write image: " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                        "x" + std::to_string(image.channels) + " does not match its " +
                        std::to_string(image.pixels.size()) + " values");
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir);
    const Format format = FormatOfName(path);
    WriteAtomically(path, [&](const std::string &tmp) {
        switch (format) {
        case Format::Exr: WriteExrFile(tmp, image); break;
        case Format::Png: WritePngFile(tmp, image); break;
        default: HeavyLibrary().WriteImage(path, tmp, image);
        }
    });
}

}  // namespace bendrt
