#include "renderer/shapes/gltf_schema.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"

namespace bendrt {

namespace {

using json = nlohmann::json;

// A property's expected type: a JSON kind, optionally the schema of object/array items.
struct Rule {
    enum Kind { String, Bool, Number, Uint, Object, ArrayOf, MapOf, Any } kind;
    const char *item = nullptr;  // object schema name for Object/ArrayOf/MapOf items, or a scalar kind
};

using Schema = std::map<std::string, Rule>;

const std::map<std::string, Schema> &Schemas() {
    static const std::map<std::string, Schema> s = {
        {"root", {{"asset", {Rule::Object, "asset"}}, {"scene", {Rule::Uint}}, {"scenes", {Rule::ArrayOf, "scene"}},
                  {"nodes", {Rule::ArrayOf, "node"}}, {"meshes", {Rule::ArrayOf, "mesh"}},
                  {"accessors", {Rule::ArrayOf, "accessor"}}, {"bufferViews", {Rule::ArrayOf, "bufferView"}},
                  {"buffers", {Rule::ArrayOf, "buffer"}}, {"materials", {Rule::ArrayOf, "material"}},
                  {"textures", {Rule::ArrayOf, "texture"}}, {"images", {Rule::ArrayOf, "image"}},
                  {"samplers", {Rule::ArrayOf, "sampler"}}, {"extensionsUsed", {Rule::ArrayOf, "#string"}},
                  {"extensionsRequired", {Rule::ArrayOf, "#string"}}, {"animations", {Rule::ArrayOf, ""}},
                  {"skins", {Rule::ArrayOf, ""}}, {"cameras", {Rule::ArrayOf, ""}}}},
        {"asset", {{"version", {Rule::String}}, {"generator", {Rule::String}}, {"copyright", {Rule::String}},
                   {"minVersion", {Rule::String}}}},
        {"scene", {{"nodes", {Rule::ArrayOf, "#uint"}}, {"name", {Rule::String}}}},
        {"node", {{"name", {Rule::String}}, {"children", {Rule::ArrayOf, "#uint"}}, {"mesh", {Rule::Uint}},
                  {"camera", {Rule::Uint}}, {"skin", {Rule::Uint}}, {"matrix", {Rule::ArrayOf, "#number"}},
                  {"rotation", {Rule::ArrayOf, "#number"}}, {"scale", {Rule::ArrayOf, "#number"}},
                  {"translation", {Rule::ArrayOf, "#number"}}, {"weights", {Rule::ArrayOf, "#number"}}}},
        {"mesh", {{"name", {Rule::String}}, {"primitives", {Rule::ArrayOf, "primitive"}},
                  {"weights", {Rule::ArrayOf, "#number"}}}},
        {"primitive", {{"attributes", {Rule::MapOf, "#uint"}}, {"indices", {Rule::Uint}}, {"material", {Rule::Uint}},
                       {"mode", {Rule::Uint}}, {"targets", {Rule::ArrayOf, ""}}}},
        {"accessor", {{"name", {Rule::String}}, {"bufferView", {Rule::Uint}}, {"byteOffset", {Rule::Uint}},
                      {"componentType", {Rule::Uint}}, {"normalized", {Rule::Bool}}, {"count", {Rule::Uint}},
                      {"type", {Rule::String}}, {"max", {Rule::ArrayOf, "#number"}}, {"min", {Rule::ArrayOf, "#number"}},
                      {"sparse", {Rule::Object, ""}}}},
        {"bufferView", {{"name", {Rule::String}}, {"buffer", {Rule::Uint}}, {"byteOffset", {Rule::Uint}},
                        {"byteLength", {Rule::Uint}}, {"byteStride", {Rule::Uint}}, {"target", {Rule::Uint}}}},
        {"buffer", {{"name", {Rule::String}}, {"uri", {Rule::String}}, {"byteLength", {Rule::Uint}}}},
        {"material", {{"name", {Rule::String}}, {"pbrMetallicRoughness", {Rule::Object, "pbr"}},
                      {"normalTexture", {Rule::Object, "normalTextureInfo"}},
                      {"occlusionTexture", {Rule::Object, "occlusionTextureInfo"}},
                      {"emissiveTexture", {Rule::Object, "textureInfo"}}, {"emissiveFactor", {Rule::ArrayOf, "#number"}},
                      {"alphaMode", {Rule::String}}, {"alphaCutoff", {Rule::Number}}, {"doubleSided", {Rule::Bool}}}},
        {"pbr", {{"baseColorFactor", {Rule::ArrayOf, "#number"}}, {"baseColorTexture", {Rule::Object, "textureInfo"}},
                 {"metallicFactor", {Rule::Number}}, {"roughnessFactor", {Rule::Number}},
                 {"metallicRoughnessTexture", {Rule::Object, "textureInfo"}}}},
        {"textureInfo", {{"index", {Rule::Uint}}, {"texCoord", {Rule::Uint}}}},
        {"normalTextureInfo", {{"index", {Rule::Uint}}, {"texCoord", {Rule::Uint}}, {"scale", {Rule::Number}}}},
        {"occlusionTextureInfo", {{"index", {Rule::Uint}}, {"texCoord", {Rule::Uint}}, {"strength", {Rule::Number}}}},
        {"texture", {{"name", {Rule::String}}, {"sampler", {Rule::Uint}}, {"source", {Rule::Uint}}}},
        {"image", {{"name", {Rule::String}}, {"uri", {Rule::String}}, {"mimeType", {Rule::String}},
                   {"bufferView", {Rule::Uint}}}},
        {"sampler", {{"name", {Rule::String}}, {"magFilter", {Rule::Uint}}, {"minFilter", {Rule::Uint}},
                     {"wrapS", {Rule::Uint}}, {"wrapT", {Rule::Uint}}}},
    };
    return s;
}

std::string TypeName(const json &j) {
    if (j.is_number_unsigned() || (j.is_number_integer() && j.get<int64_t>() >= 0)) return "non-negative integer";
    if (j.is_number_integer()) return "negative integer";
    if (j.is_number()) return "number";
    return j.type_name();
}

class Checker {
  public:
    explicit Checker(std::string path) : path_(std::move(path)) {}

