#include "core/doc/tree_keyable.hpp"

#include <algorithm>
#include <cmath>

#include "core/anim/track_property.hpp"

namespace ink {

namespace {
constexpr TreeProperty kTreeProperties[] = {
    {"tree:detail", 0, 2},
    {"tree:wind.strength", 0, 90},
    {"tree:wind.direction", -1e6, 1e6},
    {"tree:wind.gusts", 0, 10},
};

double valueOr(const Instance& instance, const TreeProperty& p, double rest) {
  const double* v = instanceValue(instance, p.name);
  if (!v || !std::isfinite(*v)) return rest;
  return std::clamp(*v, p.lo, p.hi);
}
}  // namespace

std::span<const TreeProperty> treeProperties() { return kTreeProperties; }

const TreeProperty* treeProperty(std::string_view name) {
  for (const TreeProperty& p : kTreeProperties)
    if (p.name == name) return &p;
  return nullptr;
}

std::optional<double> treeRestValue(const TreeSpec& spec, std::string_view name) {
  if (name == kTreeProperties[0].name) return double(int(spec.detail));
  if (name == kTreeProperties[1].name) return spec.wind.strength;
  if (name == kTreeProperties[2].name) return spec.wind.direction;
  if (name == kTreeProperties[3].name) return spec.wind.gusts;
  return std::nullopt;
}

FoliageDetail detailOfValue(double value, FoliageDetail rest) {
  if (!std::isfinite(value)) return rest;
  return FoliageDetail(int(std::lround(std::clamp(value, 0.0, 2.0))));
}

TreeLook treeLookOf(const Instance& instance, const TreeSpec& spec) {
  TreeLook look;
  look.detail = detailOfValue(valueOr(instance, kTreeProperties[0], double(int(spec.detail))), spec.detail);
  look.wind.strength = valueOr(instance, kTreeProperties[1], spec.wind.strength);
  look.wind.direction = valueOr(instance, kTreeProperties[2], spec.wind.direction);
  look.wind.gusts = valueOr(instance, kTreeProperties[3], spec.wind.gusts);
  return look;
}

}  // namespace ink
