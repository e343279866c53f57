// TextureStack: the unit of editing. K named planes of H x W float32 (planar layout),
// a physical scale and an encoding. Materials expose their data as stacks (an SVBRDF's
// Rd/Rs/nu/nv/N/H groups, a DFMF-BTF's Y/U/V eigen-textures); edit operators are pure
// functions over stacks and know nothing of rendering.
#pragma once
#include <span>
#include <string>
#include <vector>

namespace bendrt {

enum class PlaneEncoding { Linear, Log };

class TextureStack {
  public:
    TextureStack() = default;
    TextureStack(int width, int height, float mmPerTexel = 0.f) : w_(width), h_(height), mmPerTexel_(mmPerTexel) {}

    int Width() const { return w_; }
    int Height() const { return h_; }
    size_t PlaneSize() const { return size_t(w_) * h_; }
    int NumPlanes() const { return int(names_.size()); }
    float MmPerTexel() const { return mmPerTexel_; }  // 0 when unknown
    void SetMmPerTexel(float v) { mmPerTexel_ = v; }

    // Adds a plane named "group.channel" (e.g. "Rd.R", "Y.3"); returns its index.
    // Throws std::invalid_argument for a duplicate name or a size mismatch.
    int AddPlane(const std::string &name, std::vector<float> texels, PlaneEncoding enc = PlaneEncoding::Linear);
    std::span<float> Plane(int i) { return {data_[i].data(), data_[i].size()}; }
    std::span<const float> Plane(int i) const { return {data_[i].data(), data_[i].size()}; }
    const std::string &PlaneName(int i) const { return names_[i]; }
    PlaneEncoding Encoding(int i) const { return encodings_[i]; }
    // Index of the plane with this exact name, or -1.
    int FindPlane(const std::string &name) const;
    // Indices of the planes of a group: names equal to `group` or starting with "group.".
    std::vector<int> Group(const std::string &group) const;

  private:
    int w_ = 0, h_ = 0;
    float mmPerTexel_ = 0;
    std::vector<std::string> names_;
    std::vector<PlaneEncoding> encodings_;
    std::vector<std::vector<float>> data_;
};

}  // namespace bendrt
