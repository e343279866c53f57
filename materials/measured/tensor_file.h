// TensorFile: the "tensor_file" container of Mitsuba and the RGL material database (Dupuy &
// Jakob 2018), in which pbrt-v4's `measured` material reads its .bsdf files: a 12-byte magic
// "tensor_file\0", version 1.0, a field count, then per field its name, dimension count, element
// type, byte offset and shape; the payloads follow. Little-endian throughout.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace bendrt {

class MappedFile;

class TensorFile {
  public:
    enum class Type : uint8_t { Invalid, UInt8, Int8, UInt16, Int16, UInt32, Int32, UInt64, Int64, Float16, Float32, Float64 };
    struct Field {
        Type type = Type::Invalid;
        std::vector<uint64_t> shape;
        const uint8_t *data = nullptr;  // into the mapped file
        uint64_t Count() const;
    };

    // Validates the header and every field's type, shape and byte range against the file size
    // before anything is read. Throws UserError "path: message" (naming the field) otherwise.
    explicit TensorFile(const std::string &path);
    ~TensorFile();

    const std::string &Path() const { return path_; }
    bool Has(const std::string &name) const { return fields_.count(name) != 0; }
    // Throws UserError naming the file and the field when it is missing.
    const Field &Get(const std::string &name) const;
    // The field as float32 values, its type and dimension count checked (UserError otherwise).
    std::vector<float> Floats(const std::string &name, size_t ndim) const;
    // One-line summary of every field ("name: float32[2, 32, 32]"), for error messages.
    std::string Summary() const;
    // Throws UserError "path: field \"name\": message".
    [[noreturn]] void Fail(const std::string &name, const std::string &message) const;

  private:
    std::string path_;
    std::unique_ptr<MappedFile> file_;
    std::map<std::string, Field> fields_;
};

const char *TensorTypeName(TensorFile::Type t);

}  // namespace bendrt
