// Progress on stderr in GDAL's style ("0...10...20...30...40...50...60...70...80...90...100 - done."),
// shown only for runs that last longer than half a second and never with -q.
#pragma once

#include <chrono>
#include <functional>

namespace hillshadow::cli {

class Progress {
public:
    explicit Progress(bool quiet);
    ~Progress();
    /// A callback for the library (fraction in [0, 1]).
    std::function<void(double)> callback();
    void finish();

private:
    void update(double fraction);
    bool quiet_;
    bool started_ = false;
    int printed_ = -1;  ///< last tick printed, in 2.5 % steps (40 ticks)
    std::chrono::steady_clock::time_point start_;
};

}  // namespace hillshadow::cli
