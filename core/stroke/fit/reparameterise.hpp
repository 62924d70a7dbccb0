#pragma once
// Parameters of the samples along a segment: chord length to start with, then Newton steps
// towards the nearest point (Schneider's reparameterisation), and the error they leave.
#include <cstddef>

#include "core/geom/cubic.hpp"

namespace ink::fit {

/// u[i] = arc[i] / arc[n-1] for arc lengths relative to the first point.
void chordLengthParameters(const double* arc, std::size_t n, double* u);

/// One Newton step of every inner u[i] towards the point of c nearest to p[i]. Returns false if
/// the parameters stop increasing along the samples (the fit folds back: reject it).
bool reparameterise(const Cubic& c, const Vec2* p, std::size_t n, double* u);

struct FitError {
  double distance = 0;   // largest |c(u[i]) - p[i]|, scene px; the true distance is at most this
  std::size_t worst = 0; // index of that sample
};
FitError maxError(const Cubic& c, const Vec2* p, const double* u, std::size_t n);

}  // namespace ink::fit