    void CheckObject(const json &j, const std::string &schema, const std::string &ptr) const {
        if (!j.is_object()) Fail(ptr, "an object", j);
        if (schema.empty()) return;  // contents not read by bendrt
        const Schema &s = Schemas().at(schema);
        for (const auto &[key, value] : j.items()) {
            std::string p = ptr + "/" + key;
            if (key == "extras") continue;
            if (key == "extensions") {
                if (!value.is_object()) Fail(p, "an object", value);
                for (const auto &[ext, body] : value.items())
                    if (!body.is_object()) Fail(p + "/" + ext, "an object", body);
                continue;
            }
            auto rule = s.find(key);
            if (rule != s.end()) CheckValue(value, rule->second, p);
        }
    }

    [[noreturn]] void Fail(const std::string &ptr, const std::string &expected, const json &got) const {
        throw UserError(path_ + ": invalid glTF: " + (ptr.empty() ? "/" : ptr) + ": expected " + expected + ", got " +
                        TypeName(got));
    }

  private:
    void CheckScalar(const json &v, const std::string &kind, const std::string &p) const {
        if (kind == "#string" && !v.is_string()) Fail(p, "a string", v);
        if (kind == "#number" && !v.is_number()) Fail(p, "a number", v);
        if (kind == "#uint" && !(v.is_number_unsigned() || (v.is_number_integer() && v.get<int64_t>() >= 0)))
            Fail(p, "a non-negative integer", v);
    }
    void CheckItem(const json &v, const char *item, const std::string &p) const {
        std::string it = item ? item : "";
        if (!it.empty() && it[0] == '#') CheckScalar(v, it, p);
        else CheckObject(v, it, p);
    }
    void CheckValue(const json &v, const Rule &r, const std::string &p) const {
        switch (r.kind) {
        case Rule::String: if (!v.is_string()) Fail(p, "a string", v); break;
        case Rule::Bool: if (!v.is_boolean()) Fail(p, "a boolean", v); break;
        case Rule::Number: if (!v.is_number()) Fail(p, "a number", v); break;
        case Rule::Uint: CheckScalar(v, "#uint", p); break;
        case Rule::Object: CheckObject(v, r.item ? r.item : "", p); break;
        case Rule::ArrayOf:
            if (!v.is_array()) Fail(p, "an array", v);
            for (size_t i = 0; i < v.size(); ++i) CheckItem(v[i], r.item, p + "/" + std::to_string(i));
            break;
        case Rule::MapOf:
            if (!v.is_object()) Fail(p, "an object", v);
            for (const auto &[k, x] : v.items()) CheckItem(x, r.item, p + "/" + k);
            break;
        case Rule::Any: break;
        }
    }
    std::string path_;
};

}  // namespace

void ValidateGltfSchema(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UserError(path + ": cannot open glTF file", OpenFailureCause(path));
    std::stringstream ss;
    ss << in.rdbuf();
    std::string data = ss.str();
    std::string text;
    if (data.size() >= 4 && data.compare(0, 4, "glTF") == 0) {
        auto u32 = [&](size_t off) {
            uint32_t v;
            std::memcpy(&v, data.data() + off, 4);
            return v;
        };
        if (data.size() < 20) throw UserError(path + ": invalid glTF: truncated GLB header");
        if (u32(4) != 2) throw UserError(path + ": invalid glTF: GLB version " + std::to_string(u32(4)) + " (2 expected)");
        if (u32(8) != data.size())
            throw UserError(path + ": invalid glTF: GLB header length " + std::to_string(u32(8)) + " but the file has " +
                            std::to_string(data.size()) + " bytes");
        uint32_t jsonLen = u32(12);
        if (u32(16) != 0x4E4F534A || size_t(jsonLen) + 20 > data.size())
            throw UserError(path + ": invalid glTF: GLB has no valid JSON chunk");
        text = data.substr(20, jsonLen);
    } else {
        text = std::move(data);
    }
    json doc = json::parse(text, nullptr, false);
    if (doc.is_discarded()) throw UserError(path + ": invalid glTF: not valid JSON");
    Checker checker(path);
    checker.CheckObject(doc, "root", "");
    if (!doc.contains("asset")) throw UserError(path + ": invalid glTF: required property \"asset\" is missing");
}

}  // namespace bendrt
