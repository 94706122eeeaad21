// Atomic output files: write to a hidden temporary beside the target, rename into place.
#pragma once

#include <string>

namespace hillshadow::io {

/// A temporary file in the target's directory, named ".<stem>.tmp.XXXXXX<ext>" so that the
/// extension still tells OpenImageIO the format. Until commit() it is listed in a process-wide
/// registry that the interrupt handlers clean up; the destructor deletes it if not committed.
class PendingOutput {
public:
    /// Creates the (empty) temporary file. @exception Error  it cannot be created.
    explicit PendingOutput(const std::string& target);
    ~PendingOutput();
    PendingOutput(const PendingOutput&) = delete;
    PendingOutput& operator=(const PendingOutput&) = delete;

    const std::string& temp_path() const { return temp_; }

    /// Flushes the temporary to disk and renames it onto the target. @exception Error
    void commit();

private:
    std::string target_;
    std::string temp_;
    int slot_ = -1;  // registry slot, -1 when not registered
    bool committed_ = false;
};

}  // namespace hillshadow::io
