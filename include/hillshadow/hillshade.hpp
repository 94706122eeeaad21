// hillshadow — gdaldem-compatible shaded relief, optionally darkened by cast shadows.
//
// Conventions:
//  * Grids are row-major, row 0 on top (raster.hpp); heights are float, nodata as NaN.
//  * Angles in degrees, as `gdaldem hillshade` takes them: azimuth clockwise from grid north
//    (the raster's "up"), altitude above the horizon. Any real values are accepted, exactly as
//    gdaldem accepts them (they only enter through sin/cos).
//  * ewres / nsres are the geotransform's gt[1] and gt[5] with their signs (nsres < 0 for a
//    north-up raster), as gdaldem reads them. z_factor is gdaldem's -z, scale its -s (vertical
//    units per horizontal unit; 111120 for metres over degrees).
//  * Output, both functions: gdaldem's layout and nodata rules. Without compute_edges the
//    outer ring of pixels is nodata, and so is every pixel whose 3x3 window touches a NaN;
//    with compute_edges the window is completed as gdaldem completes it (an edge row or column
//    is extrapolated as 2*a - b; at the corners the missing column is the edge column itself;
//    NaN neighbours are replaced by the centre height). A NaN centre is always nodata.
//  * Byte values (hillshade_byte): 0 = nodata, 1..255 otherwise, bit-identical to gdaldem
//    3.6.2 on the same CPU (the reciprocal square root is the same SSE approximation).
//  * Float values (hillshade_float), NaN = nodata. gdaldem computes a float g per pixel and
//    stores floor(g + 0.5) (float arithmetic, clamped to 0..255). The value returned is
//        x = (g - 1) / 254  in [0, 1]   for Plain, Combined and Multidirectional (g = 1 + 254 x),
//        x = g / 255        in [0, 1]   for Igor (gdaldem writes 255 * shadowness there),
//    so byte = floor(1 + 254 x + 0.5) (Igor: floor(255 x + 0.5)) up to the last float bit.
//  * Errors: hillshadow::UsageError for a bad parameter (pixel size zero or not finite, scale
//    zero or not finite, strength outside [0, 1]); hillshadow::Error for inconsistent buffers.
//
// gdaldem's formulas (3.6.2), with x, y the height gradient scaled as described below:
//   Horn:              x = ((h0 + 2 h3 + h6) - (h2 + 2 h5 + h8)) / ewres,
//                      y = ((h6 + 2 h7 + h8) - (h0 + 2 h1 + h2)) / nsres,   zs = z / (8 s)
//   ZevenbergenThorne: x = (h3 - h5) / ewres,  y = (h7 - h1) / nsres,        zs = z / (2 s)
//     (window 0 1 2 / 3 4 5 / 6 7 8, row 0 on top)
//   cos_i(az) = (sin(alt) - (y cos(az) - x sin(az)) zs cos(alt)) / sqrt(1 + zs^2 (x^2 + y^2))
//   Plain:            g = 1 + 254 max(cos_i, 0)          (cos_i <= 0 gives exactly 1)
//   Combined:         c = 1 - acos(cos_i) * atan(zs |grad|) / (pi/2)^2,  g = c <= 0 ? 1 : 1 + 254 c
//   Multidirectional: the four azimuths 225, 270, 315, 360, each n_k = 127 max(num_k, 0) with
//                     num_k the numerator of cos_i(az_k),
//                     weights w225 = (x^2+y^2)/2 - x y, w270 = x^2, w315 = (x^2+y^2)/2 + x y,
//                     w360 = y^2 (sin^2 of aspect minus azimuth, summing to 2 (x^2+y^2)),
//                     g = 1 + (sum w_k n_k / (x^2 + y^2)) / sqrt(1 + zs^2 (x^2 + y^2));
//                     flat ground: g = 1 + 254 sin(alt)
//   Igor:             slope_s = atan(zs |grad|) / 90deg,
//                     aspect_s = 1 - |aspect - (270deg - az)| / 180deg (aspect: the math angle
//                     of the downhill direction; the difference taken modulo 360deg into
//                     [0, 180deg]; aspect_s = 1 facing away from the light),
//                     g = 255 (1 - slope_s * aspect_s)
//
// Cast shadows (what hillshadow adds; strength t in [0, 1]; with t = 0 or no masks the output
// is gdaldem's, bit for bit):
//   Plain:            cos_i -> (1 - t) cos_i, then gdaldem's clamp. t = 1 gives g = 1, the value
//                     gdaldem gives for cos_i <= 0.
//   Multidirectional: each light k with its own mask: n_k -> (1 - t) n_k (after the clamp), then
//                     gdaldem's weights. On flat ground the four lights weigh equally.
//   Combined:         cos_i -> (1 - t) cos_i where cos_i > 0 (a cast shadow never brightens a
//                     self-shadowed slope). t = 1 gives the value of grazing light, acos = 90deg:
//                     c = 1 - atan(zs |grad|) / (pi/2) — the slope darkening alone.
//   Igor:             Igor's illumination term is L = 1 - aspect_s (1 facing the light, 0
//                     facing away); L -> (1 - t) L, i.e. g = 255 (1 - slope_s (1 - (1 - t) L)).
//                     t = 1 shades every slope as if it faced away from the light. Igor never
//                     darkens flat ground, so cast shadows on flats stay invisible in this mode.
//
// Where the output can differ from gdaldem's (no shadows):
//  * A NaN that is not the file's declared nodata: gdaldem computes with it (NaN results become
//    0, and formulas that skip the centre give a NaN centre a value); here every NaN is nodata.
//  * Int16/UInt16 DEMs with -compute_edges: when an extrapolated edge height 2a - b equals the
//    declared nodata value exactly, gdaldem bumps it by 1; here the value is used as it is.
//  * Later GDAL versions fold -s into the resolution rather than into z (other rounding).
#pragma once

