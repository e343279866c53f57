// A flat image (one grey or three RGB planes, linear) as EditableData, so `bendrt edit` on
// images runs the same code as edits of measured materials. One group, "image".
#pragma once
#include "materials/editable_data.h"

namespace bendrt {

class ImageEditData final : public EditableData {
  public:
    explicit ImageEditData(TextureStack stack) : stack_(std::move(stack)) {}
    std::string Kind() const override { return "image"; }
    int Width() const override { return stack_.Width(); }
    int Height() const override { return stack_.Height(); }
    float MmPerTexel() const override { return stack_.MmPerTexel(); }
    TextureStack EditStack() const override { return stack_; }
    std::vector<EditGroup> EditGroups() const override {
        std::vector<int> planes;
        for (int p = 0; p < stack_.NumPlanes(); ++p) planes.push_back(p);
        return {{"image", planes, EditMode::Image, EditRange::Log}};
    }
    EditedData WithEditedStack(const TextureStack &edited) const override {
        return {std::make_shared<ImageEditData>(edited), ""};
    }
    const TextureStack &Stack() const { return stack_; }

  private:
    TextureStack stack_;
};

}  // namespace bendrt
