#include "core/gas/stroke_slot.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace ink {
namespace {

// Whether `count` 4-byte words at a and b are equal, read with memcpy (a load each): an
// inlined compare, where wasm's memcmp is a library loop over bytes.
bool sameWords(const void* a, const void* b, std::size_t count) {
  const unsigned char* p = static_cast<const unsigned char*>(a);
  const unsigned char* q = static_cast<const unsigned char*>(b);
  std::uint32_t differ = 0;
  for (std::size_t i = 0; i < count; ++i) {
    std::uint32_t x, y;
    std::memcpy(&x, p + 4 * i, 4);
    std::memcpy(&y, q + 4 * i, 4);
    differ |= x ^ y;
  }
  return differ == 0;
}

// Values without pointers compared and copied by their bytes: equal bytes are equal values,
// and a copy by bytes (padding included) makes the next frame's comparison succeed.
template <class T>
void setBytesIfDifferent(const T& from, T& to) {
  static_assert(std::is_trivially_copyable_v<T> && sizeof(T) % 4 == 0);
  if (!sameWords(&from, &to, sizeof(T) / 4)) std::memcpy(&to, &from, sizeof(T));
}

// Strings (ids) compared inline: std::string's compare is a call into memcmp.
bool sameText(const std::string& a, const std::string& b) {
  const std::size_t n = a.size();
  if (n != b.size()) return false;
  const std::size_t words = n / 4;
  if (!sameWords(a.data(), b.data(), words)) return false;
  for (std::size_t i = 4 * words; i < n; ++i)
    if (a[i] != b[i]) return false;
  return true;
}

template <class T>
void setIfDifferent(const T& from, T& to) {
  if (!(to == from)) to = from;
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  static_assert(std::is_trivially_copyable_v<T> && sizeof(T) % 4 == 0);
  const std::size_t n = a.size();
  return n == b.size() && sameWords(a.data(), b.data(), n * sizeof(T) / 4);
}

// Out of line: the copy is the rare case, and inlined it would crowd the common one.
template <class T>
[[gnu::noinline]] void copyVector(const std::vector<T>& from, std::vector<T>& to) {
  to = from;
}

// Vectors of plain values compared by their bytes.
template <class T>
void setVectorIfDifferent(const std::vector<T>& from, std::vector<T>& to) {
  if (!sameBytes(from, to)) copyVector(from, to);
}

template <class T>
void emptyIfNot(std::vector<T>& v) {
  if (!v.empty()) v.clear();
}

void styleInto(const StrokeStyle& from, StrokePass pass, StrokeStyle& to) {
  Rgba color = from.color;
  if (pass == StrokePass::InteriorOnly) color.a = 0;
  setBytesIfDifferent(color, to.color);
  if (pass == StrokePass::OutlineOnly) {
    if (to.fill) to.fill.reset();
  } else {
    setBytesIfDifferent(from.fill, to.fill);
  }
  setBytesIfDifferent(from.pressure, to.pressure);
  setIfDifferent(from.brush, to.brush);  // holds the tip's id: a string
}

}  // namespace

StrokeLook lookOf(const Stroke& s) {
  StrokeLook look;
  look.splits = s.visible && s.closed && s.style.fill && s.style.brush.kind == BrushKind::Solid;
  look.bare = s.flow.empty() && s.flowWeights.empty() && s.flowRuns.empty() && s.lean.empty() &&
              s.paintDabs.empty();
  return look;
}

void placeStrokeInto(const Stroke& from, StrokeLook look, const DrawingTransform& place, StrokePass pass,
                     Stroke& to, const Vec2* placed) {
  if (!sameText(to.id, from.id)) to.id = from.id;
  setIfDifferent(from.device, to.device);
  setBytesIfDifferent(from.fit, to.fit);
  styleInto(from.style, pass, to.style);
  setIfDifferent(from.closed, to.closed);
  setIfDifferent(from.visible, to.visible);
  // Points and widths change with every placement. The transform's numbers are copied out
  // first: the compiler cannot know that the stores below leave them alone.
  const std::size_t n = from.path.points.size(), w = from.path.widths.size();
  if (placed) {
    to.path.points.assign(placed, placed + n);  // a copy: no zeroing first, as resize would
  } else {
    if (to.path.points.size() != n) to.path.points.resize(n);
    const Vec2 origin = place.origin, cs{place.c, place.s}, sc{-place.s, place.c};
    const Vec2* q = from.path.points.data();
    Vec2* outPoint = to.path.points.data();
    for (std::size_t k = 0; k < n; ++k) outPoint[k] = origin + (cs * q[k].x + sc * q[k].y);  // = place(q[k])
  }
  if (to.path.widths.size() != w) to.path.widths.resize(w);
  const float scale = place.widthScale * (pass == StrokePass::OutlineOnly ? 2.0f : 1.0f);
  const float* width = from.path.widths.data();
  float* outWidth = to.path.widths.data();
  for (std::size_t k = 0; k < w; ++k) outWidth[k] = width[k] * scale;
  setVectorIfDifferent(from.path.alphas, to.path.alphas);
  if (look.bare) {
    emptyIfNot(to.samples);
    emptyIfNot(to.flow);
    emptyIfNot(to.flowWeights);
    emptyIfNot(to.flowRuns);
    emptyIfNot(to.lean);
    emptyIfNot(to.paintDabs);
  } else {
    emptyIfNot(to.samples);  // a placed stroke keeps no samples (as placeDrawing)
    setVectorIfDifferent(from.flow, to.flow);
    setVectorIfDifferent(from.flowWeights, to.flowWeights);
    setVectorIfDifferent(from.flowRuns, to.flowRuns);
    setVectorIfDifferent(from.lean, to.lean);
    setVectorIfDifferent(from.paintDabs, to.paintDabs);
  }
}

}  // namespace ink
