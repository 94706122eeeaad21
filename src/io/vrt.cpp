#include "io/vrt.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string_view>
#include <sstream>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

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

/// A range of the VRT's text: one element, from its '<' to past its closing '>'.
struct Span {
    std::size_t begin = 0, end = 0;
};

/// The VRT's bytes, mapped read-only: a 20 000-tile VRT is 5 MB, and reading it into fresh
/// memory cost a copy and a page fault per 4 KiB (5 ms of a 45 ms job, measured), where the
/// mapping shares the page cache's pages. A VRT rewritten while a job runs may then end the
/// job by a signal instead of a parse error; either way it fails and writes nothing.
std::shared_ptr<VrtDocument> mapped_document(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail(path, "cannot open the VRT");
    struct stat st {};
    const bool sized = ::fstat(fd, &st) == 0;
    const std::size_t size = sized ? std::size_t(st.st_size) : 0;
    void* map = size ? ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0) : nullptr;
    ::close(fd);
    if (!sized || map == MAP_FAILED) fail(path, "cannot read the VRT");
    auto doc = std::make_shared<VrtDocument>();
    doc->path = path;
    if (map) {
        doc->bytes = std::shared_ptr<const void>(map, [size](const void* p) { ::munmap(const_cast<void*>(p), size); });
        doc->text = std::string_view(static_cast<const char*>(map), size);
    }
    return doc;
}

/// The text with the spans (sorted, disjoint) cut out.
std::string without(std::string_view text, const std::vector<Span>& spans) {
    std::size_t cut = 0;
    for (const Span& s : spans) cut += s.end - s.begin;
    std::string out;
    out.reserve(text.size() - cut);
    std::size_t from = 0;
    for (const Span& s : spans) {
        out.append(text.substr(from, s.begin - from));
        from = s.end;
    }
    out.append(text.substr(from));
    return out;
}

/// The position of `band` among the VRTRasterBand children of `root` (document order).
std::size_t element_index(const XMLElement* root, const XMLElement* band) {
    std::size_t i = 0;
    for (const XMLElement* b = root->FirstChildElement("VRTRasterBand"); b && b != band; b = b->NextSiblingElement("VRTRasterBand")) ++i;
    return i;
}

/// XML's white space (std::isspace would ask the locale at every character of the scan).
constexpr bool xml_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/// A number of a rectangle: an integer as gdalbuildvrt writes it, else any decimal number.
const char* rect_number(const char* p, const char* end, double& value) {
    long long whole = 0;
    const auto [after, ec] = std::from_chars(p, end, whole);
    if (ec == std::errc() && after < end && *after == '"') {
        value = double(whole);
        return after;
    }
    const auto [after_d, ec_d] = std::from_chars(p, end, value);
    return ec_d == std::errc() ? after_d : nullptr;
}

/// The rectangle of a DstRect written exactly as gdalbuildvrt does, ` xOff="0" yOff="0"
/// xSize="64" ySize="64"`, with integers; nullopt for any other spelling (then read in full).
std::optional<PixelWindow> usual_dst_rect(const char* p, const char* end) {
    static constexpr std::array<std::string_view, 4> kKeys = {" xOff=\"", "\" yOff=\"", "\" xSize=\"", "\" ySize=\""};
    int v[4];
    for (int i = 0; i < 4; ++i) {
        const std::string_view key = kKeys[std::size_t(i)];
        if (std::size_t(end - p) < key.size() || std::memcmp(p, key.data(), key.size()) != 0) return std::nullopt;
        const auto [after, ec] = std::from_chars(p + key.size(), end, v[i]);
        if (ec != std::errc() || after >= end || *after != '"') return std::nullopt;
        p = after;
    }
    return PixelWindow{v[0], v[1], v[2], v[3]};
}

