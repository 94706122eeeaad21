// Read access to a GeoTIFF GeoKeyDirectory as kept verbatim in GeoTiffTags.
//
// The directory is [KeyDirectoryVersion, KeyRevision, MinorRevision, NumberOfKeys] followed by
// NumberOfKeys entries [KeyID, TIFFTagLocation, Count, Value_Offset]. TIFFTagLocation 0 means
// the value is Value_Offset itself, 34736 an index into GeoDoubleParams, 34737 an offset into
// GeoAsciiParams. Malformed entries (out of range, wrong location) read as absent: the CRS code
// then reports the key as missing rather than failing on a detail it may not need.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>

#include "hillshadow/raster.hpp"

namespace hillshadow::sun {

/// GeoKey ids (GeoTIFF 1.0 / 1.1) that the CRS room reads itself; libgeotiff interprets the rest.
enum GeoKeyId : int {
    kGTModelType = 1024, kGTCitation = 1026,
    kGeographicType = 2048, kGeogCitation = 2049, kGeogGeodeticDatum = 2050,
    kGeogPrimeMeridian = 2051, kGeogLinearUnits = 2052, kGeogLinearUnitSize = 2053,
    kGeogAngularUnits = 2054, kGeogAngularUnitSize = 2055, kGeogEllipsoid = 2056,
    kGeogSemiMajorAxis = 2057, kGeogSemiMinorAxis = 2058, kGeogInvFlattening = 2059,
    kGeogPrimeMeridianLong = 2061,
    kProjectedCSType = 3072, kPCSCitation = 3073, kProjection = 3074, kProjCoordTrans = 3075,
    kProjLinearUnits = 3076, kProjLinearUnitSize = 3077,
    kProjStdParallel1 = 3078, kProjStdParallel2 = 3079,
    kProjNatOriginLong = 3080, kProjNatOriginLat = 3081,
    kProjFalseEasting = 3082, kProjFalseNorthing = 3083,
    kProjFalseOriginLong = 3084, kProjFalseOriginLat = 3085,
    kProjFalseOriginEasting = 3086, kProjFalseOriginNorthing = 3087,
    kProjCenterLong = 3088, kProjCenterLat = 3089,
    kProjCenterEasting = 3090, kProjCenterNorthing = 3091,
    kProjScaleAtNatOrigin = 3092, kProjScaleAtCenter = 3093,
    kProjStraightVertPoleLong = 3095,
    kVerticalCSType = 4096, kVerticalCitation = 4097, kVerticalDatum = 4098, kVerticalUnits = 4099,
};

constexpr int kUserDefined = 32767;  // KvUserDefined
constexpr int kModelProjected = 1;
constexpr int kModelGeographic = 2;

class GeoKeys {
public:
    /// Indexes the directory of `tags`, which must outlive this object.
    explicit GeoKeys(const GeoTiffTags& tags);

    bool empty() const { return entries_.empty(); }
    bool has(int id) const { return entries_.count(id) != 0; }

    /// A SHORT key (location 0).
    std::optional<int> code(int id) const;
    /// A DOUBLE key (location 34736); a SHORT key is accepted as its value.
    std::optional<double> number(int id) const;
    /// The first key of `ids` that is present, as number(): GeoTIFF writers disagree on which
    /// of the equivalent origin/false-easting keys a method uses.
    std::optional<double> first_number(std::initializer_list<int> ids) const;
    /// An ASCII key (location 34737), without GeoAsciiParams' '|' terminator.
    std::optional<std::string> text(int id) const;

private:
    struct Entry {
        int location = 0;
        int count = 0;
        int value = 0;
    };
    const GeoTiffTags& tags_;
    std::map<int, Entry> entries_;
};

}  // namespace hillshadow::sun
