#include "renderer/shapes/ply_reader.h"

#include "core/file_bytes.h"

#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace bendrt {

namespace {

enum class Format { Ascii, BinaryLE, BinaryBE };

struct Property {
    std::string name;
    std::string type;       // scalar type, or the item type of a list
    std::string countType;  // non-empty for lists
};

struct Element {
    std::string name;
    size_t count = 0;
    std::vector<Property> props;
};

int TypeSize(const std::string &t) {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
    if (t == "double" || t == "float64") return 8;
    return 0;
}

class Reader {
  public:
    Reader(const std::string &path, std::string data, size_t pos, Format f)
        : path_(path), data_(std::move(data)), pos_(pos), format_(f) {}

    double Read(const std::string &type) {
        if (format_ == Format::Ascii) return ReadAscii();
        int size = TypeSize(type);
        if (pos_ + size > data_.size()) Fail("unexpected end of file");
        unsigned char b[8];
        std::memcpy(b, data_.data() + pos_, size);
        pos_ += size;
        bool swap = (format_ == Format::BinaryBE) == (std::endian::native == std::endian::little);
        if (swap) std::reverse(b, b + size);
        if (type == "char" || type == "int8") return double(int8_t(b[0]));
        if (type == "uchar" || type == "uint8") return double(b[0]);
        if (type == "short" || type == "int16") { int16_t v; std::memcpy(&v, b, 2); return v; }
        if (type == "ushort" || type == "uint16") { uint16_t v; std::memcpy(&v, b, 2); return v; }
        if (type == "int" || type == "int32") { int32_t v; std::memcpy(&v, b, 4); return v; }
        if (type == "uint" || type == "uint32") { uint32_t v; std::memcpy(&v, b, 4); return v; }
        if (type == "float" || type == "float32") { float v; std::memcpy(&v, b, 4); return v; }
        double v;
        std::memcpy(&v, b, 8);
        return v;
    }
    // A count or an index: converting an out-of-range double to int is undefined, so the range is
    // checked first (a fuzzed index of 1e300 must be an error, not UB).
    int ReadInt(const std::string &type, const std::string &what, double lo, double hi) {
        double v = Read(type);
        if (!(v >= lo && v <= hi)) Fail(what + " " + std::to_string(v) + " is out of range");
        return int(v);
    }
    [[noreturn]] void Fail(const std::string &msg) const {
        throw UserError(path_ + ": byte offset " + std::to_string(pos_) + ": " + msg);
    }

