#include "renderer/edits/edit_locations.h"

#include <cstdio>

namespace bendrt {

EditLocations::EditLocations(const std::string &file, std::string owner, bool material)
    : owner_(std::move(owner)), material_(material), file_(InternFilename(file)) {}

FileLoc EditLocations::Directive(size_t edit) const { return FileLoc{file_, int(edit) + 1, 1}; }

FileLoc EditLocations::Parameter(size_t edit, size_t k, const std::string &name) {
    FileLoc loc{file_, int(edit) + 1, int(k) + 2};
    names_[{loc.line, loc.column}] = name;
    return loc;
}

std::string EditLocations::Describe(const std::string &message, std::string *parameter) const {
    const std::string prefix = std::string(file_) + ":";
    if (message.rfind(prefix, 0) != 0) return message;
    int line = 0, column = 0, used = 0;
    if (std::sscanf(message.c_str() + prefix.size(), "%d:%d: %n", &line, &column, &used) < 2 || used == 0)
        return message;
    if (auto it = names_.find({line, column}); it != names_.end() && parameter) *parameter = it->second;
    const std::string where = material_ ? "material \"" + owner_ + "\"" : "edit " + std::to_string(line) + " of \"" + owner_ + "\"";
    return where + ": " + message.substr(prefix.size() + used);
}

}  // namespace bendrt