#include <cstdint>
#include <vector>

namespace hillshadow {

enum class ShadingAlgorithm { Horn, ZevenbergenThorne };
enum class ShadingMode { Plain, Combined, Multidirectional, Igor };

struct HillshadeParams {
    ShadingAlgorithm alg = ShadingAlgorithm::Horn;
    ShadingMode mode = ShadingMode::Plain;
    double azimuth_deg = 315.0;  ///< gdaldem -az; Multidirectional ignores it (gdaldem refuses both)
    double altitude_deg = 45.0;  ///< gdaldem -alt; Igor's shading ignores it (gdaldem refuses both)
    double z_factor = 1.0;       ///< gdaldem -z
    double ewres = 1.0;          ///< geotransform gt[1], signed
    double nsres = -1.0;         ///< geotransform gt[5], signed (negative for north-up); gdaldem
                                 ///< itself takes +1 for a raster without a geotransform
    double scale = 1.0;          ///< gdaldem -s
    bool compute_edges = false;  ///< gdaldem -compute_edges
};

/// One light direction of a shading mode.
struct ShadingLight {
    double azimuth_deg;
    double altitude_deg;
    /// The light's share of the result where it does not depend on the pixel: 1 for the single
    /// light of Plain/Combined/Igor; 0.25 for each Multidirectional light (their per-pixel
    /// weights are sin^2(aspect - azimuth) / 2, which sum to 1 and are equal on flat ground).
    double weight_hint;
};

/// The lights the mode uses, in the order the shadow masks must be given: one for Plain,
/// Combined and Igor (azimuth and altitude as given; for Igor the altitude matters only to
/// the cast shadows); azimuths 225, 270, 315, 360 (altitude as given) for Multidirectional.
std::vector<ShadingLight> shading_lights(const HillshadeParams& params);

/// gdaldem's Byte output: 0 = nodata, 1..255.
/// @param shadows  empty, or one mask per shading_lights() entry (width*height, original
///                 layout); a pixel equal to kMaskShadow (shadow.hpp) is cast-shadowed from
///                 that light, any other value is not.
/// @param shadow_strength  t in [0, 1], see the header comment.
/// @exception UsageError, Error  see the header comment.
std::vector<std::uint8_t> hillshade_byte(const std::vector<float>& heights, int width, int height,
                                         const HillshadeParams& params,
                                         const std::vector<const std::uint8_t*>& shadows = {},
                                         double shadow_strength = 1.0);

/// The shading before gdaldem's Byte quantisation, in [0, 1] (mapping in the header comment),
/// NaN = nodata. Same parameters and errors as hillshade_byte.
std::vector<float> hillshade_float(const std::vector<float>& heights, int width, int height,
                                   const HillshadeParams& params,
                                   const std::vector<const std::uint8_t*>& shadows = {},
                                   double shadow_strength = 1.0);

}  // namespace hillshadow
