#include "renderer/shapes/gltf_reader.h"

#include <tiny_gltf.h>

#include <functional>

#include "core/error.h"
#include "renderer/shapes/gltf_schema.h"

namespace bendrt {

namespace {

bool IgnoreImage(tinygltf::Image *, const int, std::string *, std::string *, int, int, const unsigned char *,
                 int, void *) {
    return true;  // images are not used: materials map to diffuse base colours
}

class GltfDecoder {
  public:
    GltfDecoder(const std::string &path, const tinygltf::Model &m) : path_(path), m_(m) {}

    [[noreturn]] void Fail(const std::string &msg) const { throw UserError(path_ + ": " + msg); }

    // Reads accessor `index` as `comps` doubles per element; checks every range first.
    std::vector<double> Read(int index, int comps, const std::string &what) const {
        if (index < 0 || size_t(index) >= m_.accessors.size())
            Fail(what + ": accessor index " + std::to_string(index) + " out of range");
        const auto &acc = m_.accessors[index];
        int n = tinygltf::GetNumComponentsInType(acc.type);
        if (n != comps) Fail(what + ": accessor " + std::to_string(index) + " has " + std::to_string(n) +
                             " components, expected " + std::to_string(comps));
        int csize = tinygltf::GetComponentSizeInBytes(acc.componentType);
        if (csize <= 0) Fail(what + ": accessor " + std::to_string(index) + " has an invalid component type");
        if (acc.sparse.isSparse) Fail(what + ": sparse accessors are not supported");
        std::vector<double> out(acc.count * size_t(comps), 0.0);
        if (acc.bufferView < 0) return out;  // all zeros, per the specification
        if (size_t(acc.bufferView) >= m_.bufferViews.size())
            Fail(what + ": bufferView index " + std::to_string(acc.bufferView) + " out of range");
        const auto &view = m_.bufferViews[acc.bufferView];
        if (view.buffer < 0 || size_t(view.buffer) >= m_.buffers.size())
            Fail(what + ": buffer index " + std::to_string(view.buffer) + " out of range");
        const auto &buf = m_.buffers[view.buffer].data;
        size_t elemSize = size_t(csize) * comps;
        size_t stride = view.byteStride ? view.byteStride : elemSize;
        if (acc.count > 0) {
            size_t last = view.byteOffset + acc.byteOffset + (acc.count - 1) * stride + elemSize;
            if (view.byteOffset + view.byteLength > buf.size() || last > view.byteOffset + view.byteLength ||
                last > buf.size())
                Fail(what + ": accessor " + std::to_string(index) + " reads past the end of its buffer (needs " +
                     std::to_string(last) + " bytes, buffer has " + std::to_string(buf.size()) + ")");
        }
        const unsigned char *base = buf.data() + view.byteOffset + acc.byteOffset;
        for (size_t i = 0; i < acc.count; ++i)
            for (int c = 0; c < comps; ++c) {
                const unsigned char *p = base + i * stride + size_t(c) * csize;
                double v = 0;
                switch (acc.componentType) {
                case TINYGLTF_COMPONENT_TYPE_BYTE: v = *reinterpret_cast<const int8_t *>(p); if (acc.normalized) v = std::max(v / 127.0, -1.0); break;
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: v = *p; if (acc.normalized) v /= 255.0; break;
                case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t s; std::memcpy(&s, p, 2); v = s; if (acc.normalized) v = std::max(v / 32767.0, -1.0); break; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t s; std::memcpy(&s, p, 2); v = s; if (acc.normalized) v /= 65535.0; break; }
                case TINYGLTF_COMPONENT_TYPE_INT: { int32_t s; std::memcpy(&s, p, 4); v = s; break; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t s; std::memcpy(&s, p, 4); v = s; break; }
                case TINYGLTF_COMPONENT_TYPE_FLOAT: { float s; std::memcpy(&s, p, 4); v = s; break; }
                case TINYGLTF_COMPONENT_TYPE_DOUBLE: { std::memcpy(&v, p, 8); break; }
                default: Fail(what + ": unsupported component type");
                }
                out[i * comps + c] = v;
            }
        return out;
    }

    Transform NodeTransform(const tinygltf::Node &node) const {
        if (node.matrix.size() == 16) {
            Matrix4 m;
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) m.m[r][c] = node.matrix[c * 4 + r];  // column-major
            try {
                return Transform(m);
            } catch (const std::exception &) {
                Fail("node \"" + node.name + "\" has a singular matrix");
            }
        }
        Transform t;
        if (node.translation.size() == 3)
            t = t * Translate(Vector3f(float(node.translation[0]), float(node.translation[1]), float(node.translation[2])));
        if (node.rotation.size() == 4) {
            double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
            double len = std::sqrt(x * x + y * y + z * z + w * w);
            if (!(len > 0)) Fail("node \"" + node.name + "\" has a zero rotation quaternion");
            x /= len; y /= len; z /= len; w /= len;
            Matrix4 r = Matrix4::Identity();
            r.m[0][0] = 1 - 2 * (y * y + z * z); r.m[0][1] = 2 * (x * y - z * w); r.m[0][2] = 2 * (x * z + y * w);
            r.m[1][0] = 2 * (x * y + z * w); r.m[1][1] = 1 - 2 * (x * x + z * z); r.m[1][2] = 2 * (y * z - x * w);
            r.m[2][0] = 2 * (x * z - y * w); r.m[2][1] = 2 * (y * z + x * w); r.m[2][2] = 1 - 2 * (x * x + y * y);
            t = t * Transform(r, r.Transposed());
        }
        if (node.scale.size() == 3) {
            if (node.scale[0] == 0 || node.scale[1] == 0 || node.scale[2] == 0)
                Fail("node \"" + node.name + "\" has a zero scale");
            t = t * Scale(float(node.scale[0]), float(node.scale[1]), float(node.scale[2]));
        }
        return t;
    }

