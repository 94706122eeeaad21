// Atomic output files: write to a hidden temporary beside the target, verify it, rename it into
// place. OutputBatch (include/hillshadow/io.hpp) renames several of them together.
#pragma once

#include <memory>
#include <string>

#include "hillshadow/io.hpp"

namespace hillshadow::io {

/// A temporary file in the target's directory, named ".<stem>.tmp.XXXXXX<ext>" so that the
/// extension still tells the format (".tmp.XXXXXX<ext>" alone when that name would be longer
/// than the file system allows). Until it is renamed it is listed in a process-wide registry
/// that the signal handlers clean up; the destructor deletes it if it was not renamed.
class PendingOutput {
public:
    /// Creates the (empty) temporary file. @exception Error  it cannot be created.
    explicit PendingOutput(const std::string& target);
    ~PendingOutput();
    PendingOutput(const PendingOutput&) = delete;
    PendingOutput& operator=(const PendingOutput&) = delete;

    const std::string& temp_path() const { return temp_; }
    const std::string& target() const { return target_; }

    /// Verifies the written temporary: fsync() succeeds (the writers check their own writes).
    /// @exception Error  naming the target and the system's reason.
    void verify();

    /// verify(), then renames the temporary onto the target. @exception Error
    void commit();

    /// Renames the (verified) temporary onto the target; the directory is not synced.
    /// @return false with errno set when rename() fails (the temporary is then still pending).
    bool rename_into_place();

private:
    std::string target_;
    std::string temp_;
    int slot_ = -1;  // registry slot, -1 when not registered
    bool verified_ = false;
    bool committed_ = false;
};

/// Writes raster into a new PendingOutput for path and verifies it (write_raster without the
/// final rename). Every check that needs no file runs before the temporary exists.
/// @exception Error, UsageError
std::unique_ptr<PendingOutput> write_pending(const std::string& path, const OutputRaster& raster,
                                             const Georef& georef, const WriteOptions& options);

/// A hidden name in the directory of target, unused when it was chosen: ".<stem>.<tag>.XXXXXX<ext>",
/// or ".<tag>.XXXXXX<ext>" when the file name would exceed the directory's name limit.
std::string hidden_name_beside(const std::string& target, const std::string& tag);

/// Syncs a directory (after renames into it); errors are ignored.
void sync_directory_of(const std::string& path);

/// The signals whose default action ends the process and that a handler can catch: the ones
/// install_interrupt_cleanup() handles.
const int* cleanup_signals(int& count);

}  // namespace hillshadow::io
