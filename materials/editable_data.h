// EditableData: how measured data (SVBRDF maps, a BTF's eigen-textures, a plain image) meets the
// edit operators. It exposes its planes as a TextureStack in named groups, and makes an edited
// copy from an edited stack (copy-on-write: the original stays usable unedited), validating it —
// the SVBRDF clamps into the Ashikhmin-Shirley domain, a BTF checks finite factors and counts the
// decoded values its decode clamps. No edit code knows the concrete types.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "editops/edit_domain.h"
#include "editops/texture_stack.h"

namespace bendrt {

struct EditGroup {
    std::string name;         // "Rd", "Y"
    std::vector<int> planes;  // indices into EditStack()
    EditMode mode;            // Image (one plane / RGB) or Components (eigen-textures)
    EditRange defaultRange;   // the range an Edit uses unless "string range" says otherwise
};

// The index of group `name` in `groups`, or -1; the names joined ("Y, U, V"), for errors.
inline int FindEditGroup(const std::vector<EditGroup> &groups, const std::string &name) {
    for (size_t i = 0; i < groups.size(); ++i)
        if (groups[i].name == name) return int(i);
    return -1;
}
inline std::string EditGroupNames(const std::vector<EditGroup> &groups) {
    std::string names;
    for (const auto &g : groups) names += (names.empty() ? "" : ", ") + g.name;
    return names;
}

struct EditedData;

class EditableData {
  public:
    virtual ~EditableData() = default;
    // "SVBRDF maps", "BTF", "image": for messages.
    virtual std::string Kind() const = 0;
    virtual TextureStack EditStack() const = 0;
    // The planes an edit of `group` needs, and the group's plane indices in that stack. By
    // default the whole stack; large data (a BTF's eigen-textures) returns the group's planes
    // alone, and WithEditedStack then replaces just those.
    virtual std::pair<TextureStack, std::vector<int>> EditStackFor(const EditGroup &group) const {
        return {EditStack(), group.planes};
    }
    virtual std::vector<EditGroup> EditGroups() const = 0;  // the first is the default group
    // A copy holding `edited` (the planes of EditStack(), or of EditStackFor(group)), validated.
    // Throws std::invalid_argument when the edit left the data unusable.
    virtual EditedData WithEditedStack(const TextureStack &edited) const = 0;

    virtual int Width() const = 0;
    virtual int Height() const = 0;
    virtual float MmPerTexel() const = 0;  // 0 when unknown
};

struct EditedData {
    std::shared_ptr<const EditableData> data;
    std::string warning;  // e.g. how many texels were clamped; empty when nothing to report
};

}  // namespace bendrt