  private:
    double ReadAscii() {
        while (pos_ < data_.size() && std::isspace((unsigned char)data_[pos_])) ++pos_;
        if (pos_ >= data_.size()) Fail("unexpected end of file");
        const char *start = data_.c_str() + pos_;
        char *end;
        double v = std::strtod(start, &end);
        if (end == start) Fail("expected a number");
        pos_ += size_t(end - start);
        return v;
    }
    std::string path_;
    std::string data_;
    size_t pos_;
    Format format_;
};

struct PlyHeader {
    std::vector<Element> elements;
    Format format = Format::Ascii;
    size_t bodyStart = 0;  // the byte after "end_header\n"
};

// The header: text lines up to "end_header"; errors name the header line.
PlyHeader ParsePlyHeader(const std::string &path, const std::string &data) {
    PlyHeader h;
    bool haveFormat = false;
    size_t pos = 0;
    int lineNo = 0;
    auto headerError = [&](const std::string &msg) {
        throw UserError(path + ":" + std::to_string(lineNo) + ": " + msg);
    };
    while (true) {
        size_t eol = data.find('\n', pos);
        if (eol == std::string::npos) {
            ++lineNo;
            headerError("PLY header has no \"end_header\"");
        }
        std::string line = data.substr(pos, eol - pos);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        pos = eol + 1;
        ++lineNo;
        std::istringstream ls(line);
        std::string word;
        ls >> word;
        if (lineNo == 1) {
            if (word != "ply") headerError("not a PLY file (missing \"ply\" magic)");
            continue;
        }
        if (word.empty() || word == "comment" || word == "obj_info") continue;
        if (word == "end_header") break;
        if (word == "format") {
            std::string f, version;
            ls >> f >> version;
            if (f == "ascii") h.format = Format::Ascii;
            else if (f == "binary_little_endian") h.format = Format::BinaryLE;
            else if (f == "binary_big_endian") h.format = Format::BinaryBE;
            else headerError("unknown PLY format \"" + f + "\"");
            haveFormat = true;
        } else if (word == "element") {
            Element e;
            long long count = -1;
            ls >> e.name >> count;
            if (!ls || count < 0) headerError("malformed element line");
            e.count = size_t(count);
            h.elements.push_back(e);
        } else if (word == "property") {
            if (h.elements.empty()) headerError("property before any element");
            Property p;
            std::string t;
            ls >> t;
            if (t == "list") {
                ls >> p.countType >> p.type >> p.name;
                if (!TypeSize(p.countType) || !TypeSize(p.type)) headerError("unknown list property type");
            } else {
                p.type = t;
                ls >> p.name;
                if (!TypeSize(p.type)) headerError("unknown property type \"" + t + "\"");
            }
            if (!ls) headerError("malformed property line");
            h.elements.back().props.push_back(p);
        } else {
            headerError("unexpected header keyword \"" + word + "\"");
        }
    }
    if (!haveFormat) headerError("PLY header has no format line");
    h.bodyStart = pos;
    return h;
}

// Bounds the counts by the bytes available, so a corrupt count cannot allocate gigabytes:
// each entry needs at least its scalar sizes (binary) or two characters per value (ASCII).
void CheckElementCounts(const std::string &path, const PlyHeader &h, size_t fileSize) {
    size_t remaining = fileSize - h.bodyStart;
    for (const auto &e : h.elements) {
        size_t minBytes = 0;
        for (const auto &p : e.props)
            minBytes += h.format == Format::Ascii ? 2 : size_t(TypeSize(p.countType.empty() ? p.type : p.countType));
        if (minBytes > 0 && e.count > remaining / minBytes)
            throw UserError(path + ": element \"" + e.name + "\" claims " + std::to_string(e.count) +
                            " entries, more than the file can hold");
        remaining -= std::min(remaining, e.count * minBytes);
    }
}

// Reads a list property's entries and drops them.
void SkipList(Reader &r, const Property &p) {
    int c = r.ReadInt(p.countType, "list length", 0, 1e6);
    for (int j = 0; j < c; ++j) r.Read(p.type);
}

// Positions, and normals and uvs where the element has all their components.
void ReadVertices(const std::string &path, Reader &r, const Element &e, MeshData *mesh) {
    int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1, iu = -1, iv = -1;
    for (int i = 0; i < int(e.props.size()); ++i) {
        const std::string &n = e.props[i].name;
        if (n == "x") ix = i; else if (n == "y") iy = i; else if (n == "z") iz = i;
        else if (n == "nx") inx = i; else if (n == "ny") iny = i; else if (n == "nz") inz = i;
        else if (n == "u" || n == "s" || n == "texture_u" || n == "texture_s") iu = i;
        else if (n == "v" || n == "t" || n == "texture_v" || n == "texture_t") iv = i;
    }
    if (ix < 0 || iy < 0 || iz < 0) throw UserError(path + ": vertex element lacks x, y or z");
    bool hasN = inx >= 0 && iny >= 0 && inz >= 0, hasUV = iu >= 0 && iv >= 0;
    std::vector<double> vals(e.props.size());
    for (size_t k = 0; k < e.count; ++k) {
        for (size_t i = 0; i < e.props.size(); ++i) {
            if (!e.props[i].countType.empty()) SkipList(r, e.props[i]);
            else vals[i] = r.Read(e.props[i].type);
        }
        mesh->p.emplace_back(float(vals[ix]), float(vals[iy]), float(vals[iz]));
        if (hasN) mesh->n.emplace_back(float(vals[inx]), float(vals[iny]), float(vals[inz]));
        if (hasUV) mesh->uv.emplace_back(float(vals[iu]), float(vals[iv]));
    }
}

// Faces as triangle fans of their vertex_indices (vertex_index) lists; other properties skipped.
void ReadFaces(Reader &r, const Element &e, MeshData *mesh) {
    for (size_t k = 0; k < e.count; ++k) {
        for (const auto &p : e.props) {
            bool isIndices = p.name == "vertex_indices" || p.name == "vertex_index";
            if (p.countType.empty()) {
                r.Read(p.type);
                continue;
            }
            int c = r.ReadInt(p.countType, "face " + std::to_string(k) + ": vertex count", 0, 1e6);
            std::vector<int> idx(c);
            for (int j = 0; j < c; ++j) idx[j] = r.ReadInt(p.type, "face " + std::to_string(k) + ": index", -2147483648.0, 2147483647.0);
            if (!isIndices) continue;
            if (c < 3) r.Fail("face " + std::to_string(k) + " has fewer than 3 vertices");
            for (int j = 1; j + 1 < c; ++j) {
                mesh->indices.push_back(idx[0]);
                mesh->indices.push_back(idx[j]);
                mesh->indices.push_back(idx[j + 1]);
            }
        }
    }
}

}  // namespace

MeshData ReadPlyMesh(const std::string &path) {
    std::string data = ReadFileBytes(path);  // .ply.gz inflated, as pbrt-v4 does
    if (data.compare(0, 4, "ply\n") != 0 && data.compare(0, 5, "ply\r\n") != 0)
        throw UserError(path + ":1: not a PLY file (missing \"ply\" magic)");
    const PlyHeader h = ParsePlyHeader(path, data);
    CheckElementCounts(path, h, data.size());
    MeshData mesh;
    Reader r(path, std::move(data), h.bodyStart, h.format);
    for (const auto &e : h.elements) {
        if (e.name == "vertex") {
            ReadVertices(path, r, e, &mesh);
        } else if (e.name == "face") {
            ReadFaces(r, e, &mesh);
        } else {
            for (size_t k = 0; k < e.count; ++k)
                for (const auto &p : e.props) {
                    if (p.countType.empty()) r.Read(p.type);
                    else SkipList(r, p);
                }
        }
    }
    try {
        ValidateMeshData(mesh);
    } catch (const std::invalid_argument &e) {
        throw UserError(path + ": " + e.what());
    }
    return mesh;
}

}  // namespace bendrt
