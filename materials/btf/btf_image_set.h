// BTFs as sets of per-direction images (issue: "BTFs from image sets"): one rectified image per
// (light, view) pair, named by the Bonn convention tl{θ}_pl{φ}_tv{θ}_pv{φ}.{png,exr,jpg} (degrees)
// or listed in a JSON index ({"images": [{"file": F, "light": [θ, φ], "view": [θ, φ]}, ...]}).
// `btf export` writes them from a BTF, `btf compress` makes a DFMF of them: colour model 11,
// per channel a truncated randomized SVD that streams over the images (FactoriseStreamingSvd).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "materials/btf/dfmf_btf.h"
#include "materials/btf/ubo2014_file.h"

namespace bendrt {

struct ImageSetEntry {
    std::string path;
    BtfDirection light, view;  // radians
};

// tl{θ}_pl{φ}_tv{θ}_pv{φ}.{ext} for directions in radians (angles printed in degrees, %g).
std::string BonnImageName(const BtfDirection &light, const BtfDirection &view, const std::string &ext);

// The images of a directory named by the Bonn convention (others are ignored; none is an error).
std::vector<ImageSetEntry> ScanBonnDirectory(const std::string &dir);
// The images a JSON index lists (relative paths resolve against the index's directory).
std::vector<ImageSetEntry> ReadImageSetIndex(const std::string &indexPath);

struct CompressedImageSet {
    BtfFile btf;
    double relativeError[3] = {0, 0, 0};
};

// Every light must appear with every view (the DFMF is a full light x view grid); images share
// one size; 8-bit images are sRGB-decoded, float images (EXR) taken as linear. Throws UserError
// naming the file or the missing pair.
CompressedImageSet CompressImageSet(const std::vector<ImageSetEntry> &images, const std::vector<uint32_t> &components,
                                    float mmPerTexel, const std::function<void(int pass)> &progress = {});

// Writes the decoded slices (linear RGB EXR, Bonn names) of the chosen light and view indices
// (empty: all); returns the files written.
std::vector<std::string> ExportImageSet(const DfmfBtf &btf, const std::string &dir, const std::vector<int> &lights,
                                        const std::vector<int> &views);

}  // namespace bendrt
