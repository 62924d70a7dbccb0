#include "core/anim/key_interpolation.hpp"

namespace ink {

double easeInOut(double s) { return s * s * (3 - 2 * s); }

double hermite(double p0, double m0, double p1, double m1, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 +
         (s3 - s2) * m1;
}

TcbTangents kochanekBartelsTangents(const std::vector<Key>& keys, std::size_t i) {
  const Key& k = keys[i];
  const double oneMinusT = 1 - k.tension;
  const bool hasPrev = i > 0, hasNext = i + 1 < keys.size();
  if (!hasPrev && !hasNext) return {};
  if (!hasPrev || !hasNext) {
    // One-sided difference over the only neighbouring segment; no spacing adjustment needed.
    const Key& other = hasPrev ? keys[i - 1] : keys[i + 1];
    const double d = oneMinusT * (hasPrev ? k.value - other.value : other.value - k.value);
    return {d, d};
  }
  const Key& prev = keys[i - 1];
  const Key& next = keys[i + 1];
  const double before = k.value - prev.value, after = next.value - k.value;
  const double c = k.continuity, b = k.bias;
  const double outgoing = oneMinusT * ((1 + c) * (1 + b) * before + (1 - c) * (1 - b) * after) / 2;
  const double incoming = oneMinusT * ((1 - c) * (1 + b) * before + (1 + c) * (1 - b) * after) / 2;
  // Tangents are per segment; with segments of different lengths (in frames) they are rescaled
  // so that the speed, in value per frame, is continuous across the key (when c = 0).
  const double nBefore = k.frame - prev.frame, nAfter = next.frame - k.frame;
  const double sum = nBefore + nAfter;
  // Keys on one frame leave no spacing to rescale by: the unscaled tangents, never NaN.
  if (!(sum > 0)) return {incoming, outgoing};
  return {incoming * 2 * nBefore / sum, outgoing * 2 * nAfter / sum};
}

double interpolateSegment(const std::vector<Key>& keys, std::size_t i, double frame) {
  const Key& a = keys[i];
  const Key& b = keys[i + 1];
  const double span = b.frame - a.frame;
  const double s = span > 0 ? (frame - a.frame) / span : 1;
  switch (a.interpolation) {
    case KeyInterpolation::Hold:
      return s < 1 ? a.value : b.value;
    case KeyInterpolation::Linear:
      return a.value + (b.value - a.value) * s;
    case KeyInterpolation::EaseInOut:
      return a.value + (b.value - a.value) * easeInOut(s);
    case KeyInterpolation::KochanekBartels:
      return hermite(a.value, kochanekBartelsTangents(keys, i).outgoing, b.value,
                     kochanekBartelsTangents(keys, i + 1).incoming, s);
  }
  return a.value;
}

}  // namespace ink
