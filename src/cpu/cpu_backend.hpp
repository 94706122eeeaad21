// CPU backend: the SMap passes and the per-pixel queries, multithreaded with OpenMP.
// threads = 0 uses every core. Progress callbacks are called from the calling thread only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/smap.hpp"
#include "hillshadow/light.hpp"

namespace hillshadow::cpu {

/// How Pass1 computes the plain links: one sweep per beam block (the default, also used for
/// the improved links), or the paper's log2(N) doubling steps (section 6; plain links only).
enum class Pass1 { Sweep, Doubling };

int resolve_threads(int threads);

core::CanonicalGrid make_canonical_grid(const std::vector<float>& heights, int width, int height,
                                        const Octant& octant);

core::SMap build_smap(const core::CanonicalGrid& g, const core::RayLight& light,
                      core::LinkKind kind, Pass1 pass1, int threads);
/// The same, reusing smap's buffers (for many lights over one DEM).
void rebuild_smap(core::SMap& smap, const core::CanonicalGrid& g, const core::RayLight& light,
                  core::LinkKind kind, Pass1 pass1, int threads);

using Progress = std::function<void(double)>;

/// Canonical-layout mask of every grid point at its own height.
std::vector<std::uint8_t> query_grid_smap(const core::SMap& smap, const core::CanonicalGrid& g,
                                          int threads, const Progress& progress = {},
                                          std::size_t* samples = nullptr);
std::vector<std::uint8_t> query_grid_brute(const core::CanonicalGrid& g, const core::RayLight& light,
                                           int threads, const Progress& progress = {},
                                           std::size_t* samples = nullptr);

}  // namespace hillshadow::cpu
