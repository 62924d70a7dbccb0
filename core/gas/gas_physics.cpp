#include "core/gas/gas_physics.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

namespace ink {
namespace {

double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

/// sum_{j=1..k} q^j (k may be huge; q in [0, 1]).
double geometric(double q, double k) {
  if (q >= 1) return k;
  if (q <= 0 || k <= 0) return 0;
  return q * (1 - std::pow(q, k)) / (1 - q);
}

}  // namespace

GasFlight flightAfter(const GasPhysics& physics, GasPoint3 exit, GasPoint3 velocity, double seconds) {
  const double g = finiteOr(physics.gravity, 0);
  const double ground = finiteOr(physics.groundY, 0);
  const double b = std::clamp(finiteOr(physics.bounce, 0), 0.0, 1.0);
  const double f = std::clamp(finiteOr(physics.friction, 1), 0.0, 1.0);
  const double t = std::max(0.0, finiteOr(seconds, 0));
  GasPoint3 p{finiteOr(exit.x, 0), finiteOr(exit.y, 0), finiteOr(exit.z, 0)};
  GasPoint3 v{finiteOr(velocity.x, 0), finiteOr(velocity.y, 0), finiteOr(velocity.z, 0)};

  GasFlight out;
  if (!(g > 0)) {  // no ground to fall to: free flight
    out.position = {p.x + v.x * t, p.y + v.y * t + g * t * t / 2, p.z + v.z * t};
    out.velocity = {v.x, v.y + g * t, v.z};
    return out;
  }
  p.y = std::min(p.y, ground);
  // First fall: y(t) = y0 + vy t + g t^2 / 2 reaches the ground at t1 with speed w (down).
  const double drop = ground - p.y;
  const double w = std::sqrt(v.y * v.y + 2 * g * drop);
  const double t1 = v.y >= 0 ? (w + v.y > 0 ? 2 * drop / (w + v.y) : 0.0) : (w - v.y) / g;
  if (t < t1) {
    out.position = {p.x + v.x * t, p.y + v.y * t + g * t * t / 2, p.z + v.z * t};
    out.velocity = {v.x, v.y + g * t, v.z};
    return out;
  }
  // Rebound j leaves the ground at speed w b^j and flies 2 w b^j / g with horizontal speed
  // v f^j; impact k (k = 0: the first) is T_k = P sum_{j=1..k} b^j after t1, P = 2 w / g.
  const GasPoint3 land{p.x + v.x * t1, ground, p.z + v.z * t1};
  const double P = 2 * w / g;
  const double tau = t - t1;
  const double fb = f * b;
  const double rest = b >= 1 ? INFINITY : P * geometric(b, INFINITY);  // all bounces done
  if (!(P > 0) || b <= 0 || tau >= rest) {
    // At rest on the ground after (infinitely many, ever smaller) bounces: each took f of the
    // horizontal speed, so it slides on only when friction keeps it all.
    const double slid = geometric(fb, INFINITY) * P;  // horizontal px per unit of speed, in the bounces
    const double since = tau - (std::isfinite(rest) ? rest : 0.0);
    const double keep = f >= 1 ? 1.0 : 0.0;
    out.position = {land.x + v.x * (slid + keep * since), ground, land.z + v.z * (slid + keep * since)};
    out.velocity = {v.x * keep, 0, v.z * keep};
    out.bounces = INT_MAX;
    out.resting = true;
    return out;
  }
  // Impacts completed: the largest k with T_k <= tau.
  double k;
  if (b >= 1) {
    k = std::floor(tau / P);
  } else {
    const double left = 1 - tau * (1 - b) / (P * b);  // b^k >= left
    k = left > 0 ? std::floor(std::log(left) / std::log(b)) : 0.0;
    k = std::max(0.0, k);
    // The logarithm's rounding: a step or two either way, bounded.
    for (int step = 0; step < 8 && k > 0 && P * geometric(b, k) > tau; ++step) k -= 1;
    for (int step = 0; step < 8 && P * geometric(b, k + 1) <= tau; ++step) k += 1;
  }
  const double Tk = P * geometric(b, k);
  const double e = tau - Tk;
  const double up = w * std::pow(b, k + 1);     // speed leaving the ground at impact k
  const double fk = std::pow(f, k + 1);         // horizontal share after impact k
  const double slid = P * geometric(fb, k);     // horizontal px per unit of speed, rebounds 1..k
  out.position = {land.x + v.x * (slid + fk * e), ground - up * e + g * e * e / 2, land.z + v.z * (slid + fk * e)};
  out.position.y = std::min(out.position.y, ground);
  out.velocity = {v.x * fk, -up + g * e, v.z * fk};
  out.bounces = k + 1 >= double(INT_MAX) ? INT_MAX : int(k + 1);
  return out;
}

}  // namespace ink
