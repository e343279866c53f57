#include "renderer/edits/scene_edit_params.h"

#include "core/file_path.h"

namespace bendrt {

std::optional<double> SceneEditParams::Float(const std::string &name) const {
    if (!p_.Find(name)) return std::nullopt;
    return p_.GetOneFloat(name, 0);
}

std::optional<int> SceneEditParams::Int(const std::string &name) const {
    if (!p_.Find(name)) return std::nullopt;
    return p_.GetOneInt(name, 0);
}

std::optional<std::string> SceneEditParams::String(const std::string &name) const {
    if (!p_.Find(name)) return std::nullopt;
    return p_.GetOneString(name, "");
}

std::optional<std::string> SceneEditParams::Path(const std::string &name) const {
    if (!p_.Find(name)) return std::nullopt;
    return ResolveFilePath(searchDirectory_, p_.GetOneString(name, ""));
}

std::vector<double> SceneEditParams::Floats(const std::string &name) const {
    auto v = p_.GetFloatArray(name);
    return {v.begin(), v.end()};
}

std::vector<int> SceneEditParams::Ints(const std::string &name) const { return p_.GetIntArray(name); }

const FileLoc &SceneEditParams::LocOf(const std::string &name) const {
    const ParsedParameter *pp = p_.Find(name);
    return pp ? pp->loc : loc_;
}

void SceneEditParams::Fail(const std::string &name, const std::string &message) const {
    throw UserError(LocOf(name), "\"" + name + "\": " + message);
}

}  // namespace bendrt
