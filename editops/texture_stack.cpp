#include "editops/texture_stack.h"

#include <stdexcept>

namespace bendrt {

int TextureStack::AddPlane(const std::string &name, std::vector<float> texels, PlaneEncoding enc) {
    if (texels.size() != PlaneSize())
        throw std::invalid_argument("plane \"" + name + "\" has " + std::to_string(texels.size()) +
                                    " texels, the stack needs " + std::to_string(PlaneSize()));
    if (FindPlane(name) >= 0) throw std::invalid_argument("plane \"" + name + "\" already exists");
    names_.push_back(name);
    encodings_.push_back(enc);
    data_.push_back(std::move(texels));
    return NumPlanes() - 1;
}

int TextureStack::FindPlane(const std::string &name) const {
    for (int i = 0; i < NumPlanes(); ++i)
        if (names_[i] == name) return i;
    return -1;
}

std::vector<int> TextureStack::Group(const std::string &group) const {
    std::vector<int> r;
    for (int i = 0; i < NumPlanes(); ++i)
        if (names_[i] == group || names_[i].rfind(group + ".", 0) == 0) r.push_back(i);
    return r;
}

}  // namespace bendrt
