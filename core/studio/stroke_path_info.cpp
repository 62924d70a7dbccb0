#include "core/studio/stroke_path_info.hpp"

namespace ink {

StrokePathInfo pathInfoOf(const Stroke& s) {
  const StrokePath& p = s.path;
  static_assert(sizeof(Vec2) == 2 * sizeof(double));
  return {s.id,
          std::span<const double>(reinterpret_cast<const double*>(p.points.data()), p.points.size() * 2),
          p.widths,
          p.alphas,
          s.style.color.a};
}

}  // namespace ink
