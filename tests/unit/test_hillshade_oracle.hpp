// The installed `gdaldem hillshade` as the oracle of the hillshade kernel: running it on a
// GeoTIFF, reading its Byte output back (gdaldem writes it as raw ENVI, so no conversion and
// no second process is needed), and comparing pixel by pixel.
#pragma once

#include "required_tools.hpp"
#include "test_shell.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hillshadow/hillshade.hpp"
#include "hillshadow/raster.hpp"

namespace hillshadow::test {

inline std::optional<std::string> shell(const std::string& command) { return run_shell(command); }
inline std::string shell_quoted(const std::string& text) { return shell_quote(text); }
bool have_gdaldem();

/// A fresh, empty scratch folder under the test build tree.
std::string hillshade_scratch(const std::string& name);

/// gdaldem's options for params. -az is left out for Multidirectional and -alt for Igor, which
/// gdaldem 3.6 refuses to combine (the kernel ignores them there too).
std::string gdaldem_flags(const HillshadeParams& p);

/// A short name for reports, e.g. "ZT multidirectional edges az=315 alt=45 z=1 s=1".
std::string label(const HillshadeParams& p);

/// `gdaldem hillshade <flags> dem`, read back as width*height bytes.
/// @exception std::runtime_error when gdaldem fails or its output has the wrong size.
std::vector<std::uint8_t> run_gdaldem(const std::string& dem_path, const HillshadeParams& p,
                                      const std::string& scratch, int width, int height);

/// HillshadeParams with the DEM's pixel sizes taken as gdaldem takes them (gdaldem's default
/// geotransform, 0 1 0 0 0 1, when the file has none).
HillshadeParams params_for(const Dem& dem);

/// Both algorithms x four modes x with and without compute_edges, on base's light and scales.
std::vector<HillshadeParams> all_combinations(const HillshadeParams& base);

/// Cells gdaldem and the kernel legitimately disagree on: those whose 3x3 window holds a NaN
/// that is not the declared nodata. gdaldem only recognises the declared value, so it computes
/// with such a NaN (a NaN centre is even given a value by formulas that skip the centre); the
/// kernel's input cannot tell the two apart and treats every NaN as nodata.
/// @param file_nan  width*height flags of the NaN cells that are not declared nodata.
std::vector<char> around(const std::vector<char>& file_nan, int width, int height);

/// The NaN cells of a DEM file that are not its declared nodata (empty when there are none).
std::vector<char> undeclared_nan_cells(const std::string& dem_path, const Dem& dem, const std::string& scratch);

struct Match {
    std::size_t compared = 0;   ///< pixels compared
    std::size_t identical = 0;  ///< of which identical
    int max_diff = 0;           ///< largest |ours - gdaldem| among the compared pixels
    std::size_t excluded = 0;   ///< pixels left out (see around())
    std::size_t excluded_differing = 0;
    std::string first;          ///< the first few differences, for failure messages
    double identical_fraction() const { return compared ? double(identical) / double(compared) : 1.0; }
};

/// @param skip  empty, or width*height flags of pixels to leave out of the comparison.
Match compare(const std::vector<std::uint8_t>& ours, const std::vector<std::uint8_t>& gdaldem, int width,
              const std::vector<char>& skip);

/// The suite's acceptance rule (every pixel within +-1, >= 99.9 % identical), with a one-line
/// statistics record on stdout ("[hillshade-match] ...") for the reports.
void expect_gdaldem_match(const Match& m, const std::string& what);

}  // namespace hillshadow::test
