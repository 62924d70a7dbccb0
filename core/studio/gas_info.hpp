#pragma once
// The project's gaseous phenomena as the Gas panel shows them (docs/gas.md, "In the studio"):
// plain values built from the document. The settings cross as the very "gas" object of the
// project file, so the panel edits by the file's field names.
#include <string>
#include <vector>

#include "core/base/fields.hpp"

namespace ink {

/// One of the phenomenon's path parts: `role` "boundaryA", "boundaryB" or "acceleration".
struct GasPartInfo {
  std::string role, partId, name;
  int curves = 0;  // curves drawn in it (the first one is used)
  static constexpr auto fields() {
    return std::tuple{field("role", &GasPartInfo::role), field("partId", &GasPartInfo::partId),
                      field("name", &GasPartInfo::name), field("curves", &GasPartInfo::curves)};
  }
  bool operator==(const GasPartInfo&) const = default;
};

/// The accepted range of a number of the settings (core/gas/gas_checks.hpp): the field `name`
/// (JS: "field") within "physics" when `physics`; `step` the file's grid.
struct GasRuleInfo {
  std::string name;
  bool physics = false;
  double lo = 0, hi = 0, step = 0;
  std::string what;
  static constexpr auto fields() {
    return std::tuple{field("field", &GasRuleInfo::name), field("physics", &GasRuleInfo::physics),
                      field("lo", &GasRuleInfo::lo),       field("hi", &GasRuleInfo::hi),
                      field("step", &GasRuleInfo::step),   field("what", &GasRuleInfo::what)};
  }
  bool operator==(const GasRuleInfo&) const = default;
};

struct GasInfo {
  std::string id, name;
  std::string settings;          // the "gas" object as the file holds it (JSON text)
  std::vector<GasPartInfo> parts;
  int instances = 0;             // instances of it in the scene
  double seconds = 0;            // the playhead's time the count is for
  int particles = 0;             // alive then, along the path at the model's sliders (view, age)
  double alive = 0;              // alive before the bound of 100,000 (more than particles: cut)
  std::string problem;           // why it draws nothing ("" when it draws)
  static constexpr auto fields() {
    return std::tuple{field("id", &GasInfo::id),
                      field("name", &GasInfo::name),
                      field("settings", &GasInfo::settings),
                      field("parts", &GasInfo::parts),
                      field("instances", &GasInfo::instances),
                      field("seconds", &GasInfo::seconds),
                      field("particles", &GasInfo::particles),
                      field("alive", &GasInfo::alive),
                      field("problem", &GasInfo::problem)};
  }
  bool operator==(const GasInfo&) const = default;
};

}  // namespace ink
