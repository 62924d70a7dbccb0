#pragma once
// Least-squares cubic through given end points with given end tangent directions (Schneider,
// "An Algorithm for Automatically Fitting Digitized Curves", Graphics Gems 1990): only the two
// tangent lengths are free, which keeps joins G1 by construction.
#include <cstddef>

#include "core/geom/cubic.hpp"

namespace ink::fit {

/// Fits p[0..n) at parameters u[0..n) (u[0] = 0, u[n-1] = 1). t0 is the unit direction leaving
/// p[0], t1 the unit direction arriving at p[n-1]. Tangent lengths that come out degenerate
/// (negative or tiny) fall back to a third of the chord (Wu/Barsky heuristic).
Cubic fitWithTangents(const Vec2* p, const double* u, std::size_t n, Vec2 t0, Vec2 t1);

/// The two inner values of a 1D cubic with fixed end values v0 (at u=0) and v3 (u=1) fitted to
/// values v[0..n) at u[0..n): widths and opacities along a segment. Without enough samples it
/// falls back to linear; the inner values stay within the range of the data.
void fitInnerValues(const float* v, const double* u, std::size_t n, float v0, float v3,
                    float& v1, float& v2);

}  // namespace ink::fit
