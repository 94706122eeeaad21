// hillshadow — horizons and sky view: the continuous form of the masks.
//
// The definition. For a direction (a light's azimuth; its altitude is not used), the horizon of
// a query point P (a pixel centre at its height plus above_ground, or a point of points.hpp) is
// the elevation angle, in degrees above P's own horizontal, of the highest terrain among the
// very samples that shadow.hpp's ray cast from P in that direction visits (on the real Earth,
// earth.hpp's: the frame's lowered heights): the angle of the highest slope (h' - P.w) / k over
// the samples (k > 0 the steps from P, h' the interpolated terrain, nodata never counts). So
//     mask at altitude a says shadow  <=>  horizon > a,   for every pixel and every a in (0, 90],
// pixel by pixel, as the masks define shadow (an altitude <= 0 is all shadow; the horizon there
// says nothing). The rounding of that comparison, stated once:
//  * Flat (one light for the grid): exact for every altitude a that is a float32 number: the
//    angle written is the smallest float32 a > 0 at which the mask's own test (h' > P.w + s k,
//    s canonical_rise of a, core/ray.hpp) finds no sample blocking, searched from the exact
//    slope over the samples that can decide it (core/horizon.hpp). An altitude that is not a
//    float32 number (10.3 read as a double) agrees except within half a float32 step of it.
//  * Real Earth: each pixel's horizon is measured above its own horizontal, which in its
//    frame is tilted by the drop's gradient (core::horizon_clearance); the mask's light has the
//    local altitude earth_local_altitudes gives there. The two agree wherever they differ by
//    more than kEarthHorizonRounding (the float32 rounding of the angle and of the tilt's sum).
// Values: degrees in [-90, 90]; negative where every sample lies below P's horizontal;
// kHorizonOpenSky where the ray meets no valid sample before it leaves the terrain read (the
// edge of the DEM facing that way, or nodata all the way): every positive altitude is lit
// there; kHorizonBuried for a point whose own terrain sample (k = 0, off pixel centres only)
// is above it: every altitude is in shadow. NaN for nodata pixels.
//
// Engines: Sweep (default) skips runs of lines that cannot reach the horizon, by a pyramid of
// block maxima; Brute visits every sample up to the early exit above the highest cell. They
// give the same result bit for bit (core/horizon.hpp derives why). Vulkan walks the sweep's
// samples on a Vulkan device (one invocation per pixel) and gives the same bits again: the
// device orders samples by products, never by its own division (Vulkan does not bound a
// double division's rounding below single precision's), and every ray it cannot order with
// certainty is cast again on the CPU (vulkan/horizon_device.hpp); points (horizon_at_points)
// always take the CPU's sweep. Without a usable device or a Vulkan build, Vulkan is an Error.
//
// Sky view (from the horizons of n directions phi_i, equally spaced from true north):
//  * svf = 1 - (1/n) sum sin(max(H_i, 0)), the sky-view factor of Zaksek et al. 2011 (RVT);
//  * openness = (1/n) sum (90 - H_i) degrees, positive openness (Yokoyama et al. 2002): the
//    mean zenith angle of the horizon, unclamped;
//  * skyfactor: the view factor of the sky from the tilted surface itself (Dozier and Frew
//    1990), the cosine-weighted form diffuse irradiation uses:
//        V = (1/2 pi) integral over phi of g(Z(phi)) dphi,
//        g(Z) = cos S sin^2 Z + sin S cos(phi - A) (Z - sin Z cos Z),
//    Z the zenith angle of what bounds the sky the surface sees (slope S, aspect A): the
//    terrain's horizon 90 - H or the surface's own 90 + atan(tan S cos(phi - A)), the lower.
//    The surface's own bound alone gives (1 + cos S) / 2 in closed form, so what is computed is
//        V = (1 + cos S) / 2 - (1/n) sum max(0, g(Z_own,i) - g(Z_terrain,i)),
//    the sky the terrain hides above the surface's own horizon, direction by direction (g
//    rises with Z wherever the sky is in front of the surface): exact for any plane, the
//    directions' sampling error confined to the terrain that rises above the surface.
//  * horizon_band: what the surface sees of Perez's horizon band (diffuse.hpp), sin S times the
//    open part of the band, B = sum w_i o_i / sum w_i, w_i = max(0, along_i) the surface's
//    view of the band in direction i (the band's own height neglected) and o_i =
//    clamp(1 - H_i / kHorizonBandDeg, 0, 1) the part of the band above the terrain's horizon
//    (the band's radiance taken as even over its height); B = 1 where no w_i > 0. An open
//    plane (every H_i facing the surface <= 0) gives sin S exactly.
// Conventions: angles in degrees; windows in the grid's pixel coordinates (tiles.hpp); heights
// in the DEM's vertical units. Errors: hillshadow::Error for a grid that does not match its
// size, a target outside it, a negative or non-finite above_ground.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "hillshadow/earth.hpp"
#include "hillshadow/light.hpp"
#include "hillshadow/points_types.hpp"
#include "hillshadow/raster.hpp"

