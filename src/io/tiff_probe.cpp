// A GeoTIFF tile's size and model tags, read directly (io/tiff_probe.hpp). Only what the TIFF
// 6.0 and BigTIFF layouts fix is read: the header, the first IFD's entries and the values of
// eight tags; any other shape gives nullopt, never a guess.
#include "io/tiff_probe.hpp"

#include <cstring>
#include <fcntl.h>
#include <unistd.h>
#include <vector>

namespace hillshadow::io {

namespace {

constexpr std::uint16_t kImageWidth = 256, kImageLength = 257, kPixelScale = 33550, kTiepoint = 33922,
                        kTransformation = 34264, kGeoKeys = 34735, kGeoDoubles = 34736, kGeoAscii = 34737;
constexpr std::uint64_t kMaxValues = 1 << 20;  // far above any real tag of these

/// A file read through one descriptor: its first kHead bytes once, anything beyond with
/// pread (the tags GDAL writes follow the first IFD at the file's start).
class Reader {
public:
    explicit Reader(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {
        if (fd_ >= 0) {
            const ssize_t n = ::pread(fd_, head_, sizeof head_, 0);
            head_size_ = n > 0 ? std::size_t(n) : 0;
        }
    }
    ~Reader() {
        if (fd_ >= 0) ::close(fd_);
    }
    Reader(const Reader&) = delete;
    Reader& operator=(const Reader&) = delete;
    bool ok() const { return fd_ >= 0; }
    /// count bytes at offset, or false.
    bool bytes(std::uint64_t offset, std::size_t count, void* out) const {
        if (offset + count <= head_size_) {
            std::memcpy(out, head_ + offset, count);
            return true;
        }
        return ::pread(fd_, out, count, off_t(offset)) == ssize_t(count);
    }
    std::uint64_t unsigned_of(const unsigned char* p, int size) const {
        std::uint64_t v = 0;
        for (int i = 0; i < size; ++i) v |= std::uint64_t(p[little_ ? i : size - 1 - i]) << (8 * i);
        return v;
    }
    double double_of(const unsigned char* p) const {
        const std::uint64_t bits = unsigned_of(p, 8);
        double d;
        std::memcpy(&d, &bits, 8);
        return d;
    }
    bool little_ = true;

private:
    int fd_;
    unsigned char head_[4096];
    std::size_t head_size_ = 0;
};

struct Entry {
    std::uint16_t tag = 0, type = 0;
    std::uint64_t count = 0;
    unsigned char value[8] = {};  // the inline value or the offset
};

int type_size(std::uint16_t type) {
    switch (type) {
        case 1: case 2: case 6: case 7: return 1;  // BYTE ASCII SBYTE UNDEFINED
        case 3: case 8: return 2;                  // SHORT SSHORT
        case 4: case 9: case 11: case 13: return 4;  // LONG SLONG FLOAT IFD
        case 12: case 16: case 17: case 18: return 8;  // DOUBLE LONG8 SLONG8 IFD8
        default: return 0;  // RATIONAL and unknown types: not read here
    }
}

/// An entry's values as raw bytes, inline or at their offset.
bool values(Reader& r, const Entry& e, bool big, std::vector<unsigned char>& out) {
    const int size = type_size(e.type);
    if (size == 0 || e.count > kMaxValues) return false;
    const std::size_t n = std::size_t(e.count) * std::size_t(size);
    out.resize(n);
    if (n <= (big ? 8u : 4u)) {
        std::memcpy(out.data(), e.value, n);
        return true;
    }
    return r.bytes(r.unsigned_of(e.value, big ? 8 : 4), n, out.data());
}

bool read_unsigned(Reader& r, const Entry& e, bool big, std::uint64_t& out) {
    std::vector<unsigned char> v;
    if (e.count != 1 || !values(r, e, big, v) || (e.type != 3 && e.type != 4 && e.type != 16)) return false;
    out = r.unsigned_of(v.data(), type_size(e.type));
    return true;
}

bool read_doubles(Reader& r, const Entry& e, bool big, std::vector<double>& out) {
    std::vector<unsigned char> v;
    if (e.type != 12 || !values(r, e, big, v)) return false;
    out.clear();
    for (std::uint64_t i = 0; i < e.count; ++i) out.push_back(r.double_of(v.data() + 8 * i));
    return true;
}

bool read_shorts(Reader& r, const Entry& e, bool big, std::vector<std::uint16_t>& out) {
    std::vector<unsigned char> v;
    if (e.type != 3 || !values(r, e, big, v)) return false;
    out.clear();
    for (std::uint64_t i = 0; i < e.count; ++i) out.push_back(std::uint16_t(r.unsigned_of(v.data() + 2 * i, 2)));
    return true;
}

bool read_ascii(Reader& r, const Entry& e, bool big, std::string& out) {
    std::vector<unsigned char> v;
    if (e.type != 2 || !values(r, e, big, v)) return false;
    // As libtiff hands it over: the text up to its first NUL.
    out.assign(reinterpret_cast<const char*>(v.data()), v.size());
    out.resize(std::strlen(out.c_str()));
    return true;
}

}  // namespace

std::optional<TiffProbe> probe_tiff(const std::string& path) {
    Reader r(path);
    unsigned char head[16];
    if (!r.ok() || !r.bytes(0, 8, head)) return std::nullopt;
    if (head[0] == 'I' && head[1] == 'I') r.little_ = true;
    else if (head[0] == 'M' && head[1] == 'M') r.little_ = false;
    else return std::nullopt;
    const std::uint64_t magic = r.unsigned_of(head + 2, 2);
    const bool big = magic == 43;
    if (!big && magic != 42) return std::nullopt;
    std::uint64_t ifd = 0;
    if (big) {
        if (!r.bytes(0, 16, head) || r.unsigned_of(head + 4, 2) != 8) return std::nullopt;
        ifd = r.unsigned_of(head + 8, 8);
    } else {
        ifd = r.unsigned_of(head + 4, 4);
    }
    unsigned char count_bytes[8];
    if (!r.bytes(ifd, big ? 8 : 2, count_bytes)) return std::nullopt;
    const std::uint64_t entries = r.unsigned_of(count_bytes, big ? 8 : 2);
    const std::size_t entry_size = big ? 20 : 12;
    if (entries == 0 || entries > 4096) return std::nullopt;
    std::vector<unsigned char> table(std::size_t(entries) * entry_size);
    if (!r.bytes(ifd + (big ? 8 : 2), table.size(), table.data())) return std::nullopt;
    TiffProbe p;
    bool width = false, height = false;
    for (std::uint64_t k = 0; k < entries; ++k) {
        const unsigned char* b = table.data() + k * entry_size;
        Entry e;
        e.tag = std::uint16_t(r.unsigned_of(b, 2));
        e.type = std::uint16_t(r.unsigned_of(b + 2, 2));
        e.count = r.unsigned_of(b + 4, big ? 8 : 4);
        std::memcpy(e.value, b + (big ? 12 : 8), big ? 8 : 4);
        bool good = true;
        switch (e.tag) {
            case kImageWidth: good = width = read_unsigned(r, e, big, p.width); break;
            case kImageLength: good = height = read_unsigned(r, e, big, p.height); break;
            case kPixelScale: good = read_doubles(r, e, big, p.tags.pixel_scale); break;
            case kTiepoint: good = read_doubles(r, e, big, p.tags.tiepoints); break;
            case kTransformation: good = read_doubles(r, e, big, p.tags.transformation); break;
            case kGeoKeys: good = read_shorts(r, e, big, p.tags.key_directory); break;
            case kGeoDoubles: good = read_doubles(r, e, big, p.tags.double_params); break;
            case kGeoAscii: good = read_ascii(r, e, big, p.tags.ascii_params); break;
            default: break;
        }
        if (!good) return std::nullopt;
    }
    if (!width || !height || p.width == 0 || p.height == 0) return std::nullopt;
    return p;
}

}  // namespace hillshadow::io
