// Owning handles for PROJ's C objects (proj.h), and the few queries the CRS room repeats.
// PROJ contexts and the objects made in them are not safe to share between threads: each
// located CRS owns its context (sun/crs.hpp serialises its use).
#pragma once

#include <proj.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "sun/crs.hpp"

namespace hillshadow::sun {

struct PjFree {
    void operator()(PJ* pj) const { proj_destroy(pj); }
};
using Pj = std::unique_ptr<PJ, PjFree>;

struct ContextFree {
    void operator()(PJ_CONTEXT* ctx) const { proj_context_destroy(ctx); }
};
/// A PROJ context that logs nothing: failures are reported as values, never on stderr.
class ProjContext {
public:
    ProjContext() : ctx_(proj_context_create()) { proj_log_level(ctx_.get(), PJ_LOG_NONE); }
    PJ_CONTEXT* get() const { return ctx_.get(); }
    /// The text of the context's last error ("" when none).
    std::string last_error() const {
        const int e = proj_context_errno(ctx_.get());
        const char* text = e ? proj_context_errno_string(ctx_.get(), e) : nullptr;
        return text ? text : "";
    }

private:
    std::unique_ptr<PJ_CONTEXT, ContextFree> ctx_;
};

/// The unit of the first axis of a CRS's coordinate system (angular for a geographic CRS).
inline std::optional<Unit> axis_unit(PJ_CONTEXT* ctx, const PJ* crs) {
    Pj cs(proj_crs_get_coordinate_system(ctx, crs));
    if (!cs) return std::nullopt;
    double factor = 0;
    const char* name = nullptr;
    if (!proj_cs_get_axis_info(ctx, cs.get(), 0, nullptr, nullptr, nullptr, &factor, &name, nullptr, nullptr) ||
        !(factor > 0))
        return std::nullopt;
    return Unit{name ? name : "", factor, proj_cs_get_type(ctx, cs.get()) == PJ_CS_TYPE_ELLIPSOIDAL};
}

/// An EPSG unit of measure from PROJ's database, when it is linear (or angular).
inline std::optional<Unit> epsg_unit(PJ_CONTEXT* ctx, int code, bool angular) {
    const char* name = nullptr;
    const char* category = nullptr;
    double factor = 0;
    const std::string text = std::to_string(code);
    if (!proj_uom_get_info_from_database(ctx, "EPSG", text.c_str(), &name, &factor, &category)) return std::nullopt;
    if (!category || std::string(category) != (angular ? "angular" : "linear") || !(factor > 0)) return std::nullopt;
    return Unit{name ? name : "", factor, angular};
}

inline std::string name_of(const PJ* pj) {
    const char* name = pj ? proj_get_name(pj) : nullptr;
    return name ? name : "";
}

class Crs;

/// Locates `horizontal` (a geographic or projected CRS made in `ctx`): the transformation of
/// the file's coordinates, scaled by `coordinate_scale` into the CRS's units, to its own
/// geographic CRS. `describe` turns PROJ's name of the ellipsoid into the description.
/// Null with `why_not` set when PROJ cannot transform it.
std::shared_ptr<const Crs> make_crs(ProjContext ctx, Pj horizontal, double coordinate_scale,
                                    const std::function<std::string(const std::string&)>& describe,
                                    std::string& why_not);

}  // namespace hillshadow::sun
