// SvbrdfMaps: Ashikhmin-Shirley parameter maps as measured by a linear light scanner
// (thesis Ch. 2.2.1): diffuse colour Rd (RGB), specular colour Rs (RGB), Phong-like exponents
// nu (along the tangent) and nv (along the bitangent), optionally a tangent-space normal N
// (+Z up) and a height H in mm. The data lives in a TextureStack whose groups (Rd, Rs, nu, nv,
// N, H) edit operators change; ParametersChanged() then validates and rebuilds the derived data
// (Mitsuba's parameters_changed: the constructor calls the same function).
#pragma once
#include <string>
#include <vector>

#include "editops/texture_stack.h"
#include "materials/editable_data.h"
#include "core/color.h"
#include "core/vecmath.h"

namespace bendrt {

// The Ashikhmin-Shirley parameters at one surface point.
struct AsParameters {
    RGB Rd, Rs;
    float nu = 1, nv = 1;
    Vector3f N{0, 0, 1};   // tangent space, unit length
    float specularWeight;  // probability of sampling the specular lobe
};

class SvbrdfMaps final : public EditableData {
  public:
    // Plane names, in the order AddPlane gets them; N and H are optional.
    static constexpr const char *kRequired[8] = {"Rd.R", "Rd.G", "Rd.B", "Rs.R", "Rs.G", "Rs.B", "nu", "nv"};
    static constexpr const char *kNormal[3] = {"N.X", "N.Y", "N.Z"};
    static constexpr const char *kHeight = "H";

    // Takes a stack holding at least the required planes. Throws std::invalid_argument naming
    // the plane (and texel) for missing planes, non-finite values, negative exponents,
    // Rd + Rs > 1 in a channel, or a normal map pointing below the surface.
    explicit SvbrdfMaps(TextureStack stack);

    int Width() const override { return stack_.Width(); }
    int Height() const override { return stack_.Height(); }
    float MmPerTexel() const override { return stack_.MmPerTexel(); }
    bool HasNormalMap() const { return normal_[0] >= 0; }
    bool HasHeight() const { return height_ >= 0; }

    // The editable data; call ParametersChanged() after changing it.
    TextureStack &Stack() { return stack_; }
    const TextureStack &Stack() const { return stack_; }
    void ParametersChanged();

    // EditableData (svbrdf_maps_edit.cpp): groups Rd, Rs (RGB, edited in luminance), nu, nv
    // (range log by default) and H (linear: heights may be negative); the edited copy is
    // clamped back into the model's domain (Rd, Rs >= 0, Rd + Rs <= 1 by lowering Rd,
    // exponents >= 0), the clamped texels counted in the warning, then ParametersChanged().
    std::string Kind() const override { return "SVBRDF maps"; }
    TextureStack EditStack() const override { return stack_; }
    std::vector<EditGroup> EditGroups() const override;
    EditedData WithEditedStack(const TextureStack &edited) const override;

    AsParameters Texel(int x, int y) const;
    // Bilinear lookup with wrap; st in texture units (1 = the whole map), t = 0 at row 0.
    AsParameters Lookup(Point2f st) const;

  private:
    TextureStack stack_;
    int required_[8];
    int normal_[3] = {-1, -1, -1};
    int height_ = -1;
    // Derived data, rebuilt by ParametersChanged(): the parameters of each texel packed
    // together (lookups touch 4 texels, not 4 x 12 planes) with the lobe-selection weight.
    std::vector<AsParameters> packed_;
};

}  // namespace bendrt