/// A <DstRect .../> start tag's rectangle, text[tag.begin, tag.end) (from '<' to '>'): its
/// attributes read in one pass, name="number" as gdalbuildvrt writes them.
PixelWindow dst_rect(std::string_view text, Span tag, const std::string& path) {
    static constexpr std::array<std::string_view, 4> kNames = {"xOff", "yOff", "xSize", "ySize"};
    const char* p = text.data() + tag.begin + 8;  // past "<DstRect"
    const char* const end = text.data() + tag.end;
    if (const std::optional<PixelWindow> usual = usual_dst_rect(p, end)) return *usual;
    std::array<std::optional<double>, 4> v;
    while (p < end) {
        while (p < end && xml_space(*p)) ++p;
        const char* name = p;
        while (p < end && *p != '=' && *p != '/' && !xml_space(*p)) ++p;
        if (p >= end || *p != '=') break;
        const std::string_view key(name, std::size_t(p - name));
        if (++p >= end || *p != '"') fail(path, "VRT rectangle attribute " + std::string(key) + " not in double quotes");
        ++p;
        for (std::size_t i = 0; i < kNames.size(); ++i)
            if (key == kNames[i]) {
                double value = 0;
                const char* after = rect_number(p, end, value);
                if (!after || after >= end || *after != '"') fail(path, "VRT rectangle with a bad " + std::string(key));
                v[i] = value;
            }
        p = static_cast<const char*>(std::memchr(p, '"', std::size_t(end - p)));
        if (!p) break;
        ++p;
    }
    int out[4];
    for (std::size_t i = 0; i < kNames.size(); ++i) {
        if (!v[i]) fail(path, "VRT rectangle without " + std::string(kNames[i]));
        if (std::abs(*v[i] - std::round(*v[i])) > 1e-6)
            fail(path, "VRT source placed at a fraction of a pixel: the context must share the input's pixel grid");
        out[i] = int(std::lround(*v[i]));
    }
    return {out[0], out[1], out[2], out[3]};
}

/// A source element found by the scan, and its DstRect.
struct ScannedSource {
    Span span;
    PixelWindow dst;
};

/// Whether text at `at` is the tag `name` (followed by white space, '>' or '/'). The name's
/// length is a constant, so that the comparison is a few loads, not a call.
template <std::size_t N>
bool tag_at(std::string_view text, std::size_t at, const char (&name)[N]) {
    constexpr std::size_t n = N - 1;
    if (text.size() - at < n || std::memcmp(text.data() + at, name, n) != 0) return false;
    const char after = at + n < text.size() ? text[at + n] : '\0';
    return after == '>' || after == '/' || xml_space(after);
}

/// What a tag of a band is to the scan, told by its first letters where they decide
/// (gdalbuildvrt's tags in a source: SourceFilename, SourceBand, SourceProperties, SrcRect,
/// DstRect, NODATA, ...), and by the whole name only where they could match.
enum class Tag { Other, BandStart, BandEnd, SourceStart, SourceEnd, DstRect };
Tag tag_kind(std::string_view text, std::size_t at) {
    const char a = at + 1 < text.size() ? text[at + 1] : '\0', b = at + 2 < text.size() ? text[at + 2] : '\0';
    if (a == 'V') return tag_at(text, at, "<VRTRasterBand") ? Tag::BandStart : Tag::Other;
    if (a == '/' && b == 'V') return tag_at(text, at, "</VRTRasterBand") ? Tag::BandEnd : Tag::Other;
    if (a == 'S' && b == 'i') return tag_at(text, at, "<SimpleSource") ? Tag::SourceStart : Tag::Other;
    if (a == 'C') return tag_at(text, at, "<ComplexSource") ? Tag::SourceStart : Tag::Other;
    if (a == 'D') return tag_at(text, at, "<DstRect") ? Tag::DstRect : Tag::Other;
    if (a == '/' && (b == 'C' || (b == 'S' && at + 3 < text.size() && text[at + 3] == 'i')))
        return tag_at(text, at, "</SimpleSource") || tag_at(text, at, "</ComplexSource") ? Tag::SourceEnd : Tag::Other;
    return Tag::Other;
}

/// Where the tag starting at `at` ends: its first '>' (the tags read to their end, a DstRect
/// and a source's end tag, hold numbers or nothing; a stray '>' in a DstRect would fail the
/// check of its rectangle against tinyxml2's reading).
std::size_t tag_end(std::string_view text, std::size_t at, const std::string& path) {
    const std::size_t gt = text.find('>', at);
    if (gt == std::string_view::npos) fail(path, "VRT with an unterminated tag");
    return gt;
}

