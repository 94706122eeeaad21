// hillshadow — sun and shadow over a day: per-pixel hours of direct sun and terrain
// sunrise/sunset from a series of shadow masks.
//
// Conventions:
//  * Times are UTC seconds since 1970 (fractional); clock times are hours after local midnight.
//  * Quadrature of the sun hours: the samples are t0 = from, t0 + step, ... <= to, and sample i
//    stands for the part of [t_i - step/2, t_i + step/2] inside [from, to] (the midpoint rule;
//    the last sample also stands for whatever is left of the window after it, so the weights
//    add up to to - from; the first sample stands for half a step). A
//    pixel gets a sample's weight when that sample's mask says sunlit (not cast-shadowed and
//    the sun above the horizon).
//  * firstlight / lastlight: the clock time of the first / last sunlit sample; NaN where the
//    pixel is never lit. Every product is NaN where the DEM is nodata.
//  * Errors: hillshadow::UsageError for an empty or inverted window or a step <= 0.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "hillshadow/light.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow {

struct SeriesSample {
    double unix_seconds = 0;       ///< the instant (UTC)
    double weight_hours = 0;       ///< the interval it stands for
    double local_clock_hours = 0;  ///< local clock time, hours after local midnight
    CanonicalLight light;          ///< the sun at that instant, in the DEM's pixel space
};

/// Sample instants from .. to (inclusive when it falls on the grid) and their weights.
struct SampleTime {
    double unix_seconds;
    double weight_hours;
};
std::vector<SampleTime> sample_times(double from_unix, double to_unix, double step_seconds);

struct SeriesProducts {
    bool sunhours = true;
    bool firstlight = true;
    bool lastlight = true;
};

struct SeriesResult {
    std::vector<float> sunhours, firstlight, lastlight;  ///< empty when not requested
};

/// Computes the masks of every sample (ShadowEngine: one DEM, many lights) for the pixels of
/// target (the whole grid, or a window of it with the rest as context: ShadowEngine's target
/// window), hands each to on_mask (may be empty) as soon as it is computed, and accumulates
/// the products, target-sized. progress(done, total) is called after each sample.
SeriesResult run_series(const std::vector<float>& heights, int width, int height, const PixelWindow& target,
                        const std::vector<SeriesSample>& samples, const SeriesProducts& products,
                        const ShadowOptions& options,
                        const std::function<void(int, const std::vector<std::uint8_t>&)>& on_mask,
                        const std::function<void(int, int)>& progress);

}  // namespace hillshadow
