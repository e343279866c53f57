#include "core/file_bytes.h"

#include <zlib.h>

#include <fstream>
#include <sstream>

#include "core/error.h"

namespace bendrt {

namespace {

std::string Inflate(const std::string &in, const std::string &path) {
    std::string out;
    z_stream z{};
    // 16 + MAX_WBITS: a gzip wrapper (header and CRC checked by zlib).
    if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) throw UserError(path + ": cannot initialise zlib");
    z.next_in = reinterpret_cast<Bytef *>(const_cast<char *>(in.data()));
    z.avail_in = uInt(in.size());
    char buf[1 << 16];
    int ret = Z_OK;
    while (true) {
        z.next_out = reinterpret_cast<Bytef *>(buf);
        z.avail_out = sizeof buf;
        ret = inflate(&z, Z_NO_FLUSH);
        out.append(buf, sizeof buf - z.avail_out);
        if (ret == Z_STREAM_END) {
            if (z.avail_in == 0) break;
            inflateReset(&z);  // another gzip member follows
            continue;
        }
        if (ret != Z_OK) break;
        if (z.avail_in == 0 && z.avail_out != 0) {
            ret = Z_BUF_ERROR;  // input ended inside the stream
            break;
        }
    }
    const std::string msg = z.msg ? z.msg : "";
    inflateEnd(&z);
    if (ret != Z_STREAM_END)
        throw UserError(path + ": corrupt or truncated gzip data" + (msg.empty() ? "" : " (" + msg + ")"));
    return out;
}

}  // namespace

std::string ReadFileBytes(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UserError(path + ": cannot open file", OpenFailureCause(path));
    std::stringstream ss;
    ss << in.rdbuf();
    std::string data = ss.str();
    if (data.size() >= 2 && uint8_t(data[0]) == 0x1f && uint8_t(data[1]) == 0x8b) return Inflate(data, path);
    return data;
}

}  // namespace bendrt
