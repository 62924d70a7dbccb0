#include "core/render/brush_dabs.hpp"

#include <cstring>

#include "core/render/stroke_key.hpp"

namespace ink {

namespace {

std::uint64_t mixFloat(std::uint64_t h, float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return mixKey(h, bits);
}

}  // namespace

std::uint64_t brushDabKey(const Stroke& s) {
  std::uint64_t h = mixKey(strokeRenderKey(s), 0xB2054ull);
  const BrushStyle& b = s.style.brush;
  h = mixKey(h, std::uint64_t(b.kind));
  for (float v : {b.softness, b.spacing, b.flowRate, b.jitter, b.tiltStretch}) h = mixFloat(h, v);
  h = mixKey(h, b.tiltTurns ? 1u : 0u);
  h = mixKey(h, b.seed);
  for (char c : b.tipId) h = mixKey(h, std::uint8_t(c));
  const PressureCurve& p = s.style.pressure;
  h = mixKey(h, (p.enabled ? 1u : 0u) | (p.drivesOpacity ? 2u : 0u));
  for (float v : {p.minWidth, p.maxWidth, p.gamma, p.minOpacity}) h = mixFloat(h, v);
  h = mixKey(h, s.flow.size());
  for (float f : s.flow) h = mixFloat(h, f);
  h = mixKey(h, s.flowWeights.size());
  for (float w : s.flowWeights) h = mixFloat(h, w);
  h = mixKey(h, s.flowRuns.size());
  for (std::uint32_t r : s.flowRuns) h = mixKey(h, r);
  h = mixKey(h, s.lean.size());
  for (float v : s.lean) h = mixFloat(h, v);
  return h;
}

void BrushDabCache::begin() {
  ++update_;
  stats_ = {};
}

const std::vector<Dab>& BrushDabCache::dabsOf(const Stroke& s, std::uint64_t key) {
  auto [it, fresh] = entries_.try_emplace(key);
  Entry& e = it->second;
  if (fresh) {
    appendDabs(s, e.dabs);
    ++stats_.generated;
  } else {
    ++stats_.reused;
  }
  e.used = update_;
  return e.dabs;
}

void BrushDabCache::end() {
  for (auto it = entries_.begin(); it != entries_.end();)
    it = it->second.used == update_ ? std::next(it) : entries_.erase(it);
}

}  // namespace ink
