#include "renderer/render/scene_save.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "core/file_bytes.h"
#include "core/file_path.h"
#include "materials/textures/image.h"
#include "renderer/scene/tokenizer.h"

namespace bendrt {

namespace {

namespace fs = std::filesystem;


// Byte ranges of directives in a scene file's text, found by its tokens: a directive runs from
// its keyword to the end of its last token.
class DirectiveSpans {
  public:
    DirectiveSpans(const std::string &text, const std::string &name) {
        lineStarts_.push_back(0);
        for (size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') lineStarts_.push_back(i + 1);
        auto tokens = Tokenizer::FromString(text, name);
        size_t start = std::string::npos, end = 0;
        FileLoc at;
        while (auto t = tokens->Next()) {
            const size_t offset = Offset(t->loc);
            if (IsDirectiveCandidate(*t)) {
                if (start != std::string::npos) spans_[{at.line, at.column}] = {start, end};
                start = offset;
                at = t->loc;
            }
            end = offset + t->text.size();
        }
        if (start != std::string::npos) spans_[{at.line, at.column}] = {start, end};
    }
    // The directive that starts at `loc`; a UserError if none does.
    std::pair<size_t, size_t> At(const FileLoc &loc) const {
        auto it = spans_.find({loc.line, loc.column});
        if (it == spans_.end()) throw UserError(loc, "save: no directive starts here in the scene file");
        return it->second;
    }

  private:
    size_t Offset(const FileLoc &loc) const { return lineStarts_[size_t(loc.line - 1)] + size_t(loc.column - 1); }
    std::vector<size_t> lineStarts_;
    std::map<std::pair<int, int>, std::pair<size_t, size_t>> spans_;
};

// A file name made from a mask's name: letters, digits, '-', '_' kept, anything else '_'.
std::string FileSafe(const std::string &name) {
    std::string s;
    for (char c : name) s += std::isalnum((unsigned char)c) || c == '-' || c == '_' ? c : '_';
    return s.empty() ? "mask" : s;
}

}  // namespace

std::string ParamsText(const ParameterDictionary &params) {
    std::string s;
    for (const auto &p : params.Parameters()) s += " " + p.ToSceneText();
    return s;
}

std::vector<std::string> SaveLiveScene(const LiveScene &live, const std::string &path, const SaveOptions &options) {
    const SceneDescription &desc = live.Description();
    const LiveChanges &changes = live.Changes();
    const std::string original = desc.filename;
    std::error_code ec;
    if (original.empty() || !fs::is_regular_file(original, ec))
        throw UserError("save: the scene was not loaded from a file, so there is no text to write it from");
    const fs::path target = fs::absolute(path).lexically_normal();
    if (fs::absolute(original).lexically_normal().parent_path() != target.parent_path())
        throw UserError(path + ": save: the scene's file names resolve against its directory (" +
                        fs::absolute(original).parent_path().string() + "); save it there");
    if (fs::absolute(original).lexically_normal() == target)
        throw UserError(path + ": save: that is the scene file itself; give another name");
    const std::string text = ReadFileBytes(original);
    DirectiveSpans spans(text, original);
    const std::string_view file = desc.filename;
    auto inMainFile = [&](const FileLoc &loc, const std::string &what) {
        if (loc.filename != file)
            throw UserError(loc, "save: " + what + " is in a file the scene includes; only the scene file itself is rewritten");
    };

    // Every directive to replace: byte range -> new text ("" removes it).
    std::map<size_t, std::pair<size_t, std::string>> replace;
    for (const auto &e : desc.edits) {
        inMainFile(e.loc, "an Edit directive");
        auto [b, end] = spans.At(e.loc);
        replace[b] = {end, ""};
    }
    for (const std::string &id : changes.materials) {
        size_t anonymous = size_t(-1);
        const SceneEntity &m = live.Scene().MaterialEntity(desc, id, &anonymous);
        if (m.loc.filename.empty())
            throw UserError("save: \"" + id + "\" is the default material, which no directive defines; give the scene a Material directive to change");
        inMainFile(m.loc, "material \"" + id + "\"");
        auto [b, end] = spans.At(m.loc);
        replace[b] = {end, anonymous != size_t(-1) ? "Material " + SceneQuoted(m.type) + ParamsText(m.params)
                                                   : "MakeNamedMaterial " + SceneQuoted(id) + ParamsText(m.params)};
    }
    std::vector<std::string> written;
    std::string masks;
    const fs::path dir = target.parent_path();
    for (const std::string &name : changes.masks) {
        for (const auto &m : desc.masks)
            if (m.name == name) {
                inMainFile(m.loc, "mask \"" + name + "\"");
                auto [b, end] = spans.At(m.loc);
                replace[b] = {end, ""};
            }
        auto mask = live.LiveMask(name);
        const std::string file = target.stem().string() + "." + FileSafe(name) + ".exr";
        WriteFloatImage((dir / file).string(), mask->width, mask->height, 1, mask->alpha.data(), {"A"});
        written.push_back((dir / file).string());
        if (auto note = options.maskNotes.find(name); note != options.maskNotes.end()) masks += "# " + note->second + "\n";
        masks += "Mask " + SceneQuoted(name) + " \"image\" \"string filename\" " + SceneQuoted(file) + "\n";
    }

    std::string out;
    size_t pos = 0;
    for (const auto &[b, r] : replace) {
        out.append(text, pos, b - pos);
        out += r.second;
        pos = r.first;
    }
    out.append(text, pos, std::string::npos);
    if (!out.empty() && out.back() != '\n') out += '\n';
    std::string edits;
    for (const auto &texture : live.EditableTextures()) {
        auto own = options.stacks.find(texture);
        for (const auto &e : own != options.stacks.end() ? own->second : live.EditStack(texture).edits)
            edits += "Edit " + SceneQuoted(texture) + " " + SceneQuoted(e.type) + ParamsText(e.params) + "\n";
    }
    if (!masks.empty() || !edits.empty())
        out += "\n# The edits (and the masks set live) as bendrt's live scene held them when it saved.\n" + masks + edits;
    WriteAtomically(target.string(), [&](const std::string &tmp) {
        std::ofstream f(tmp, std::ios::binary);
        f << out;
        if (!f.flush()) throw UserError(path + ": cannot write the scene");
    });
    written.insert(written.begin(), target.string());
    return written;
}

}  // namespace bendrt
