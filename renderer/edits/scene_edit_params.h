// EditParams over the scene's ParameterDictionary: how edit operators (editops/, which must not
// include renderer code) read "float gain" 2 and report errors at the parameter's file location.
#pragma once
#include "editops/edit_operator.h"
#include "core/paramdict.h"

namespace bendrt {

class SceneEditParams final : public EditParams {
  public:
    // `loc` is the directive's location, used for errors about absent parameters.
    // Relative file parameters resolve against `searchDirectory`.
    SceneEditParams(const ParameterDictionary &params, const FileLoc &loc, std::string searchDirectory = "")
        : p_(params), loc_(loc), searchDirectory_(std::move(searchDirectory)) {}
    bool Has(const std::string &name) const override { return p_.Find(name) != nullptr; }
    std::optional<double> Float(const std::string &name) const override;
    std::optional<int> Int(const std::string &name) const override;
    std::optional<std::string> String(const std::string &name) const override;
    std::vector<double> Floats(const std::string &name) const override;
    std::vector<int> Ints(const std::string &name) const override;
    std::optional<std::string> Path(const std::string &name) const override;
    [[noreturn]] void Fail(const std::string &name, const std::string &message) const override;
    // The location of parameter `name`, or the directive's.
    const FileLoc &LocOf(const std::string &name) const;

  private:
    const ParameterDictionary &p_;
    FileLoc loc_;
    std::string searchDirectory_;
};

}  // namespace bendrt
