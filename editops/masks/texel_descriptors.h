// Texel descriptors of the stroke-driven masks (thesis 3.3.1): per texel the material's feature
// planes plus the magnitudes of 8 Gabor filters (orientations i pi/8, wavelength 3 texels, one
// octave of bandwidth, even and odd phase combined into a phase-free magnitude) on the
// lightness, each channel standardised over the texture (mean 0, deviation 1), gathered over
// the 5 x 5 neighbourhood (borders clamped): (10 + 8) x 25 = 450 dimensions for an SVBRDF.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "editops/masks/mask_material.h"

namespace bendrt {

class TexelDescriptors {
  public:
    static constexpr int kPatch = 5;
    static constexpr int kGaborOrientations = 8;
    static constexpr float kGaborWavelength = 3.f;

    explicit TexelDescriptors(const MaskMaterial &material);

    int Width() const { return w_; }
    int Height() const { return h_; }
    int Channels() const { return int(channels_.size()); }
    int Dimension() const { return Channels() * kPatch * kPatch; }
    // The descriptors of the given texels (y * width + x), one row each.
    Eigen::MatrixXf Rows(const std::vector<int> &texels) const;
    // Rows for the texels [begin, end) in raster order.
    Eigen::MatrixXf RowRange(int begin, int end) const;
    // The standardised channel maps (features, then Gabor magnitudes), for the stage images.
    const std::vector<std::vector<float>> &ChannelMaps() const { return channels_; }

  private:
    void Fill(int texel, float *row) const;
    int w_, h_;
    std::vector<std::vector<float>> channels_;
};

// |a_i - b_j|^2 for every row pair (one Eigen product; clamped at 0 against rounding): the
// distances the RBF kernels of the SVM and AppProp are built from.
Eigen::MatrixXf SquaredDistances(const Eigen::MatrixXf &a, const Eigen::MatrixXf &b);

// Mean 0, deviation 1 in place; a constant plane (deviation below 1e-6 of its scale) becomes
// zeros rather than amplified rounding noise.
void Standardise(std::vector<float> &plane);

// The 8 Gabor magnitudes of a plane (same size, row-major), unstandardised.
std::vector<std::vector<float>> GaborMagnitudes(const std::vector<float> &plane, int width, int height);

}  // namespace bendrt