namespace hillshadow {

inline constexpr float kHorizonOpenSky = -90.0f;
inline constexpr float kHorizonBuried = 90.0f;
/// Degrees: what the real Earth's comparison of horizon and local altitude may round away.
inline constexpr double kEarthHorizonRounding = 1e-5;
/// Degrees: the height of Perez's horizon band (Perez et al. 1987, the band 0 to 6.5 degrees).
inline constexpr double kHorizonBandDeg = 6.5;

enum class HorizonEngine { Sweep, Brute, Vulkan };

/// Memory that a run of horizon calls over one height grid may share (sky_view's directions
/// do): a frame's lowered terrain, kept while the next frame lowers the same region from the
/// same anchor, and the buffers of the canonical copy and the pyramid, whose pages a new
/// direction then reuses instead of touching fresh ones. Results never depend on it. One call
/// at a time; the grid must stay as it is while the workspace is in use.
struct HorizonWorkspace;
std::shared_ptr<HorizonWorkspace> make_horizon_workspace();

struct HorizonOptions {
    HorizonEngine engine = HorizonEngine::Sweep;
    int device = -1;            ///< Vulkan: a VulkanDeviceInfo::index, or -1 for the best device
    int threads = 0;            ///< as ShadowOptions
    double above_ground = 0.0;  ///< as ShadowOptions (grid queries)
    std::function<void(double)> progress;  ///< optional, a fraction in [0, 1], calling thread
    std::shared_ptr<HorizonWorkspace> workspace;  ///< optional: buffers shared between calls
};

/// The horizon (degrees, row-major target.width * target.height, into out) of the pixels of
/// `target` in the direction of `direction` (its grid azimuth, pixel sizes, -z and -s), the
/// rest of the grid read as terrain: one flat frame.
void horizon_angles(const std::vector<float>& heights, int width, int height, const LightParams& direction,
                    const PixelWindow& target, const HorizonOptions& options, std::vector<float>& out);

/// The real Earth's frames of `target` for the direction of true azimuth `true_azimuth_deg`
/// at each frame's anchor (earth_frames with that local direction), every region reaching to
/// max_distance_m beyond the block (0: the whole grid).
std::vector<EarthFrame> earth_horizon_frames(const Georef& georef, const PixelWindow& target, double true_azimuth_deg,
                                             const EarthModel& model, const LightParams& base, double max_distance_m = 0);

/// horizon_angles on the real Earth: each block in its frame (earth_shadow_mask's grid and
/// target conventions), each pixel's angle above its own horizontal.
void earth_horizon_angles(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                          const PixelWindow& target, const std::vector<EarthFrame>& frames,
                          const HorizonOptions& options, std::vector<float>& out);

/// The altitude (degrees, may be <= 0) of each frame's light above each pixel's own
/// horizontal, target in the input grid: what the real-Earth mask of those frames compares.
std::vector<double> earth_local_altitudes(const std::vector<EarthFrame>& frames, const PixelWindow& target);

/// Horizons at points (points.hpp's conventions and placement), one direction: per point the
/// angle, NaN unless its status is Ok. A point at a pixel centre gets the raster's value.
std::vector<float> horizon_at_points(const std::vector<float>& heights, int width, int height,
                                     const std::vector<GroundPoint>& points, const LightParams& direction,
                                     const HorizonOptions& options);
/// The same on the real Earth, each point in the frame of its nearest pixel's block (frames of
/// the whole grid, earth_horizon_frames); grid_x0/y0 as earth_horizon_angles.
std::vector<float> earth_horizon_at_points(const std::vector<float>& heights, int width, int height, int grid_x0,
                                           int grid_y0, const std::vector<GroundPoint>& points,
                                           const std::vector<EarthFrame>& frames, const HorizonOptions& options);

/// Which of SkyView's products a sky view accumulates: each keeps a double per pixel (the
/// horizon band two), updated in every direction, and skyfactor and the band share the up
/// components (one more).
struct SkySums {
    bool svf = true, openness = true, skyfactor = true, band = true;
};

/// The sky view of n equally spaced directions, accumulated one direction at a time.
class SkyView {
public:
    /// pixels: how many; directions: n (>= 1); sums: the products it will be asked for.
    SkyView(std::size_t pixels, int directions, SkySums sums = {});
    /// Adds one direction: the pixels' horizons (NaN: nodata) and, per pixel, the unit surface
    /// normal's component along the direction's horizontal unit vector and its up component
    /// (NaN: no normal, skyfactor nodata there; the same in every direction: the first
    /// direction's is kept).
    void add(const std::vector<float>& horizon, const std::vector<double>& along, const std::vector<double>& up);
    /// The products; @exception Error  for one that its SkySums left out.
    std::vector<float> svf() const;
    std::vector<float> openness() const;  ///< degrees
    std::vector<float> skyfactor() const;
    std::vector<float> horizon_band() const;  ///< sin S times the open part of the band

private:
    int n_;
    int added_ = 0;
    std::vector<double> sin_sum_, zenith_sum_, hidden_sum_, up_, band_weight_, band_open_;
};

/// What a sky view is asked for: n directions at true azimuths 360 i / n.
struct SkyViewRequest {
    int directions = 16;
    /// Ground pixel sizes, -z and -s of the grid (its azimuth and altitude are not used): the
    /// horizons' and the normals' (the real Earth takes each block's own sizes).
    LightParams ground;
    /// The real Earth: the input's georeferencing (frames per direction, earth_horizon_frames);
    /// null for one flat frame, whose grid azimuths are the true ones minus convergence_deg.
    const Georef* georef = nullptr;
    EarthModel model;
    double max_distance_m = 0;
    double convergence_deg = 0;
    SkySums sums;  ///< the products the caller will read
};

/// The sky view of the pixels of `target` (grid coordinates; the grid's pixel (0, 0) is the
/// input's (grid_x0, grid_y0), as earth_horizon_angles), the rest of the grid read as terrain.
SkyView sky_view(const std::vector<float>& heights, int width, int height, int grid_x0, int grid_y0,
                 const PixelWindow& target, const SkyViewRequest& request, const HorizonOptions& options);

/// The sky view of points (points.hpp's conventions and placement), each from its own height
/// with the surface normal of its nearest pixel (its block's on the real Earth, as
/// run_point_series's beam); request.georef: the whole input grid's frames. A point at a pixel
/// centre gets the raster's values. NaN unless the point is Ok.
SkyView sky_view_at_points(const std::vector<float>& heights, int width, int height,
                           const std::vector<GroundPoint>& points, const SkyViewRequest& request,
                           const HorizonOptions& options);

/// What the terrain hides of the sky seen by a surface (normal component `along` the
/// direction, `up`) in one direction whose horizon is horizon_deg: max(0, g(Z_own) - g(Z)).
double sky_hidden(double horizon_deg, double along, double up);

}  // namespace hillshadow
