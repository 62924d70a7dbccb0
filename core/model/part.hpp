#pragma once
// A part of a model (head, nose, left eye, ...): a named group of curves. Membership is the
// same in every extreme; the drawing order of parts and curves is per extreme.
#include <string>
#include <vector>

namespace ink {

struct Part {
  std::string id;
  std::string name;
  std::vector<std::string> curveIds;  // the curves (stroke ids) that belong to this part
  bool operator==(const Part&) const = default;
};

}  // namespace ink