    void AddMesh(int meshIndex, const Transform &xf, std::vector<GltfPrimitive> *out) const {
        if (meshIndex < 0 || size_t(meshIndex) >= m_.meshes.size())
            Fail("mesh index " + std::to_string(meshIndex) + " out of range");
        const auto &mesh = m_.meshes[meshIndex];
        for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
            const auto &prim = mesh.primitives[pi];
            std::string what = "mesh \"" + mesh.name + "\" primitive " + std::to_string(pi);
            if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
                Warning(path_ + ": " + what + ": mode " + std::to_string(prim.mode) + " is not triangles; skipped");
                continue;
            }
            auto pos = prim.attributes.find("POSITION");
            if (pos == prim.attributes.end()) Fail(what + " has no POSITION attribute");
            GltfPrimitive g;
            g.name = mesh.name;
            g.sceneFromNode = xf;
            auto P = Read(pos->second, 3, what + " POSITION");
            for (size_t i = 0; i < P.size(); i += 3) g.mesh.p.emplace_back(float(P[i]), float(P[i + 1]), float(P[i + 2]));
            if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
                auto N = Read(it->second, 3, what + " NORMAL");
                for (size_t i = 0; i < N.size(); i += 3) g.mesh.n.emplace_back(float(N[i]), float(N[i + 1]), float(N[i + 2]));
            }
            if (auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end()) {
                auto T = Read(it->second, 2, what + " TEXCOORD_0");
                for (size_t i = 0; i < T.size(); i += 2) g.mesh.uv.emplace_back(float(T[i]), float(1 - T[i + 1]));
            }
            if (auto it = prim.attributes.find("TANGENT"); it != prim.attributes.end()) {
                auto S = Read(it->second, 4, what + " TANGENT");
                for (size_t i = 0; i < S.size(); i += 4) g.mesh.s.emplace_back(float(S[i]), float(S[i + 1]), float(S[i + 2]));
            }
            if (prim.indices >= 0) {
                auto I = Read(prim.indices, 1, what + " indices");
                for (double v : I) g.mesh.indices.push_back(v > 2e9 ? -1 : int(v));
            } else {
                for (size_t i = 0; i < g.mesh.p.size(); ++i) g.mesh.indices.push_back(int(i));
            }
            if (prim.material >= 0) {
                if (size_t(prim.material) >= m_.materials.size())
                    Fail(what + ": material index " + std::to_string(prim.material) + " out of range");
                const auto &bc = m_.materials[prim.material].pbrMetallicRoughness.baseColorFactor;
                if (bc.size() >= 3) g.baseColor = RGB(float(bc[0]), float(bc[1]), float(bc[2]));
            }
            try {
                ValidateMeshData(g.mesh);
            } catch (const std::invalid_argument &e) {
                Fail(what + ": " + e.what());
            }
            out->push_back(std::move(g));
        }
    }

    std::vector<GltfPrimitive> Primitives() const {
        std::vector<GltfPrimitive> out;
        std::vector<int> roots;
        if (!m_.scenes.empty()) {
            int s = m_.defaultScene >= 0 ? m_.defaultScene : 0;
            if (size_t(s) >= m_.scenes.size()) Fail("default scene index out of range");
            roots = m_.scenes[s].nodes;
        } else {
            for (size_t i = 0; i < m_.nodes.size(); ++i) roots.push_back(int(i));
        }
        std::function<void(int, const Transform &, int)> visit = [&](int n, const Transform &parent, int depth) {
            if (n < 0 || size_t(n) >= m_.nodes.size()) Fail("node index " + std::to_string(n) + " out of range");
            if (depth > 256) Fail("node hierarchy is cyclic or deeper than 256");
            const auto &node = m_.nodes[n];
            Transform xf = parent * NodeTransform(node);
            if (node.mesh >= 0) AddMesh(node.mesh, xf, &out);
            for (int c : node.children) visit(c, xf, depth + 1);
        };
        for (int r : roots) visit(r, Transform(), 0);
        if (out.empty()) Fail("no triangle meshes found");
        return out;
    }

  private:
    std::string path_;
    const tinygltf::Model &m_;
};

}  // namespace

std::vector<GltfPrimitive> ReadGltf(const std::string &path) {
    ValidateGltfSchema(path);
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(IgnoreImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
    bool ok;
    try {
        ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                    : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    } catch (const std::exception &e) {
        throw UserError(path + ": invalid glTF: " + e.what());
    }
    if (!ok) {
        std::string msg = err.empty() ? warn : err;
        while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
        for (char &c : msg) if (c == '\n') c = ' ';
        throw UserError(path + ": invalid glTF: " + (msg.empty() ? "cannot load" : msg));
    }
    return GltfDecoder(path, model).Primitives();
}

}  // namespace bendrt
