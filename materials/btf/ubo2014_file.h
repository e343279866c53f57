// The University of Bonn BTF file formats (BTFDBB / UBO2014) as specified in
// shared/design/ubo2014-format.md: DFMF (!DFMF08FCR) read and written, FMF (!FMF12FCER,
// !FMF06FCR, !FMF06FC) read. Little-endian, unaligned; matrix scalars are half, float or double.
// Readers validate every count against the bytes that remain before allocating, reject
// trailing bytes and non-finite values, and report one line naming the file, field and offset.
#pragma once
#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "materials/btf/factor_matrix.h"

namespace bendrt {

struct BtfDirection {
    float theta = 0, phi = 0;  // radians: polar angle from +z, azimuth atan2(y, x)
};

struct BtfMeta {
    uint32_t version = 4;  // gates cosine_flag (> 1), xml (> 2), channel names (> 3)
    std::string measurementSetup, imageSensor, lightSource;  // at most 80 bytes each
    float ppmm = 0;
    float rgbScale[3] = {1, 1, 1};
    uint32_t cosineFlag = 0;
    std::string xml;
    std::vector<std::string> channelNames{"R", "G", "B"};
};

// One factorised matrix: U (rows x k, angular) and SxV (cols x k, spatial, singular values
// multiplied in), row-major, plus the singular values S (not needed to reconstruct).
struct BtfFactors {
    int scalarSize = 2;  // bytes per stored scalar: 2 (half), 4, 8
    uint32_t k = 0, rows = 0, cols = 0;
    std::vector<float> S, U, SxV;
    // Where S, U and SxV start in the file they were read from (set by ReadBtfFile, also for
    // HeadersOnly: DfmfBtf::Load maps the payloads in place).
    uint64_t offsetS = 0, offsetU = 0, offsetSxV = 0;
};

enum class BtfFormat { DFMF, FMF };

struct BtfFile {
    BtfFormat format = BtfFormat::DFMF;
    std::string signature = "!DFMF08FCR";
    BtfMeta meta;
    std::vector<BtfDirection> views, lights;
    uint32_t width = 0, height = 0;
    std::vector<std::array<float, 9>> rotations;  // present when the signature ends in 'R'
    // DFMF
    int32_t colorModel = 11;  // 0 (RGB) or 11 (ln(Y+eps), U/(Y+eps), V/(Y+eps)) supported
    float colorMean[3] = {0, 0, 0};
    float colorTransform[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    std::vector<BtfFactors> channels;  // one per decorrelated channel
    // FMF: one factorisation with rows = nC * nL * nV (channel fastest)
    uint8_t headerVersion = 0;
    uint32_t dynamicRangeReduction = 0;  // nonzero: stored values are ln(x + 1e-5)
    uint32_t heightMapWidth = 0, heightMapHeight = 0;
    std::vector<float> heightMap;
    BtfFactors fmf;
};

// Throws UserError "file: byte offset N: field: message". The file is memory-mapped and half
// scalars are converted in parallel (F16C where the CPU has it). HeadersOnly reads everything but
// the matrices' values (factors keep scalarSize, k, rows and cols; S, U and SxV stay empty), with
// every size still checked against the file: `bendrt btf info` touches a few pages.
enum class BtfRead { Full, HeadersOnly };
BtfFile ReadBtfFile(const std::string &path, BtfRead mode = BtfRead::Full);
// Writes a DFMF file (btflib's writer layout; `signature` must be !DFMF08FCR), through a
// temporary file. Throws UserError for inconsistent data.
void WriteDfmfFile(const std::string &path, const BtfFile &btf);
// The bytes WriteDfmfFile would write.
std::vector<uint8_t> EncodeDfmf(const BtfFile &btf);
// The same with the factor values given apart from the headers (btf's U and SxV vectors are not
// read; S is): a loaded BTF streams its mapped halves straight to the file.
struct DfmfChannelValues {
    FactorMatrix U, SxV;
};
void EncodeDfmf(const BtfFile &header, const std::vector<DfmfChannelValues> &values, std::ostream &out);
void WriteDfmfFile(const std::string &path, const BtfFile &header, const std::vector<DfmfChannelValues> &values);

// IEEE 754 binary16 conversions (through Eigen::half).
float HalfToFloat(uint16_t bits);
uint16_t FloatToHalf(float v);

}  // namespace bendrt