/// The <SimpleSource>/<ComplexSource> elements of each <VRTRasterBand>, and their <DstRect>s,
/// in one pass over the tags of the text, from '<' to '<' (well-formed XML has no other '<'
/// outside comments, CDATA and processing instructions, which are refused): every source needs
/// its placement before any is parsed, and a 20 000-tile VRT must cost little more than
/// reading it. Only the tags that matter are read to their end. parse_vrt_source checks each
/// rectangle against tinyxml2's reading of the element.
std::vector<std::vector<ScannedSource>> scan_bands(std::string_view text, const std::string& path) {
    std::vector<std::vector<ScannedSource>> bands;
    bool in_band = false;
    std::optional<ScannedSource> open;
    bool have_dst = false;
    PixelWindow dst{};
    bool first_tag = true;
    for (std::size_t at = 0; at < text.size(); ++at) {
        const void* lt = std::memchr(text.data() + at, '<', text.size() - at);
        if (!lt) break;
        at = std::size_t(static_cast<const char*>(lt) - text.data());
        const char next = at + 1 < text.size() ? text[at + 1] : '\0';
        // A comment, CDATA or a DOCTYPE ('<!'), or a processing instruction ('<?') other than
        // an XML declaration, could hold a '<' that the scan would take for a tag.
        if (next == '!' || (next == '?' && !first_tag))
            fail(path, "VRT with comments, CDATA or processing instructions is not supported (gdalbuildvrt writes none)");
        first_tag = false;
        switch (tag_kind(text, at)) {
            case Tag::BandStart:
                if (in_band) fail(path, "VRT band inside a band");
                in_band = true;
                bands.emplace_back().reserve(text.size() / 256);  // gdalbuildvrt's sources take 250-400 bytes
                break;
            case Tag::BandEnd:
                if (open) fail(path, "VRT source without its closing tag");
                in_band = false;
                break;
            case Tag::SourceStart:
                if (!in_band) break;
                if (open) fail(path, "VRT source inside a source");
                open = ScannedSource{{at, 0}, {}};
                have_dst = false;
                break;
            case Tag::DstRect:
                if (!open) break;
                dst = dst_rect(text, {at, tag_end(text, at, path)}, path);
                have_dst = true;
                break;
            case Tag::SourceEnd:
                if (!open) break;
                if (!have_dst) fail(path, "VRT source without SrcRect/DstRect");
                open->span.end = tag_end(text, at, path) + 1;
                open->dst = dst;
                bands.back().push_back(*open);
                open.reset();
                break;
            case Tag::Other:
                break;
        }
    }
    if (open || in_band) fail(path, "VRT without the closing tag of a band or source");
    return bands;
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
    std::shared_ptr<VrtDocument> doc_text = mapped_document(path);
    const std::string_view text = doc_text->text;
    const std::vector<std::vector<ScannedSource>> sources_of_band = scan_bands(text, path);
    std::vector<Span> every_source;
    for (const auto& band_sources : sources_of_band)
        for (const ScannedSource& s : band_sources) every_source.push_back(s.span);
    // The header: the text without its sources, parsed and checked as a whole.
    tinyxml2::XMLDocument doc;
    const std::string skeleton = without(text, every_source);
    if (doc.Parse(skeleton.c_str(), skeleton.size()) != tinyxml2::XML_SUCCESS)
        fail(path, std::string("not a readable VRT (") + doc.ErrorStr() + ")");
    const XMLElement* root = doc.FirstChildElement("VRTDataset");
    if (!root) fail(path, "not a VRT (no VRTDataset element)");
    VrtMosaic m;
    m.width = int_attribute(root, "rasterXSize", path);
    m.height = int_attribute(root, "rasterYSize", path);
    m.geotransform = geotransform_of(root, path);
    const XMLElement* b = band_element(root, band, path);
    for (const XMLElement* e = b->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string kind = e->Name();
        if (kind.size() > 6 && kind.compare(kind.size() - 6, 6, "Source") == 0)
            fail(path, "VRT <" + kind + "> is not supported (only Simple/ComplexSource mosaics)");
    }
    const std::size_t index = element_index(root, b);
    if (index >= sources_of_band.size()) fail(path, "VRT bands that the scan does not find (malformed XML?)");
    const std::shared_ptr<const VrtDocument> shared = std::move(doc_text);
    m.sources.reserve(sources_of_band[index].size() + 1);  // and the caller's own raster (DemMosaic's input)
    for (const ScannedSource& found : sources_of_band[index]) {
        MosaicSource& s = m.sources.emplace_back();
        s.file_window = found.dst;
        s.x0 = found.dst.x0;
        s.y0 = found.dst.y0;
        s.vrt = shared;
        s.vrt_begin = found.span.begin;
        s.vrt_end = found.span.end;
    }
    return m;
}

MosaicSource parse_vrt_source(const MosaicSource& pending) {
    if (!pending.vrt) return pending;
    const std::string& vrt_path = pending.vrt->path;
    tinyxml2::XMLDocument doc;
    if (doc.Parse(pending.vrt->text.data() + pending.vrt_begin, pending.vrt_end - pending.vrt_begin) != tinyxml2::XML_SUCCESS)
        fail(vrt_path, std::string("unreadable VRT source (") + doc.ErrorStr() + ")");
    const MosaicSource parsed = read_source(doc.RootElement(), vrt_path);
    const PixelWindow dst{parsed.x0, parsed.y0, parsed.file_window.width, parsed.file_window.height};
    if (!(dst == pending.file_window)) fail(vrt_path, "VRT source '" + parsed.path + "': its DstRect is not the one scanned");
    MosaicSource s = parsed;
    s.x0 = pending.x0;
    s.y0 = pending.y0;
    return s;
}

}  // namespace hillshadow::io
