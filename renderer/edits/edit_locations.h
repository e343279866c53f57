// Locations for edits that come from a front end rather than a file (the Python module, the
// studio): edit i of a stack is line i + 1 of a pseudo-file ("<python>", "<studio>"; a material's
// parameters line 1), parameter k column k + 2. The scene's own code then reports errors exactly
// as for a scene file, and Describe turns the location back into which edit and which parameter.
#pragma once
#include <map>
#include <string>
#include <string_view>

#include "core/error.h"

namespace bendrt {

class EditLocations {
  public:
    // `file`: the pseudo-file; `owner`: the stack's texture, or with `material` the material
    // whose parameters these are.
    EditLocations(const std::string &file, std::string owner, bool material = false);
    FileLoc Directive(size_t edit) const;
    FileLoc Parameter(size_t edit, size_t k, const std::string &name);
    // "FILE:L:C: text" as `edit L of "leather": text`; *parameter (when given) is set to the
    // parameter the location names. Other messages are returned as they are.
    std::string Describe(const std::string &message, std::string *parameter) const;

  private:
    std::string owner_;
    bool material_;
    std::string_view file_;
    std::map<std::pair<int, int>, std::string> names_;
};

}  // namespace bendrt
