#include "core/group/group_property.hpp"

namespace ink {

std::string groupProperty(std::string_view groupId) { return kGroupPropertyPrefix + std::string(groupId); }

std::string_view groupOfProperty(std::string_view name) {
  const std::string_view prefix = kGroupPropertyPrefix;
  return name.size() > prefix.size() && name.starts_with(prefix) ? name.substr(prefix.size()) : std::string_view();
}

void groupAnglesOf(const std::vector<std::pair<std::string, double>>& values, GroupAngles& out) {
  std::size_t n = 0;
  for (const auto& [name, value] : values) {
    const std::string_view id = groupOfProperty(name);
    if (id.empty()) continue;
    if (n == out.size()) out.emplace_back();
    out[n].first.assign(id);
    out[n].second = value;
    ++n;
  }
  out.resize(n);
}

std::vector<std::string> groupKeyableProperties(const std::vector<PointGroup>& groups) {
  std::vector<std::string> names;
  for (const PointGroup& g : groups) names.push_back(groupProperty(g.id));
  return names;
}

}  // namespace ink
