// Registry<Row>: the one lookup over a plugin table (materials, textures, shapes, lights, edit
// operators, masks). A row has at least `name` and `doc` (a markdown block opening its file);
// rows may be held by value or by pointer. Names in errors, `bendrt help KIND` and the README
// reference all come from the table, so a new plugin is one file plus one row.
#pragma once
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.h"

namespace bendrt {

template <typename Row>
class Registry {
  public:
    // `kind` names the plugin kind in messages: "material type", "edit operator".
    constexpr Registry(std::span<const Row> rows, const char *kind) : rows_(rows), kind_(kind) {}

    static const auto &Deref(const Row &r) {
        if constexpr (std::is_pointer_v<Row>) return *r;
        else return r;
    }

    // The row of that name, or nullptr.
    const auto *Find(const std::string &name) const {
        for (const Row &r : rows_)
            if (name == Deref(r).name) return &Deref(r);
        return static_cast<decltype(&Deref(rows_[0]))>(nullptr);
    }
    // The row of that name, or a UserError at `loc`: "\"x\": material type unknown (a, b, c)".
    const auto &Get(const std::string &name, const FileLoc &loc) const {
        if (const auto *r = Find(name)) return *r;
        throw UnknownType(loc, kind_, name, " (" + NameList() + ")");
    }
    std::vector<std::string> Names() const {
        std::vector<std::string> n;
        for (const Row &r : rows_) n.push_back(Deref(r).name);
        return n;
    }
    // "a, b, c": for messages and --help texts.
    std::string NameList() const {
        std::string s;
        for (const Row &r : rows_) s += (s.empty() ? "" : ", ") + std::string(Deref(r).name);
        return s;
    }
    // Every row's documentation block in table order, separated by blank lines.
    std::string Reference() const {
        std::string s;
        for (const Row &r : rows_) s += std::string(s.empty() ? "" : "\n") + Deref(r).doc;
        return s;
    }
    std::span<const Row> Rows() const { return rows_; }

  private:
    std::span<const Row> rows_;
    const char *kind_;
};

}  // namespace bendrt
