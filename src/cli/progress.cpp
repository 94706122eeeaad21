#include "cli/progress.hpp"

#include <cstdio>

namespace hillshadow::cli {

namespace {
constexpr double kDelaySeconds = 0.5;
constexpr int kTicks = 40;  // GDAL prints a dot every 2.5 % and the number every 10 %
}  // namespace

Progress::Progress(bool quiet) : quiet_(quiet), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { finish(); }

std::function<void(double)> Progress::callback() {
    return [this](double f) { update(f); };
}

void Progress::update(double fraction) {
    if (quiet_) return;
    if (!started_) {
        const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start_;
        if (elapsed.count() < kDelaySeconds || fraction >= 1.0) return;
        started_ = true;
    }
    const int tick = int(fraction * kTicks + 1e-9);
    for (int t = printed_ + 1; t <= tick && t <= kTicks; ++t) {
        if (t % 4 == 0) std::fprintf(stderr, "%d", t * 100 / kTicks);
        else std::fputs(".", stderr);
        printed_ = t;
    }
    if (printed_ == kTicks) {
        std::fputs(" - done.\n", stderr);
        printed_ = kTicks + 1;
    }
    std::fflush(stderr);
}

void Progress::finish() {
    if (started_ && printed_ <= kTicks) update(1.0);
}

}  // namespace hillshadow::cli
