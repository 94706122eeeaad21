// The fuzz targets' input file: the bytes libFuzzer hands over, written into an anonymous
// in-memory file (memfd) and read back by name (/proc/self/fd/N), as the readers open paths.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <sys/mman.h>
#include <unistd.h>

namespace hillshadow::fuzz {

class InputFile {
public:
    InputFile() {
        fd_ = ::memfd_create("hillshadow_fuzz_input", MFD_CLOEXEC);
        if (fd_ < 0) std::abort();
        path_ = "/proc/self/fd/" + std::to_string(fd_);
    }
    /// Replaces the file's contents; returns its path.
    const std::string& hold(const std::uint8_t* data, std::size_t size) {
        if (::ftruncate(fd_, 0) != 0) std::abort();
        std::size_t done = 0;
        while (done < size) {
            const ssize_t n = ::pwrite(fd_, data + done, size - done, off_t(done));
            if (n <= 0) std::abort();
            done += std::size_t(n);
        }
        return path_;
    }

private:
    int fd_ = -1;
    std::string path_;
};

}  // namespace hillshadow::fuzz
