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
//  * beam: direct-beam energy on the terrain surface, Wh/m^2: the sum over the sunlit samples
//    of dni_wm2 * max(0, cos theta) * weight_hours, theta the angle between the sample's sun
//    (grid_azimuth_deg, altitude_deg) and the surface normal (irradiance.hpp, surface_normals).
//    On the real Earth (samples with frames) the sun is each pixel's frame's, the normals use the
//    ground pixel sizes at its block's centre, and the DNI is SeriesProducts::dni_at at the
//    pixel's own height (linear between whole metres).
//  * diffuse, reflected, global (diffuse.hpp's models and formulas): the sky diffuse and the
//    ground-reflected energy on the terrain surface, Wh/m^2, summed over the samples with the
//    sample's weight, and global = beam + diffuse + reflected. Each pixel's sky view V, horizon
//    band and albedo are SeriesProducts::sky's; the circumsolar part counts only where the
//    sample's mask says lit (the beam's exact shadow). The sky's irradiances are
//    SeriesProducts::sky_at's for the sample's sun (on the real Earth, each frame's sun); the
//    beam keeps dni_wm2 (and dni_at's heights).
//    incidence: the DNI-weighted mean of max(0, cos theta) over the sunlit samples,
//    beam / sum(dni_wm2 * weight_hours); NaN where never lit (or the DNI is 0 throughout).
//  * Errors: hillshadow::UsageError for an empty or inverted window or a step <= 0.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "hillshadow/diffuse.hpp"
#include "hillshadow/earth.hpp"
#include "hillshadow/light.hpp"
#include "hillshadow/shadow.hpp"

namespace hillshadow {

struct SeriesSample {
    double unix_seconds = 0;       ///< the instant (UTC)
    double weight_hours = 0;       ///< the interval it stands for
    double local_clock_hours = 0;  ///< local clock time, hours after local midnight
    CanonicalLight light;          ///< the sun at that instant, in the DEM's pixel space
    double grid_azimuth_deg = 0;   ///< the sun's direction (beam, incidence)
    double altitude_deg = 0;
    double dni_wm2 = 0;            ///< direct normal irradiance at that instant (beam, incidence)
    /// The real Earth (earth.hpp): the frames of the target at that instant, whose masks
    /// replace `light`'s; the grid's pixel (0, 0) is (grid_x0, grid_y0) of their input grid.
    std::vector<EarthFrame> frames = {};
    int grid_x0 = 0, grid_y0 = 0;
};

/// Sample instants from .. to (inclusive when it falls on the grid) and their weights.
struct SampleTime {
    double unix_seconds;
    double weight_hours;
};
std::vector<SampleTime> sample_times(double from_unix, double to_unix, double step_seconds);

/// What the sky's light needs of each target pixel (row-major, target-sized): its sky view V
/// (SkyView::skyfactor), its view of the horizon band (SkyView::horizon_band) and its albedo
/// (one value: the same for every pixel). NaN where unknown (the products are then NaN).
struct SkySurface {
    std::vector<float> sky_view, horizon_band, albedo;
};

struct SeriesProducts {
    bool sunhours = true;
    bool firstlight = true;
    bool lastlight = true;
    bool beam = false;
    bool incidence = false;
    bool diffuse = false, reflected = false, global = false;
    DiffuseModel diffuse_model = DiffuseModel::Perez;
    /// The sky's irradiances at a sample's instant for a sun at altitude_deg seen from height_m
    /// metres (required for diffuse, reflected and global), and the solar constant of the
    /// extraterrestrial irradiance of Hay-Davies and Perez. A flat frame asks once per sample
    /// with height_m NaN (the caller's reference height); on the real Earth, where
    /// sky_varies_with_height, at every whole metre between the target's lowest and highest
    /// heights (each pixel linear between them, as dni_at's beam), else once per frame.
    std::function<SkyIrradiance(const SeriesSample&, double altitude_deg, double height_m)> sky_at;
    bool sky_varies_with_height = false;
    double solar_constant_wm2 = 1367.0;
    const SkySurface* sky = nullptr;  ///< required for diffuse, reflected and global
    bool any_sky() const { return diffuse || reflected || global; }
    LightParams ground;  ///< pixel sizes, -z, -s of the surface normals (beam, incidence)
    /// The real Earth (samples with frames): the DNI (W/m^2) at a sample's instant for a sun at
    /// altitude_deg seen from height_m metres above sea level, and the metres per height unit.
    /// Each pixel then gets its frame's sun and the DNI at its own height (earth_beam.hpp).
    std::function<double(const SeriesSample&, double altitude_deg, double height_m)> dni_at;
    double metres_per_height_unit = 1.0;
};

struct SeriesResult {
    std::vector<float> sunhours, firstlight, lastlight;  ///< empty when not requested
    std::vector<float> beam, incidence;                  ///< empty when not requested
    std::vector<float> diffuse, reflected, global;       ///< empty when not requested
    /// Running sums behind beam and incidence (Wh/m^2, double): beam_sum and normal_sum (the
    /// DNI energy of the sunlit samples), for summing several days; empty unless requested.
    std::vector<double> beam_sum, normal_sum;
    /// The same behind the sky's products (empty unless one is requested; global is their sum
    /// with beam_sum). While samples are added, diffuse_sum holds only the circumsolar part.
    std::vector<double> diffuse_sum, reflected_sum;
};

/// Computes the masks of every sample (ShadowEngine: one DEM, many lights) for the pixels of
/// target (the whole grid, or a window of it with the rest as context: ShadowEngine's target
/// window), hands each to on_mask (may be empty) as soon as it is computed, and accumulates
/// the products, target-sized. progress(done, total) is called after each sample.
/// incidence from the sums (a run's, or several days' added up): beam_sum / normal_sum, NaN
/// where normal_sum is 0 (nodata stays NaN).
std::vector<float> incidence_of(const std::vector<double>& beam_sum, const std::vector<double>& normal_sum);
/// global from the sums: beam_sum + diffuse_sum + reflected_sum as floats.
std::vector<float> global_of(const std::vector<double>& beam_sum, const std::vector<double>& diffuse_sum,
                             const std::vector<double>& reflected_sum);

SeriesResult run_series(const std::vector<float>& heights, int width, int height, const PixelWindow& target,
                        const std::vector<SeriesSample>& samples, const SeriesProducts& products,
                        const ShadowOptions& options,
                        const std::function<void(int, const std::vector<std::uint8_t>&)>& on_mask,
                        const std::function<void(int, int)>& progress);

}  // namespace hillshadow
