#include "core/model/inbetween.hpp"

#include "core/model/inbetween_cache.hpp"

namespace ink {

Blend surroundingExtremes(const Model& model, const std::vector<double>& coords) {
  Surroundings s;
  s.build(model);
  return s.linear(coords);
}

std::vector<Stroke> inbetween(const Model& model, const std::vector<double>& coords) {
  InbetweenCache cache;
  cache.build(model);
  std::vector<Stroke> out;
  cache.evaluate(coords, out);
  return out;
}

}  // namespace ink
