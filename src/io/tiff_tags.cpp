#include "io/tiff_tags.hpp"

namespace hillshadow::io {
namespace {

const TIFFField* field_of(TIFF* tif, ttag_t tag) { return TIFFFindField(tif, tag, TIFF_ANY); }

// Fetches a counted array tag; returns the element pointer (owned by libtiff) and its count.
template <class T>
std::vector<T> get_counted_array(TIFF* tif, ttag_t tag) {
    const TIFFField* field = field_of(tif, tag);
    if (!field || !TIFFFieldPassCount(field)) return {};
    T* data = nullptr;
    std::uint32_t count = 0;
    if (TIFFFieldReadCount(field) == TIFF_VARIABLE2) {
        if (!TIFFGetField(tif, tag, &count, &data)) return {};
    } else {
        std::uint16_t short_count = 0;
        if (!TIFFGetField(tif, tag, &short_count, &data)) return {};
        count = short_count;
    }
    if (!data) return {};
    return std::vector<T>(data, data + count);
}

template <class T>
bool set_counted_array(TIFF* tif, ttag_t tag, const std::vector<T>& values) {
    const TIFFField* field = field_of(tif, tag);
    if (!field || !TIFFFieldPassCount(field)) return false;
    // Variadic arguments: the count travels as a 32-bit int whatever its declared width.
    return TIFFSetField(tif, tag, static_cast<std::uint32_t>(values.size()), values.data()) == 1;
}

}  // namespace

void register_gdal_tags(TIFF* tif) {
    static char metadata_name[] = "GDALMetadata";
    static char nodata_name[] = "GDALNoDataValue";
    // As GDAL declares them: ASCII, any length, no separate count.
    static const TIFFFieldInfo fields[] = {
        {TIFFTAG_GDAL_METADATA, -1, -1, TIFF_ASCII, FIELD_CUSTOM, 1, 0, metadata_name},
        {TIFFTAG_GDAL_NODATA, -1, -1, TIFF_ASCII, FIELD_CUSTOM, 1, 0, nodata_name},
    };
    for (const TIFFFieldInfo& field : fields)
        if (!field_of(tif, field.field_tag)) TIFFMergeFieldInfo(tif, &field, 1);
}

std::vector<std::uint16_t> get_uint16_array(TIFF* tif, ttag_t tag) {
    return get_counted_array<std::uint16_t>(tif, tag);
}

std::vector<double> get_double_array(TIFF* tif, ttag_t tag) {
    return get_counted_array<double>(tif, tag);
}

std::optional<std::string> get_ascii(TIFF* tif, ttag_t tag) {
    const TIFFField* field = field_of(tif, tag);
    if (!field) return std::nullopt;
    char* text = nullptr;
    if (TIFFFieldPassCount(field)) {
        std::uint32_t count = 0;
        if (TIFFFieldReadCount(field) == TIFF_VARIABLE2) {
            if (!TIFFGetField(tif, tag, &count, &text)) return std::nullopt;
        } else {
            std::uint16_t short_count = 0;
            if (!TIFFGetField(tif, tag, &short_count, &text)) return std::nullopt;
            count = short_count;
        }
        if (!text) return std::nullopt;
        std::string value(text, count);
        while (!value.empty() && value.back() == '\0') value.pop_back();
        return value;
    }
    if (!TIFFGetField(tif, tag, &text) || !text) return std::nullopt;
    return std::string(text);
}

bool set_uint16_array(TIFF* tif, ttag_t tag, const std::vector<std::uint16_t>& values) {
    return set_counted_array(tif, tag, values);
}

bool set_double_array(TIFF* tif, ttag_t tag, const std::vector<double>& values) {
    return set_counted_array(tif, tag, values);
}

bool set_ascii(TIFF* tif, ttag_t tag, const std::string& text) {
    const TIFFField* field = field_of(tif, tag);
    if (!field) return false;
    if (TIFFFieldPassCount(field))
        return TIFFSetField(tif, tag, static_cast<std::uint32_t>(text.size() + 1), text.c_str()) == 1;
    return TIFFSetField(tif, tag, text.c_str()) == 1;
}

}  // namespace hillshadow::io
