#pragma once
// The studio's own clock for the figures it reports (stats): ms on a steady clock.
#include <chrono>

namespace ink {

inline double nowMs() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace ink
