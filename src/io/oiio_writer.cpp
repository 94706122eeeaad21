#include "io/oiio_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <set>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "hillshadow/error.hpp"

namespace hillshadow::io {
namespace {

using OIIO::TypeDesc;

std::string one_line(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    return text;
}

// EXR channels are named: a single band is luminance "Y" (as the DEM inputs are); several
// bands take their descriptions when those are usable names, else B1, B2, ...
std::vector<std::string> exr_channel_names(const OutputRaster& raster) {
    const int bands = raster.band_count();
    if (bands == 1) return {"Y"};
    std::vector<std::string> names = raster.band_descriptions;
    const std::set<std::string> distinct(names.begin(), names.end());
    const bool usable = int(names.size()) == bands && int(distinct.size()) == bands && !distinct.count("");
    if (!usable) {
        names.clear();
        for (int b = 1; b <= bands; ++b) names.push_back(std::string(1, 'B').append(std::to_string(b)));
    }
    return names;
}

OIIO::ImageSpec spec_for(const OutputRaster& raster, OutputFormat format, const WriteOptions& options) {
    const bool exr = format == OutputFormat::EXR;
    OIIO::ImageSpec spec(raster.width, raster.height, raster.band_count(), exr ? TypeDesc::FLOAT : TypeDesc::UINT8);
    if (exr) {
        spec.channelnames = exr_channel_names(raster);
        spec.alpha_channel = -1;  // no band is coverage, whatever its name
        spec.attribute("compression", "zip");
    }
    if (!options.software.empty()) spec.attribute("Software", options.software);
    if (!options.command_line.empty()) spec.attribute("ImageDescription", options.command_line);
    return spec;
}

// Pixel-interleaved copy of the bands, in the sample type OIIO is told about.
template <class Out, class In>
std::vector<Out> interleave(const std::vector<std::vector<In>>& bands, std::size_t pixels) {
    const std::size_t n = bands.size();
    std::vector<Out> out(pixels * n);
    for (std::size_t b = 0; b < n; ++b)
        for (std::size_t i = 0; i < pixels; ++i) out[i * n + b] = static_cast<Out>(bands[b][i]);
    return out;
}

// The file OpenImageIO writes into, through write(2) with every result checked. OpenImageIO
// 2.4's own file writer ignores a failed fwrite()/fclose() in places (a full disk then gives
// an empty or truncated file and a success); with this proxy the first failure is kept, and
// the file must end up exactly as long as the furthest byte written.
class CheckedFile final : public OIIO::Filesystem::IOProxy {
public:
    explicit CheckedFile(const std::string& path) : IOProxy(path, Write) {
        fd_ = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
        if (fd_ < 0) error_ = errno;
    }
    ~CheckedFile() override {
        if (fd_ >= 0) ::close(fd_);
    }
    const char* proxytype() const override { return "hillshadow_checked_file"; }
    bool seek(int64_t offset) override {
        if (offset < 0) return false;
        m_pos = offset;
        return true;
    }
    size_t read(void*, size_t) override { return 0; }
    size_t pread(void*, size_t, int64_t) override { return 0; }
    size_t write(const void* buf, size_t size) override {
        const size_t n = pwrite(buf, size, m_pos);
        m_pos += int64_t(n);
        return n;
    }
    size_t pwrite(const void* buf, size_t size, int64_t offset) override {
        std::lock_guard<std::mutex> lock(mutex_);
        if (fd_ < 0 || offset < 0) return 0;
        const char* p = static_cast<const char*>(buf);
        size_t done = 0;
        while (done < size) {
            const ssize_t n = ::pwrite(fd_, p + done, size - done, off_t(offset + int64_t(done)));
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                if (error_ == 0) error_ = n < 0 ? errno : ENOSPC;
                break;
            }
            done += size_t(n);
        }
        end_ = std::max(end_, offset + int64_t(done));
        return done;
    }
    size_t size() const override { return size_t(end_); }

    /// The errno of a failed open, else 0.
    int finish_error_if_unopened() const { return fd_ < 0 ? error_ : 0; }

    /// Syncs and closes the file. @return 0, or the errno of the first failure of any step
    /// (EIO when the file on disk is not as long as what was written).
    int finish() {
        std::lock_guard<std::mutex> lock(mutex_);
        if (fd_ < 0) return error_ ? error_ : EBADF;
        if (error_ == 0 && ::fsync(fd_) != 0 && errno != EINVAL) error_ = errno;
        struct stat st {};
        if (error_ == 0 && ::fstat(fd_, &st) != 0) error_ = errno;
        if (error_ == 0 && (st.st_size != end_ || end_ == 0)) error_ = EIO;
        if (::close(fd_) != 0 && error_ == 0 && errno != EINTR) error_ = errno;
        fd_ = -1;
        return error_;
    }

private:
    int fd_ = -1;
    int error_ = 0;
    int64_t end_ = 0;
    std::mutex mutex_;
};

}  // namespace

void write_with_oiio(const std::string& file_path, const std::string& target, const OutputRaster& raster,
                     OutputFormat format, const WriteOptions& options) {
    const char* format_name = format == OutputFormat::EXR ? "openexr" : "png";
    // Declared before the writer, so that it outlives it: a writer destroyed on an exception
    // still closes (and writes) through the proxy.
    CheckedFile file(file_path);
    if (const int err = file.finish_error_if_unopened())
        throw Error(target + ": cannot write: " + std::strerror(err));
    auto out = OIIO::ImageOutput::create(format_name);
    if (!out) throw Error(target + ": cannot write: no " + format_name + " writer (" + one_line(OIIO::geterror()) + ")");
    if (!out->supports("ioproxy"))
        throw Error(target + ": cannot write: this OpenImageIO cannot write " + format_name + " through a checked file");
    OIIO::ImageSpec spec = spec_for(raster, format, options);
    if (!out->set_ioproxy(&file) || !out->open(file_path, spec))
        throw Error(target + ": cannot write: " + one_line(out->geterror()));

    const std::size_t pixels = std::size_t(raster.width) * raster.height;
    bool ok = false;
    if (format == OutputFormat::EXR && raster.type == SampleType::Float32)
        ok = out->write_image(TypeDesc::FLOAT, interleave<float>(raster.bands_f32, pixels).data());
    else if (format == OutputFormat::EXR)
        // UInt8 classes become their float values (0..255), not OIIO's normalised 0..1.
        ok = out->write_image(TypeDesc::FLOAT, interleave<float>(raster.bands_u8, pixels).data());
    else
        ok = out->write_image(TypeDesc::UINT8, interleave<std::uint8_t>(raster.bands_u8, pixels).data());
    const bool closed = out->close();
    // The file's own error first: OpenImageIO's message for a short write is often vague.
    if (const int err = file.finish()) throw Error(target + ": cannot write: " + std::strerror(err));
    if (!ok || !closed) throw Error(target + ": cannot write: " + one_line(out->geterror()));
}

}  // namespace hillshadow::io
