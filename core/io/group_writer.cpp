// Saving format 3's point groups (the sketch layer's and each model's) and the deformation
// settings.
#include <algorithm>

#include "core/io/file_quantities.hpp"
#include "core/io/project_writer_parts.hpp"

namespace ink::io {

void writeGroups(TextOut& out, const std::vector<PointGroup>& drawn, const std::vector<Stroke>& curves) {
  // On the grid (the name made valid, span ends in order), spans on missing curves left out.
  const std::vector<PointGroup> groups = groupsOnFile(drawn, curves);
  out.raw("[");
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const PointGroup& g = groups[i];
    out.raw(i ? ",\n" : "\n");
    out.raw("{\"id\":");
    out.string(g.id);
    out.raw(",\"name\":");
    out.string(g.name);
    out.raw(",\"spans\":[");
    for (std::size_t k = 0; k < g.spans.size(); ++k) {
      if (k) out.raw(",");
      out.raw("{\"curve\":");
      out.string(g.spans[k].curveId);
      out.raw(",\"from\":");
      out.quantity(g.spans[k].from, kArcPlace);
      out.raw(",\"to\":");
      out.quantity(g.spans[k].to, kArcPlace);
      out.raw("}");
    }
    out.raw("]");
    if (!g.parentId.empty()) {  // a root has none
      out.raw(",\"parent\":");
      out.string(g.parentId);
    }
    out.raw(",\"anchor\":[");
    out.quantity(g.anchor.x, kPosition);
    out.raw(",");
    out.quantity(g.anchor.y, kPosition);
    out.raw("]");
    if (!(g.limits == GroupLimits{})) writeGroupLimits(out, g.limits);  // format 7
    out.raw("}");
  }
  out.raw(groups.empty() ? "]" : "\n]");
}

void writeDeform(TextOut& out, const DeformSettings& deform) {
  const DeformSettings d = onGrid(deform);
  out.raw("{\"cellsX\":");
  out.integer(d.cellsX);
  out.raw(",\"cellsY\":");
  out.integer(d.cellsY);
  out.raw(",\"segments\":");
  out.integer(d.segments);
  out.raw(",\"local\":");
  out.raw(d.local ? "true" : "false");
  out.raw(",\"reach\":");
  out.quantity(d.reach, kReach);
  out.raw("}");
}

}  // namespace ink::io
