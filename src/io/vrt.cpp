#include "io/vrt.hpp"

#include <tinyxml2.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hillshadow/error.hpp"
#include "io/geotiff_georef.hpp"

namespace hillshadow::io {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

[[noreturn]] void fail(const std::string& path, const std::string& why) { throw Error(path + ": " + why); }

int int_attribute(const XMLElement* e, const char* name, const std::string& path) {
    int value = 0;
    if (!e || e->QueryIntAttribute(name, &value) != tinyxml2::XML_SUCCESS)
        fail(path, std::string("VRT element without a valid ") + name + " attribute");
    return value;
}

/// <SrcRect>/<DstRect>: integral offsets and sizes (gdalbuildvrt writes them so when the
/// tiles share one grid).
PixelWindow rect_of(const XMLElement* e, const std::string& path) {
    if (!e) fail(path, "VRT source without SrcRect/DstRect");
    double v[4] = {0, 0, 0, 0};
    const char* names[4] = {"xOff", "yOff", "xSize", "ySize"};
    for (int i = 0; i < 4; ++i) {
        if (e->QueryDoubleAttribute(names[i], &v[i]) != tinyxml2::XML_SUCCESS) fail(path, "VRT rectangle without " + std::string(names[i]));
        if (std::abs(v[i] - std::round(v[i])) > 1e-6)
            fail(path, "VRT source placed at a fraction of a pixel: the context must share the input's pixel grid");
    }
    return {int(std::lround(v[0])), int(std::lround(v[1])), int(std::lround(v[2])), int(std::lround(v[3]))};
}

std::string source_path(const XMLElement* src, const std::string& vrt_path) {
    const XMLElement* name = src->FirstChildElement("SourceFilename");
    if (!name || !name->GetText()) fail(vrt_path, "VRT source without SourceFilename");
    std::string file = name->GetText();
    if (file.rfind("/vsi", 0) == 0) fail(vrt_path, "VRT source '" + file + "': GDAL virtual file systems are not supported");
    const bool relative = name->IntAttribute("relativeToVRT", 0) != 0;
    if (relative) file = (fs::path(vrt_path).parent_path() / file).lexically_normal().string();
    return file;
}

/// Refuses whatever would make the source's pixels differ from the file's values.
void check_plain(const XMLElement* src, const std::string& path) {
    for (const char* what : {"ScaleOffset", "ScaleRatio", "LUT", "ComplexSourceResampling"})
        if (const XMLElement* e = src->FirstChildElement(what)) {
            const char* text = e->GetText();
            const bool neutral = text && ((!std::strcmp(what, "ScaleOffset") && std::atof(text) == 0.0) ||
                                          (!std::strcmp(what, "ScaleRatio") && std::atof(text) == 1.0));
            if (!neutral) fail(path, std::string("VRT source with <") + what + ">: only unscaled mosaics are supported");
        }
}

MosaicSource read_source(const XMLElement* src, const std::string& path) {
    check_plain(src, path);
    MosaicSource s;
    s.path = source_path(src, path);
    const XMLElement* band = src->FirstChildElement("SourceBand");
    s.band = band && band->GetText() ? band->GetText() : "1";
    const PixelWindow from = rect_of(src->FirstChildElement("SrcRect"), path);
    const PixelWindow to = rect_of(src->FirstChildElement("DstRect"), path);
    if (from.width != to.width || from.height != to.height)
        fail(path, "VRT source '" + s.path + "' is resampled (SrcRect and DstRect differ in size): the context must share the input's pixel grid");
    s.file_window = from;
    s.x0 = to.x0;
    s.y0 = to.y0;
    if (const XMLElement* nd = src->FirstChildElement("NODATA"); nd && nd->GetText()) s.extra_nodata = std::atof(nd->GetText());
    return s;
}

std::array<double, 6> geotransform_of(const XMLElement* root, const std::string& path) {
    const XMLElement* gt = root->FirstChildElement("GeoTransform");
    if (!gt || !gt->GetText()) fail(path, "VRT without a GeoTransform");
    std::array<double, 6> v{};
    std::string text = gt->GetText();
    for (char& c : text) if (c == ',') c = ' ';
    std::istringstream in(text);
    for (double& x : v)
        if (!(in >> x)) fail(path, "VRT GeoTransform is not six numbers");
    if (v[2] != 0.0 || v[4] != 0.0) fail(path, "rotated or sheared VRT GeoTransform is not supported");
    check_geotransform(v, path);
    return v;
}

const XMLElement* band_element(const XMLElement* root, const std::string& band, const std::string& path) {
    int count = 0;
    for (const XMLElement* b = root->FirstChildElement("VRTRasterBand"); b; b = b->NextSiblingElement("VRTRasterBand")) ++count;
    if (count == 0) fail(path, "VRT without a VRTRasterBand");
    if (band.empty() && count > 1) fail(path, "VRT has " + std::to_string(count) + " bands: choose one with --band");
    const int wanted = band.empty() ? 1 : std::atoi(band.c_str());
    for (const XMLElement* b = root->FirstChildElement("VRTRasterBand"); b; b = b->NextSiblingElement("VRTRasterBand"))
        if (b->IntAttribute("band", 0) == wanted) {
            if (b->Attribute("subClass")) fail(path, "VRT band of subClass " + std::string(b->Attribute("subClass")) + " is not supported");
            return b;
        }
    fail(path, "VRT has no band " + band);
}

}  // namespace

bool is_vrt(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char head[64] = {};
    in.read(head, sizeof head - 1);
    const char* p = head;
    while (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t') ++p;
    return std::strncmp(p, "<VRTDataset", 11) == 0;
}

VrtMosaic read_vrt(const std::string& path, const std::string& band) {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) fail(path, std::string("not a readable VRT (") + doc.ErrorStr() + ")");
    const XMLElement* root = doc.FirstChildElement("VRTDataset");
    if (!root) fail(path, "not a VRT (no VRTDataset element)");
    VrtMosaic m;
    m.width = int_attribute(root, "rasterXSize", path);
    m.height = int_attribute(root, "rasterYSize", path);
    m.geotransform = geotransform_of(root, path);
    const XMLElement* b = band_element(root, band, path);
    for (const XMLElement* e = b->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string kind = e->Name();
        if (kind == "SimpleSource" || kind == "ComplexSource") m.sources.push_back(read_source(e, path));
        else if (kind.size() > 6 && kind.compare(kind.size() - 6, 6, "Source") == 0)
            fail(path, "VRT <" + kind + "> is not supported (only Simple/ComplexSource mosaics)");
    }
    return m;
}

}  // namespace hillshadow::io
