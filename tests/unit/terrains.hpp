// Synthetic adversarial terrains for the exactness tests, generated deterministically.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace hillshadow::test {

struct Terrain {
    std::string name;
    int width = 0, height = 0;
    std::vector<float> h;
    float& at(int x, int y) { return h[std::size_t(y) * width + x]; }
};

inline Terrain blank(const std::string& name, int w, int ht, float value = 0.0f) {
    return Terrain{name, w, ht, std::vector<float>(std::size_t(w) * ht, value)};
}

/// Terraces: heights in multiples of 10, so that with s = 1 many samples tie with the ray up
/// to the last bit of the interpolation weight: exactly where the rounding of u' decides.
inline Terrain terraces(int w, int ht, std::uint32_t seed) {
    Terrain t = blank("terraces", w, ht);
    std::mt19937 rng(seed);
    for (float& v : t.h) v = float(10 * int(rng() % 6));
    return t;
}

/// Fractional Brownian motion from summed octaves of bilinearly interpolated value noise.
inline Terrain fbm(int w, int ht, std::uint32_t seed, double amplitude = 200.0) {
    Terrain t = blank("fbm", w, ht);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    double amp = amplitude;
    for (int cell = 128; cell >= 2; cell /= 2, amp *= 0.5) {
        const int gw = w / cell + 2, gh = ht / cell + 2;
        std::vector<double> lattice(std::size_t(gw) * gh);
        for (double& x : lattice) x = uni(rng);
        for (int y = 0; y < ht; ++y)
            for (int x = 0; x < w; ++x) {
                const double fx = double(x) / cell, fy = double(y) / cell;
                const int ix = int(fx), iy = int(fy);
                const double ax = fx - ix, ay = fy - iy;
                auto L = [&](int i, int j) { return lattice[std::size_t(j) * gw + i]; };
                const double v = (1 - ay) * ((1 - ax) * L(ix, iy) + ax * L(ix + 1, iy)) +
                                 ay * ((1 - ax) * L(ix, iy + 1) + ax * L(ix + 1, iy + 1));
                t.at(x, y) += float(amp * v);
            }
    }
    return t;
}

inline Terrain gentle_hills(int n) {
    Terrain t = blank("gentle_hills", n, n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            t.at(x, y) = float(20.0 * std::sin(x * 0.05) * std::cos(y * 0.037) + 5.0 * std::sin((x + y) * 0.11));
    return t;
}

/// One-pixel-wide ridges: along a row, along a column and along two diagonals.
inline Terrain knife_ridges(int n) {
    Terrain t = blank("knife_ridges", n, n, 10.0f);
    for (int i = 0; i < n; ++i) {
        t.at(i, n / 3) = 60.0f;
        t.at(2 * n / 3, i) = 45.0f;
        t.at(i, i) = 80.0f;
        t.at(n - 1 - i, (i * 7 / 5) % n) = 55.0f;  // off-axis, irregular slope
    }
    return t;
}

inline Terrain spike(int n) {
    Terrain t = blank("spike", n, n, 0.0f);
    t.at(n / 2, n / 2) = 1000.0f;
    t.at(n / 5, 3 * n / 4) = 35.0f;
    return t;
}

inline Terrain tilted_plane(int n, double gx, double gy) {
    Terrain t = blank("tilted_plane", n, n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) t.at(x, y) = float(gx * x + gy * y);
    return t;
}

/// Terraces with vertical steps of different heights, in both directions.
inline Terrain steps(int n) {
    Terrain t = blank("steps", n, n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) t.at(x, y) = float(7 * (x / 9) + 4 * ((n - y) / 13));
    return t;
}

/// The n x n cells in the middle of a width x height grid (n at most its sides), as a terrain.
inline Terrain centre_crop(const std::string& name, const std::vector<float>& heights, int width, int height, int n) {
    n = std::min({n, width, height});
    Terrain t = blank(name, n, n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            t.at(x, y) = heights[std::size_t(height / 2 - n / 2 + y) * std::size_t(width) + std::size_t(width / 2 - n / 2 + x)];
    return t;
}

/// Sprinkles nodata (NaN) on a copy: isolated cells and a rectangular void.
inline Terrain with_voids(Terrain t, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> px(0, t.width - 1), py(0, t.height - 1);
    for (int k = 0; k < int(t.h.size() / 200) + 1; ++k) t.at(px(rng), py(rng)) = std::numeric_limits<float>::quiet_NaN();
    for (int y = t.height / 4; y < t.height / 3; ++y)
        for (int x = t.width / 2; x < t.width / 2 + t.width / 8; ++x) t.at(x, y) = std::numeric_limits<float>::quiet_NaN();
    t.name += "+voids";
    return t;
}

}  // namespace hillshadow::test
