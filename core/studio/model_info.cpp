#include "core/studio/model_info.hpp"

#include "core/doc/tree_in_project.hpp"
#include "core/face/expression_fingerprint.hpp"
#include "core/model/channel_names.hpp"

namespace ink {

std::vector<ModelSummary> modelList(const Document& doc) {
  std::vector<ModelSummary> out;
  out.reserve(doc.models.size());
  for (const DocumentModel& m : doc.models) out.push_back({m.id, m.name, m.tree.isTree, std::string(toName(m.treeRole)), m.gas.isGas});
  return out;
}

ModelInfo infoOf(const DocumentModel& m) {
  ModelInfo info{m.id,     m.name,   std::string(toName(m.blend)), {}, {}, {}, m.groups, infoOf(m.skeleton),
                 m.tree.isTree, std::string(toName(m.treeRole)), m.emotionGroups};
  for (const Channel& c : m.channels)
    info.channels.push_back({c.id, c.name, std::string(toName(c.kind)), c.min, c.max, c.defaultValue, c.partIds});
  for (const Part& p : m.parts) info.parts.push_back({p.id, p.name, p.curveIds});
  for (const Extreme& e : m.extremes) {
    ExtremeInfo x{e.id, e.coords, int(e.curves.size()), {}, false};
    if (e.generated) {
      x.generated = e.generated->channelId;
      const auto c = m.channelIndex(e.generated->channelId);
      x.edited = !c || e.generated->fingerprint != expressionFingerprint(m, e, m.channels[*c].partIds);
    }
    info.extremes.push_back(std::move(x));
  }
  return info;
}

const DocumentModel* modelOfExtreme(const Document& doc, const std::string& extremeId) {
  for (const DocumentModel& m : doc.models)
    if (m.extremeIndex(extremeId)) return &m;
  return nullptr;
}

}  // namespace ink
