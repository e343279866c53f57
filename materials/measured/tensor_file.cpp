#include "materials/measured/tensor_file.h"

#include <cstring>
#include <sstream>

#include "core/error.h"
#include "core/mapped_file.h"

namespace bendrt {

namespace {
size_t TypeSize(TensorFile::Type t) {
    switch (t) {
    case TensorFile::Type::UInt8: case TensorFile::Type::Int8: return 1;
    case TensorFile::Type::UInt16: case TensorFile::Type::Int16: case TensorFile::Type::Float16: return 2;
    case TensorFile::Type::UInt32: case TensorFile::Type::Int32: case TensorFile::Type::Float32: return 4;
    case TensorFile::Type::UInt64: case TensorFile::Type::Int64: case TensorFile::Type::Float64: return 8;
    default: return 0;
    }
}

// Reads little-endian integers from the header, failing with the byte offset when it runs out.
class HeaderReader {
  public:
    HeaderReader(const std::string &path, std::string_view bytes) : path_(path), bytes_(bytes) {}
    template <typename T> T Read(const char *what) {
        if (pos_ + sizeof(T) > bytes_.size())
            throw UserError(path_ + ": truncated header at byte " + std::to_string(pos_) + " (reading " + what + ")");
        T v;
        std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }
    std::string ReadString(size_t n, const char *what) {
        if (pos_ + n > bytes_.size())
            throw UserError(path_ + ": truncated header at byte " + std::to_string(pos_) + " (reading " + what + ")");
        std::string s(bytes_.data() + pos_, n);
        pos_ += n;
        return s;
    }

  private:
    const std::string &path_;
    std::string_view bytes_;
    size_t pos_ = 0;
};
}  // namespace

const char *TensorTypeName(TensorFile::Type t) {
    static const char *names[] = {"invalid", "uint8", "int8", "uint16", "int16", "uint32", "int32",
                                  "uint64", "int64", "float16", "float32", "float64"};
    return unsigned(t) < std::size(names) ? names[unsigned(t)] : "invalid";
}

uint64_t TensorFile::Field::Count() const {
    uint64_t n = 1;
    for (uint64_t s : shape) n *= s;
    return n;
}

TensorFile::~TensorFile() = default;

TensorFile::TensorFile(const std::string &path) : path_(path), file_(std::make_unique<MappedFile>(path)) {
    std::string_view bytes = file_->Bytes();
    HeaderReader r(path_, bytes);
    if (bytes.size() < 12 || std::memcmp(bytes.data(), "tensor_file", 12) != 0)
        throw UserError(path_ + ": not a tensor file (the RGL .bsdf format starts with \"tensor_file\")");
    r.ReadString(12, "magic");
    uint8_t major = r.Read<uint8_t>("version"), minor = r.Read<uint8_t>("version");
    if (major != 1 || minor != 0)
        throw UserError(path_ + ": tensor file version " + std::to_string(major) + "." + std::to_string(minor) +
                        " unknown (1.0 expected)");
    uint32_t count = r.Read<uint32_t>("field count");
    for (uint32_t f = 0; f < count; ++f) {
        uint16_t nameLength = r.Read<uint16_t>("field name length");
        std::string name = r.ReadString(nameLength, "field name");
        uint16_t ndim = r.Read<uint16_t>("dimension count");
        uint8_t type = r.Read<uint8_t>("element type");
        uint64_t offset = r.Read<uint64_t>("data offset");
        Field field;
        field.type = Type(type);
        size_t elementSize = TypeSize(field.type);
        if (elementSize == 0) Fail(name, "unknown element type " + std::to_string(type));
        // Sizes are checked against the file with divisions, so no product can overflow.
        uint64_t available = offset <= bytes.size() ? (bytes.size() - offset) / elementSize : 0;
        uint64_t elements = 1;
        for (uint16_t d = 0; d < ndim; ++d) {
            uint64_t s = r.Read<uint64_t>("shape");
            field.shape.push_back(s);
            if (s != 0 && elements > available / s) elements = available + 1;
            else elements *= s;
        }
        if (offset > bytes.size() || elements > available)
            Fail(name, "data (offset " + std::to_string(offset) + ") runs past the end of the file (" +
                           std::to_string(bytes.size()) + " bytes)");
        field.data = reinterpret_cast<const uint8_t *>(bytes.data()) + offset;
        if (!fields_.emplace(name, std::move(field)).second) Fail(name, "appears twice");
    }
}

const TensorFile::Field &TensorFile::Get(const std::string &name) const {
    auto it = fields_.find(name);
    if (it == fields_.end()) Fail(name, "missing (the file has " + Summary() + ")");
    return it->second;
}

std::vector<float> TensorFile::Floats(const std::string &name, size_t ndim) const {
    const Field &f = Get(name);
    if (f.type != Type::Float32) Fail(name, std::string("is ") + TensorTypeName(f.type) + ", float32 expected");
    if (f.shape.size() != ndim)
        Fail(name, "has " + std::to_string(f.shape.size()) + " dimensions, " + std::to_string(ndim) + " expected");
    std::vector<float> v(f.Count());
    if (!v.empty()) std::memcpy(v.data(), f.data, v.size() * sizeof(float));  // (an empty vector's data() is null)
    return v;
}

std::string TensorFile::Summary() const {
    std::ostringstream s;
    bool first = true;
    for (const auto &[name, f] : fields_) {
        s << (first ? "" : ", ") << name << ": " << TensorTypeName(f.type) << "[";
        for (size_t i = 0; i < f.shape.size(); ++i) s << (i ? ", " : "") << f.shape[i];
        s << "]";
        first = false;
    }
    return first ? "no fields" : s.str();
}

void TensorFile::Fail(const std::string &name, const std::string &message) const {
    throw UserError(path_ + ": field \"" + name + "\" " + message);
}

}  // namespace bendrt
