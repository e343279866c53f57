#include "renderer/scene/parser.h"

#include <charconv>
#include <filesystem>
#include <functional>
#include <map>

#include "core/file_bytes.h"
#include "core/file_path.h"
#include "core/float_file.h"
#include "core/spectrum.h"
#include "renderer/scene/scene_builder.h"
#include "renderer/scene/tokenizer.h"

namespace bendrt {

namespace {


// A stack of tokenizers (Include/Import push one) with one token of look-ahead.
class TokenStream {
  public:
    struct Source {
        std::unique_ptr<Tokenizer> tokenizer;
        bool isImport = false;
    };
    std::function<void()> onImportEnd;

    void Push(std::unique_ptr<Tokenizer> t, bool isImport) {
        sources_.push_back(Source{std::move(t), isImport});
    }
    std::optional<Token> Next() {
        if (peeked_) {
            auto t = std::move(peeked_);
            peeked_.reset();
            return t;
        }
        while (!sources_.empty()) {
            auto t = sources_.back().tokenizer->Next();
            if (t) return t;
            // The graphics state of an Import is restored only after the directive that
            // was being read when the file ended (FlushImportEnds), not in mid-directive.
            pendingImportEnds_ += sources_.back().isImport;
            sources_.pop_back();
        }
        return std::nullopt;
    }
    const Token *Peek() {
        if (!peeked_) peeked_ = Next();
        return peeked_ ? &*peeked_ : nullptr;
    }
    void FlushImportEnds() {
        for (; pendingImportEnds_ > 0; --pendingImportEnds_)
            if (onImportEnd) onImportEnd();
    }
    // Error recovery: drop tokens up to the next thing that looks like a directive.
    void SkipToDirective() {
        while (const Token *t = Peek()) {
            if (IsDirectiveCandidate(*t)) return;
            Next();
        }
    }

  private:
    std::vector<Source> sources_;
    std::optional<Token> peeked_;
    int pendingImportEnds_ = 0;
};

class Parser {
  public:
    Parser(SceneDescription *scene, std::string searchDir)
        : scene_(scene), builder_(scene), searchDir_(std::move(searchDir)) {
        tokens_.onImportEnd = [this] { builder_.PopImport(); };
    }
    void Run(std::unique_ptr<Tokenizer> main);
    // A bare parameter list ("type name" value ...), all of the text; errors as UserError.
    ParameterDictionary ParameterList(std::unique_ptr<Tokenizer> t) {
        tokens_.Push(std::move(t), false);
        ParameterDictionary p = ParseParameters();
        if (const Token *extra = tokens_.Peek())
            throw UserError(extra->loc, "\"" + std::string(extra->text) + "\": expected a \"type name\" parameter declaration");
        return p;
    }

  private:
    Token Expect(const FileLoc &directiveLoc) {
        auto t = tokens_.Next();
        if (!t) throw UserError(directiveLoc, "premature end of file");
        return *t;
    }
    std::string ExpectString(const FileLoc &loc) {
        Token t = Expect(loc);
        if (!t.IsQuoted()) throw UserError(t.loc, "expected a quoted string, got \"" + std::string(t.text) + "\"");
        return t.Dequoted();
    }
    double ExpectNumber(const FileLoc &loc) {
        Token t = Expect(loc);
        double v;
        if (!ParseNumber(t.text, &v)) throw UserError(t.loc, "expected a number, got \"" + std::string(t.text) + "\"");
        return v;
    }
    Vector3f ExpectVector(const FileLoc &loc) {
        float x = float(ExpectNumber(loc)), y = float(ExpectNumber(loc)), z = float(ExpectNumber(loc));
        return {x, y, z};
    }
    void ExpectMatrix(const FileLoc &loc, double m[16]) {
        Token open = Expect(loc);
        if (open.text != "[") throw UserError(open.loc, "expected '[' before 16 matrix values");
        for (int i = 0; i < 16; ++i) m[i] = ExpectNumber(loc);
        Token close = Expect(loc);
        if (close.text != "]") throw UserError(close.loc, "expected ']' after 16 matrix values");
    }
    ParsedParameter ParseOneParameter(const Token &decl);
    ParameterDictionary ParseParameters();
    void ReadSpectrumFile(ParsedParameter *p);
    void Include(const Token &directive, bool isImport);
    void Dispatch(const Token &directive);
    bool DispatchTransform(std::string_view directive, const FileLoc &loc);

