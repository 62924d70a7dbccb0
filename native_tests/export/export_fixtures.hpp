#pragma once
// Reading back what the exporters wrote: SVG elements and attributes by plain text search (the
// writer's own layout: one element a line, attributes in double quotes), bounds of path data.
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/anim/camera_output.hpp"
#include "core/geom/box.hpp"
#include "core/render/drawing_view.hpp"

namespace ink::test {

/// Every `<tag ...>` element's opening text, in order.
inline std::vector<std::string> elements(const std::string& svg, const std::string& tag) {
  std::vector<std::string> out;
  const std::string open = "<" + tag + " ";
  for (std::size_t at = svg.find(open); at != std::string::npos; at = svg.find(open, at + 1))
    out.push_back(svg.substr(at, svg.find('>', at) - at + 1));
  return out;
}

/// The value of attribute `name` in an element's text ("" when absent).
inline std::string attribute(const std::string& element, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = element.find(key);
  if (at == std::string::npos) return "";
  const std::size_t from = at + key.size();
  return element.substr(from, element.find('"', from) - from);
}

inline double number(const std::string& element, const std::string& name) {
  return std::strtod(attribute(element, name).c_str(), nullptr);
}

/// The points of path data made of M, L and Z with x y pairs.
inline std::vector<Vec2> pathPoints(const std::string& d) {
  std::vector<Vec2> out;
  std::vector<double> values;
  const char* c = d.c_str();
  while (*c) {
    if (*c == 'M' || *c == 'L' || *c == 'Z' || *c == ' ') {
      ++c;
      continue;
    }
    char* end = nullptr;
    values.push_back(std::strtod(c, &end));
    c = end;
  }
  for (std::size_t k = 0; k + 1 < values.size(); k += 2) out.push_back({values[k], values[k + 1]});
  return out;
}

inline Box boundsOf(const std::vector<Vec2>& points) {
  Box b;
  for (Vec2 p : points) b.add(p);
  return b;
}

/// Output px of a picture point, as the exporters place it.
inline Vec2 outputPx(const CameraOutput& o, Vec2 picture) { return (picture - outputField(o).lo) * outputScale(o); }

/// A drawing view of `strokes` on white paper.
inline DrawingView viewOf(std::span<const Stroke> strokes, std::span<const BrushTip> tips = {}) {
  DrawingView v;
  v.strokes = StrokeRuns(strokes);
  v.tips = tips;
  return v;
}

}  // namespace ink::test
