// The mask types, one table: `Mask "name" TYPE ...` creates an alpha image that any `Edit`
// names with "string mask". `image` reads a file; mask generators (computed from strokes and a
// material) are later rows. A scene computes each mask once, at its first use, and every Edit
// naming it shares the result; generators that take seconds keep their result in MaskDiskCache.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "editops/masks/stroke_mask.h"
#include "materials/textures/texture.h"
#include "core/paramdict.h"
#include "core/registry.h"

namespace bendrt {

struct MaskImage {
    int width = 0, height = 0;
    std::vector<float> alpha;  // row-major, row 0 first (as the texture's planes), in [0, 1]
};

struct MaskCreateContext {
    const ParameterDictionary &params;
    const FileLoc &loc;
    const std::string &searchDirectory;
    const NamedTextures &textures;  // generators read the material they are computed on
};

struct MaskType {
    const char *name;
    const char *doc;  // markdown, opens with "### mask `name`"
    MaskImage (*create)(const MaskCreateContext &ctx);
    // Set for masks computed from strokes on a material: `bendrt mask NAME` offers exactly these.
    std::optional<StrokeMaskMethod> strokeMethod = std::nullopt;
};

// The table (mask_registry.cpp); each row is defined in its own file under renderer/edits/masks/.
const Registry<const MaskType *> &MaskTypeRegistry();
// The rows with a stroke method, in table order ("pushpins, svm, appprop"), for the CLI.
std::vector<const MaskType *> StrokeMaskTypes();
std::string StrokeMaskTypeList();

// Creates a mask of `type`; unknown types, bad and unused parameters are UserErrors.
MaskImage CreateMask(const std::string &type, const MaskCreateContext &ctx);

// The first channel of an image file (EXR, PNG or any format OpenImageIO reads, linear), clamped to [0, 1].
MaskImage ReadMaskFile(const std::string &path);

// Checks that a mask fits a texture of width x height; names the mask and both sizes.
void CheckMaskSize(const MaskImage &m, int width, int height, const std::string &what);

// A content-addressed cache of computed masks on disk: $BENDRT_CACHE_DIR, else
// $XDG_CACHE_HOME/bendrt, else ~/.cache/bendrt, subdirectory masks/. Keys hash everything the
// result depends on (input file contents, parameters, generator version), so a changed input
// never returns a stale mask. Unreadable or corrupt entries count as misses.
class MaskDiskCache {
  public:
    // A key from the bytes of each part (input files: their bytes, core/file_bytes.h).
    static std::string Key(const std::vector<std::string> &parts);
    // `note` travels with the mask (a generator's warnings, repeated on a cache hit).
    static std::optional<MaskImage> Load(const std::string &key, std::string *note = nullptr);
    static void Store(const std::string &key, const MaskImage &mask, const std::string &note = "");  // never throws: a cache
    static std::string Directory();
};

}  // namespace bendrt
