// The renderer's side of the stroke-driven masks: what a material shows the mask methods
// (MaskMaterial), reading strokes, and one call that computes a mask through the disk cache.
// The choices for each material kind:
//   SVBRDF: features R_d (RGB), R_s (RGB), ln(1 + nu), ln(1 + nv), N.x, N.y (0 without a normal
//           map) = the thesis' 8 + 2; lightness L* of R_d's luminance, or of R_s's when R_d is
//           constant (a metal, as the thesis' steel).
//   BTF:    features the leading eigen-texture coefficients Y.0-Y.5, U.0-U.1, V.0-V.1 (as many as
//           the file has, 10 at most) in place of the AS parameters: they carry most of the
//           variance of every light/view pair; lightness L* of the frontal slice (lit and
//           viewed from the zenith), the BTF's counterpart of the diffuse colour.
#pragma once
#include <string>

#include "editops/masks/stroke_mask.h"
#include "materials/editable_data.h"

namespace bendrt {

struct MaskCreateContext;
struct MaskImage;
class SvbrdfMaps;
class DfmfBtf;

MaskMaterial MaskMaterialFromSvbrdf(const SvbrdfMaps &maps);
MaskMaterial MaskMaterialFromBtf(const DfmfBtf &btf);
// SvbrdfMaps or DfmfBtf; throws UserError naming `what` for other kinds.
MaskMaterial MaskMaterialFrom(const EditableData &data, const std::string &what);
// An SVBRDF EXR or a .btf file.
MaskMaterial LoadMaskMaterial(const std::string &path);

// Reads a strokes image (PNG, EXR or any format OpenImageIO reads, 8 or 16 bit) and labels it; errors
// name the file.
StrokeLabels ReadStrokes(const std::string &path, int width, int height);

// ComputeStrokeMask through MaskDiskCache: the key hashes the build (BuildIdentity), the method,
// seed, strokes' labels and the material's features and lightness, so a second run with the
// same inputs and binary reads the result. *cached says whether it did. A pushpins fallback is
// returned but never stored.
StrokeMaskResult CachedStrokeMask(StrokeMaskMethod method, const MaskMaterial &material, const StrokeLabels &strokes,
                                  const StrokeMaskOptions &options, bool *cached);

// The body of the scene's stroke-mask rows (`Mask "m" "pushpins"|"svm"|"appprop"`):
// "string texture" names an svbrdf or btf texture defined before the Mask, "string strokes" the
// strokes image (relative to the scene), "integer seed" (default 1); errors at the parameter.
MaskImage CreateStrokeMask(const MaskCreateContext &ctx, StrokeMaskMethod method);

}  // namespace bendrt
