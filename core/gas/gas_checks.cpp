#include "core/gas/gas_checks.hpp"

#include <cmath>

#include "core/base/number_text.hpp"

namespace ink {

std::string GasProblem::path() const {
  std::string out = group.empty() ? std::string(field) : std::string(group) + "." + std::string(field);
  if (index) out += "[" + std::to_string(*index) + "]";
  return out;
}

std::vector<GasNumber> gasNumbers(const GasSpec& s) {
  return {{&kGasRate, s.rate},
          {&kGasCount, double(s.count)},
          {&kGasStart, s.startSeconds},
          {&kGasStop, s.stopSeconds},
          {&kGasSpeed, s.speed},
          {&kGasAccelerationHeight, s.accelerationHeight},
          {&kGasDepthScale, s.depthScale},
          {&kGasSpeedDeviation, s.speedDeviation},
          {&kGasOrientationDeviation, s.orientationDeviation},
          {&kGasMassDeviation, s.massDeviation},
          {&kGasMassInfluence, s.massInfluence},
          {&kGasSize, s.size},
          {&kGasSpeedlineShare, s.speedlineShare},
          {&kGasBucketDepth, s.bucketDepth},
          {&kGasGravity, s.physics.gravity},
          {&kGasGroundY, s.physics.groundY},
          {&kGasBounce, s.physics.bounce},
          {&kGasFriction, s.physics.friction},
          {&kGasPhysicsSeconds, s.physics.seconds}};
}

std::string outsideGasRule(double v, const GasRule& r) {
  if (!std::isfinite(v)) return std::string(r.what) + " must be a finite number";
  if (v < r.lo || v > r.hi)
    return std::string(r.what) + " must be from " + numberText(r.lo) + " to " + numberText(r.hi) + ", not " + numberText(v);
  if (r.decimals == 0 && v != std::floor(v)) return std::string(r.what) + " is a whole number, not " + numberText(v);
  return {};
}

std::optional<GasProblem> checkGasNumbers(const GasSpec& spec) {
  for (const GasNumber& n : gasNumbers(spec))
    if (std::string why = outsideGasRule(n.value, *n.rule); !why.empty()) return GasProblem{n.rule->physics ? "physics" : "", n.rule->field, std::nullopt, why};
  if (spec.stopSeconds >= 0 && spec.stopSeconds < spec.startSeconds)
    return GasProblem{"", "stopSeconds", std::nullopt, "the stop (" + numberText(spec.stopSeconds) + " s) is before the start (" +
                                         numberText(spec.startSeconds) + " s); -1 never stops"};
  return std::nullopt;
}

std::optional<GasProblem> checkGasReferences(const GasSpec& spec, const std::vector<std::string>& partIds,
                                             const std::function<GasComponentStatus(const std::string&)>& statusOf) {
  const std::pair<std::string_view, const std::string*> parts[] = {
      {"boundaryA", &spec.boundaryA}, {"boundaryB", &spec.boundaryB}, {"acceleration", &spec.acceleration}};
  for (const auto& [field, id] : parts) {
    if (id->empty()) continue;
    bool found = false;
    for (const std::string& p : partIds) found |= p == *id;
    if (!found) return GasProblem{"", field, std::nullopt, "the phenomenon has no part " + *id};
  }
  const std::pair<std::string_view, const std::vector<std::string>*> lists[] = {
      {"components", &spec.components}, {"speedlines", &spec.speedlines}, {"afterPhysics", &spec.afterPhysics}};
  for (const auto& entry : lists) {
    const std::string_view field = entry.first;  // not a structured binding: the lambda below captures it (clang 14)
    const std::vector<std::string>* list = entry.second;
    if (list->size() > kMaxGasComponents)
      return GasProblem{"", field, std::nullopt, "more than " + std::to_string(kMaxGasComponents) + " components (the limit)"};
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string& id = (*list)[i];
      auto at = [&](std::string why) { return GasProblem{"", field, i, std::move(why)}; };
      for (std::size_t k = 0; k < i; ++k)
        if ((*list)[k] == id) return at("model " + id + " is listed twice");
      switch (statusOf(id)) {
        case GasComponentStatus::Ordinary: break;
        case GasComponentStatus::Missing: return at("no model " + id);
        case GasComponentStatus::Phenomenon:
          return at("model " + id + " is a phenomenon; a component is an ordinary drawn model");
        case GasComponentStatus::Tree:
          return at("model " + id + " is a tree; a component is an ordinary drawn model");
        case GasComponentStatus::Itself:
          return at("a phenomenon cannot be its own component");
      }
    }
  }
  return std::nullopt;
}

std::string_view toName(GasEmission e) { return e == GasEmission::Count ? "count" : "rate"; }
std::string_view toName(GasOutlines o) { return o == GasOutlines::Each ? "each" : "common"; }

}  // namespace ink
