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

// A property's scalar type, resolved from its header name once: the body reads one value per
// type, and comparing type names per value was most of a PLY mesh's load time.
enum class PlyType : uint8_t { None, Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

PlyType ParseType(const std::string &t) {
    if (t == "char" || t == "int8") return PlyType::Int8;
    if (t == "uchar" || t == "uint8") return PlyType::UInt8;
    if (t == "short" || t == "int16") return PlyType::Int16;
    if (t == "ushort" || t == "uint16") return PlyType::UInt16;
    if (t == "int" || t == "int32") return PlyType::Int32;
    if (t == "uint" || t == "uint32") return PlyType::UInt32;
    if (t == "float" || t == "float32") return PlyType::Float32;
    if (t == "double" || t == "float64") return PlyType::Float64;
    return PlyType::None;
}

int TypeSize(PlyType t) {
    switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
    case PlyType::None: break;
    }
    return 0;
}

struct Property {
    std::string name;
    PlyType type = PlyType::None;       // scalar type, or the item type of a list
    PlyType countType = PlyType::None;  // set for lists
    bool IsList() const { return countType != PlyType::None; }
};

struct Element {
    std::string name;
    size_t count = 0;
    std::vector<Property> props;
};

class Reader {
  public:
    Reader(const std::string &path, std::string data, size_t pos, Format f)
        : path_(path), data_(std::move(data)), pos_(pos), format_(f) {}

    double Read(PlyType type) {
        if (format_ == Format::Ascii) return ReadAscii();
        const int size = TypeSize(type);
        if (pos_ + size > data_.size()) Fail("unexpected end of file");
        unsigned char b[8];
        std::memcpy(b, data_.data() + pos_, size);
        pos_ += size;
        if (swap_) std::reverse(b, b + size);
        switch (type) {
        case PlyType::Int8: return double(int8_t(b[0]));
        case PlyType::UInt8: return double(b[0]);
        case PlyType::Int16: return Load<int16_t>(b);
        case PlyType::UInt16: return Load<uint16_t>(b);
        case PlyType::Int32: return Load<int32_t>(b);
        case PlyType::UInt32: return Load<uint32_t>(b);
        case PlyType::Float32: return Load<float>(b);
        case PlyType::Float64: return Load<double>(b);
        case PlyType::None: break;
        }
        Fail("property of no type");
    }
    // A count or an index: converting an out-of-range double to int is undefined, so the range is
    // checked first (a fuzzed index of 1e300 must be an error, not UB). `what()` names it in the
    // error, made only then.
    template <typename What> int ReadInt(PlyType type, double lo, double hi, What &&what) {
        double v = Read(type);
        if (!(v >= lo && v <= hi)) Fail(what() + " " + std::to_string(v) + " is out of range");
        return int(v);
    }
    [[noreturn]] void Fail(const std::string &msg) const {
        throw UserError(path_ + ": byte offset " + std::to_string(pos_) + ": " + msg);
    }

  private:
    template <typename T> static double Load(const unsigned char *b) {
        T v;
        std::memcpy(&v, b, sizeof(T));
        return double(v);
    }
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
    bool swap_ = (format_ == Format::BinaryBE) == (std::endian::native == std::endian::little);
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
                std::string countType, itemType;
                ls >> countType >> itemType >> p.name;
                p.countType = ParseType(countType);
                p.type = ParseType(itemType);
                if (!TypeSize(p.countType) || !TypeSize(p.type)) headerError("unknown list property type");
            } else {
                p.type = ParseType(t);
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
            minBytes += h.format == Format::Ascii ? 2 : size_t(TypeSize(p.IsList() ? p.countType : p.type));
        if (minBytes > 0 && e.count > remaining / minBytes)
            throw UserError(path + ": element \"" + e.name + "\" claims " + std::to_string(e.count) +
                            " entries, more than the file can hold");
        remaining -= std::min(remaining, e.count * minBytes);
    }
}

// Reads a list property's entries and drops them.
void SkipList(Reader &r, const Property &p) {
    int c = r.ReadInt(p.countType, 0, 1e6, [] { return std::string("list length"); });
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
            if (e.props[i].IsList()) SkipList(r, e.props[i]);
            else vals[i] = r.Read(e.props[i].type);
        }
        mesh->p.emplace_back(float(vals[ix]), float(vals[iy]), float(vals[iz]));
        if (hasN) mesh->n.emplace_back(float(vals[inx]), float(vals[iny]), float(vals[inz]));
        if (hasUV) mesh->uv.emplace_back(float(vals[iu]), float(vals[iv]));
    }
}

// Faces as triangle fans of their vertex_indices (vertex_index) lists; other properties skipped.
void ReadFaces(Reader &r, const Element &e, MeshData *mesh) {
    std::vector<bool> isIndices;
    for (const auto &p : e.props) isIndices.push_back(p.name == "vertex_indices" || p.name == "vertex_index");
    std::vector<int> idx;
    for (size_t k = 0; k < e.count; ++k) {
        for (size_t i = 0; i < e.props.size(); ++i) {
            const Property &p = e.props[i];
            if (!p.IsList()) {
                r.Read(p.type);
                continue;
            }
            int c = r.ReadInt(p.countType, 0, 1e6, [k] { return "face " + std::to_string(k) + ": vertex count"; });
            idx.resize(size_t(c));
            for (int j = 0; j < c; ++j)
                idx[size_t(j)] = r.ReadInt(p.type, -2147483648.0, 2147483647.0,
                                           [k] { return "face " + std::to_string(k) + ": index"; });
            if (!isIndices[i]) continue;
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
                    if (!p.IsList()) r.Read(p.type);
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