    SceneDescription *scene_;
    SceneBuilder builder_;
    std::string searchDir_;
    TokenStream tokens_;
    ErrorCollector errors_;
    bool warnedTransformBegin_ = false;
};

ParsedParameter Parser::ParseOneParameter(const Token &decl) {
    ParsedParameter p;
    p.loc = decl.loc;
    std::string d = decl.Dequoted();
    std::vector<std::string> words;
    size_t i = 0;
    while (i < d.size()) {
        while (i < d.size() && std::isspace((unsigned char)d[i])) ++i;
        size_t j = i;
        while (j < d.size() && !std::isspace((unsigned char)d[j])) ++j;
        if (j > i) words.push_back(d.substr(i, j - i));
        i = j;
    }
    if (words.size() != 2) throw UserError(decl.loc, "Unable to find parameter name from \"" + d + "\"");
    p.type = words[0];
    p.name = words[1];
    static const std::map<std::string, std::string> types = {
        {"integer", "integer"}, {"float", "float"},   {"point2", "point2"}, {"vector2", "vector2"},
        {"point3", "point3"},   {"vector3", "vector3"}, {"normal3", "normal"}, {"normal", "normal"},
        {"bool", "bool"},       {"string", "string"}, {"texture", "texture"}, {"rgb", "rgb"},
        {"blackbody", "blackbody"}, {"spectrum", "spectrum"}};
    auto it = types.find(p.type);
    if (it == types.end()) {
        std::string hint;
        if (p.type == "point" || p.type == "vector" || p.type == "color")
            hint = " (a pbrt-v3 name: use point3, vector3 or rgb)";
        throw UserError(decl.loc, "\"" + p.type + "\": unknown parameter type" + hint);
    }
    p.type = it->second;

    auto addValue = [&](const Token &v) {
        double num;
        if (v.IsQuoted()) {
            std::string s = v.Dequoted();
            if (p.type == "bool" && (s == "true" || s == "false")) p.bools.push_back(s == "true");
            else p.strings.push_back(s);
        } else if (v.text == "true" || v.text == "false") {
            p.bools.push_back(v.text == "true");
        } else if (ParseNumber(v.text, &num)) {
            p.numbers.push_back(num);
        } else {
            throw UserError(v.loc, "\"" + std::string(v.text) + "\": unexpected token in parameter list of \"" +
                                       p.name + "\"");
        }
    };
    Token v = Expect(decl.loc);
    if (v.text == "[") {
        while (true) {
            Token t = Expect(decl.loc);
            if (t.text == "]") break;
            addValue(t);
        }
    } else {
        addValue(v);
    }
    int kinds = !p.numbers.empty() + !p.strings.empty() + !p.bools.empty();
    if (kinds > 1) throw UserError(decl.loc, "\"" + p.name + "\": mixed value types in parameter list");
    bool numeric = p.type == "integer" || p.type == "float" || p.type == "point2" || p.type == "vector2" ||
                   p.type == "point3" || p.type == "vector3" || p.type == "normal" || p.type == "rgb" ||
                   p.type == "blackbody";
    if (numeric && (!p.strings.empty() || !p.bools.empty()))
        throw UserError(decl.loc, "\"" + p.name + "\": non-numeric values provided for numeric-valued parameter");
    if ((p.type == "string" || p.type == "texture") && (!p.numbers.empty() || !p.bools.empty()))
        throw UserError(decl.loc, "\"" + p.name + "\": non-string values provided for string-valued parameter");
    if (p.type == "bool" && (!p.numbers.empty() || !p.strings.empty()))
        throw UserError(decl.loc, "\"" + p.name + "\": non-Boolean values provided for Boolean-valued parameter");
    if (p.type == "spectrum" && !p.bools.empty())
        throw UserError(decl.loc, "\"" + p.name + "\": Boolean values provided for spectrum-valued parameter");
    if (kinds == 0) throw UserError(decl.loc, "\"" + p.name + "\": no values provided");
    return p;
}

ParameterDictionary Parser::ParseParameters() {
    std::vector<ParsedParameter> params;
    while (const Token *t = tokens_.Peek()) {
        if (!t->IsQuoted()) break;
        Token decl = *tokens_.Next();
        params.push_back(ParseOneParameter(decl));
    }
    // A parameter given twice: the later one is used, as pbrt-v4 does (its lookups find the
    // last; the shadowed one counts as used). bendrt says so at the one it drops.
    std::vector<ParsedParameter> kept;
    for (size_t i = 0; i < params.size(); ++i) {
        size_t later = i + 1;
        while (later < params.size() && params[later].name != params[i].name) ++later;
        if (later < params.size()) {
            Warning(&params[i].loc, "\"" + params[i].name + "\": given again at line " +
                                        std::to_string(params[later].loc.line) + "; the later value is used (as pbrt-v4)");
            continue;
        }
        if (params[i].type == "spectrum" && params[i].strings.size() == 1 && !NamedSpectrumRGB(params[i].strings[0]))
            ReadSpectrumFile(&params[i]);
        kept.push_back(std::move(params[i]));
    }
    ParameterDictionary dict(std::move(kept));
    dict.SetColorSpace(builder_.CurrentColorSpace());
    return dict;
}

// "spectrum NAME" "file.spd": not a named spectrum, so a file of wavelength/value pairs (nm;
// whitespace separated, '#' comments), as pbrt-v4's PiecewiseLinearSpectrum::Read, relative
// to the scene's directory. The parameter becomes those pairs.
void Parser::ReadSpectrumFile(ParsedParameter *p) {
    const std::string file = p->strings[0];
    const std::string path = ResolveFilePath(searchDir_, file);
    std::string text;
    try {
        text = ReadFileBytes(path);
    } catch (const UserError &) {
        throw UserError(p->loc, "\"" + p->name + "\": \"" + file +
                                    "\" is neither a named spectrum nor a readable spectrum file (" + path + ")");
    }
    std::vector<double> numbers =
        ParseFloatFile(text, path, "spectrum file for \"" + p->name + "\" at " + p->loc.ToString());
    if (numbers.empty() || numbers.size() % 2)
        throw UserError(p->loc, "\"" + p->name + "\": spectrum file \"" + file + "\" has " +
                                    std::to_string(numbers.size()) + " numbers; expected wavelength/value pairs");
    p->strings.clear();
    p->numbers = std::move(numbers);
}

void Parser::Include(const Token &directive, bool isImport) {
    std::string file = ExpectString(directive.loc);
    if (isImport && !builder_.InWorld())
        throw UserError(directive.loc, "Import statement only allowed inside world definition block.");
    std::string path = ResolveFilePath(searchDir_, file);
    auto t = Tokenizer::FromFile(path, &directive.loc);
    if (isImport) builder_.PushImport();
    tokens_.Push(std::move(t), isImport);
}

void Parser::Run(std::unique_ptr<Tokenizer> main) {
    tokens_.Push(std::move(main), false);
    while (true) {
        std::optional<Token> t;
        try {
            t = tokens_.Next();
            if (!t) break;
            Dispatch(*t);
            tokens_.FlushImportEnds();
        } catch (const UserError &e) {
            errors_.Add(e);
            try {
                tokens_.SkipToDirective();
            } catch (const UserError &e2) {
                errors_.Add(e2);
            }
        } catch (const std::exception &e) {
            // Library exceptions (e.g. a singular matrix) carry no location: add the directive's.
            if (t) errors_.Add(t->loc, e.what());
            else errors_.Add(UserError(e.what()));
            tokens_.SkipToDirective();
        }
        tokens_.FlushImportEnds();
    }
    tokens_.FlushImportEnds();
    builder_.EndOfFile(&errors_);
    errors_.ThrowIfAny();
}

// The transform directives (pbrt-v4's CTM and its deprecated and motion-blur forms): false
// when `d` is none of them.
bool Parser::DispatchTransform(std::string_view d, const FileLoc &loc) {
    if (d == "TransformBegin" || d == "TransformEnd") {
        if (!warnedTransformBegin_)
            Warning(&loc, std::string(d) + " is deprecated and should be replaced with Attribute" +
                              (d == "TransformBegin" ? "Begin" : "End"));
        warnedTransformBegin_ = true;
        if (d == "TransformBegin") builder_.AttributeBegin(loc);
        else builder_.AttributeEnd(loc);
    } else if (d == "Identity") builder_.Identity();
    else if (d == "Translate") builder_.Translate(ExpectVector(loc));
    else if (d == "Scale") builder_.Scale(ExpectVector(loc));
    else if (d == "Rotate") {
        float angle = float(ExpectNumber(loc));
        builder_.Rotate(angle, ExpectVector(loc));
    } else if (d == "LookAt") {
        Vector3f e = ExpectVector(loc), l = ExpectVector(loc), u = ExpectVector(loc);
        builder_.LookAt(e, l, u);
    } else if (d == "Transform" || d == "ConcatTransform") {
        double m[16];
        ExpectMatrix(loc, m);
        if (d == "Transform") builder_.Transform(m);
        else builder_.ConcatTransform(m);
    } else if (d == "CoordinateSystem") builder_.CoordinateSystem(ExpectString(loc));
    else if (d == "CoordSysTransform") builder_.CoordSysTransform(ExpectString(loc), loc);
    else if (d == "ReverseOrientation") builder_.ReverseOrientation();
    else if (d == "TransformTimes") {
        const double start = ExpectNumber(loc), end = ExpectNumber(loc);
        builder_.TransformTimes(float(start), float(end), loc);
    } else if (d == "ActiveTransform") {
        Token which = Expect(loc);
        if (which.text == "StartTime") builder_.ActiveTransform(SceneBuilder::kStart);
        else if (which.text == "EndTime") builder_.ActiveTransform(SceneBuilder::kEnd);
        else if (which.text == "All") builder_.ActiveTransform(SceneBuilder::kAll);
        else throw UserError(which.loc, "Unknown ActiveTransform type \"" + std::string(which.text) + "\"");
    } else {
        return false;
    }
    return true;
}

void Parser::Dispatch(const Token &tok) {
    const FileLoc &loc = tok.loc;
    std::string_view d = tok.text;
    auto typeAndParams = [&](auto method) {
        std::string type = ExpectString(loc);
        ParameterDictionary params = ParseParameters();
        (builder_.*method)(type, std::move(params), loc);
    };

    if (d == "AttributeBegin") builder_.AttributeBegin(loc);
    else if (d == "AttributeEnd") builder_.AttributeEnd(loc);
    else if (d == "Attribute") typeAndParams(&SceneBuilder::Attribute);
    else if (DispatchTransform(d, loc)) return;
    else if (d == "WorldBegin") builder_.WorldBegin(loc);
    else if (d == "Camera") typeAndParams(&SceneBuilder::Camera);
    else if (d == "Film") typeAndParams(&SceneBuilder::Film);
    else if (d == "Sampler") typeAndParams(&SceneBuilder::Sampler);
    else if (d == "PixelFilter") typeAndParams(&SceneBuilder::PixelFilter);
    else if (d == "Integrator") typeAndParams(&SceneBuilder::Integrator);
    else if (d == "Accelerator") typeAndParams(&SceneBuilder::Accelerator);
    else if (d == "ColorSpace") builder_.ColorSpace(ExpectString(loc), loc);
    else if (d == "Option") {
        Token decl = Expect(loc);
        if (!decl.IsQuoted()) throw UserError(decl.loc, "Option needs a \"type name\" declaration");
        ParsedParameter p = ParseOneParameter(decl);
        builder_.Option(p.name, p.ToString(), loc);
    } else if (d == "Shape") typeAndParams(&SceneBuilder::Shape);
    else if (d == "LightSource") typeAndParams(&SceneBuilder::LightSource);
    else if (d == "AreaLightSource") typeAndParams(&SceneBuilder::AreaLightSource);
    else if (d == "Material") typeAndParams(&SceneBuilder::Material);
    else if (d == "MakeNamedMaterial") typeAndParams(&SceneBuilder::MakeNamedMaterial);
    else if (d == "NamedMaterial") builder_.NamedMaterial(ExpectString(loc), loc);
    else if (d == "Texture") {
        std::string name = ExpectString(loc), kind = ExpectString(loc), type = ExpectString(loc);
        builder_.Texture(name, kind, type, ParseParameters(), loc);
    } else if (d == "ObjectBegin") builder_.ObjectBegin(ExpectString(loc), loc);
    else if (d == "ObjectEnd") builder_.ObjectEnd(loc);
    else if (d == "ObjectInstance") builder_.ObjectInstance(ExpectString(loc), loc);
    else if (d == "Mask" || d == "Edit") {
        std::string first = ExpectString(loc), type = ExpectString(loc);
        if (d == "Mask") builder_.Mask(first, type, ParseParameters(), loc);
        else builder_.Edit(first, type, ParseParameters(), loc);
    } else if (d == "Include") Include(tok, false);
    else if (d == "Import") Include(tok, true);
    else if (d == "MakeNamedMedium") {
        std::string name = ExpectString(loc);
        builder_.MakeNamedMedium(name, ParseParameters(), loc);
    } else if (d == "MediumInterface") {
        // One name is both sides (pbrt-v4).
        std::string inside = ExpectString(loc), outside = inside;
        if (tokens_.Peek() && tokens_.Peek()->IsQuoted()) outside = ExpectString(loc);
        builder_.MediumInterface(inside, outside, loc);
    } else {
        throw UserError(loc, "Unknown directive: " + std::string(d));
    }
}

}  // namespace

ParameterDictionary ParseParameterList(const std::string &text, const std::string &name) {
    SceneDescription unused;
    Parser parser(&unused, ".");
    return parser.ParameterList(Tokenizer::FromString(text, name));
}

SceneDescription ParseSceneString(const std::string &text, const std::string &name,
                                  const std::string &searchDir) {
    SceneDescription scene;
    scene.filename = name;
    scene.searchDirectory = searchDir;
    Parser parser(&scene, searchDir);
    parser.Run(Tokenizer::FromString(text, name));
    return scene;
}

SceneDescription ParseSceneFile(const std::string &path) {
    namespace fs = std::filesystem;
    std::string dir = fs::path(path).parent_path().string();
    if (dir.empty()) dir = ".";
    SceneDescription scene;
    scene.filename = path;
    scene.searchDirectory = dir;
    Parser parser(&scene, dir);
    parser.Run(Tokenizer::FromFile(path, nullptr));
    return scene;
}

}  // namespace bendrt
