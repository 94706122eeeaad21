// hillshadow — the types of point queries (points.hpp states their conventions), on their
// own so that the real Earth's point states (earth.hpp) can name them.
#pragma once

namespace hillshadow {

struct GroundPoint {
    double col = 0, row = 0;   ///< original pixel coordinates, pixel centres at integers
    double above_ground = 0;   ///< height above the terrain, >= 0
};

enum class PointStatus { Ok, Outside, Nodata };

enum class PointEngine { Auto, RayCast, SMap };

}  // namespace hillshadow
