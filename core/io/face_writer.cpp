// Format 9: a channel's "parts", an extreme's "generated" mark and a model's "emotionGroups"
// (chapter 6), each left out when empty so a file without faces has the bytes of format 8.
#include <cinttypes>
#include <cstdio>

#include "core/io/file_quantities.hpp"
#include "core/io/load_limits.hpp"
#include "core/io/project_writer_parts.hpp"
#include "core/io/utf8.hpp"

namespace ink::io {

void writeChannelParts(TextOut& out, const std::vector<std::string>& partIds) {
  if (partIds.empty()) return;
  out.raw(",\"parts\":[");
  for (std::size_t i = 0; i < partIds.size(); ++i) {
    if (i) out.raw(",");
    out.string(partIds[i]);
  }
  out.raw("]");
}

void writeGenerated(TextOut& out, const std::optional<GeneratedExpression>& generated) {
  if (!generated) return;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016" PRIx64, generated->fingerprint);
  out.raw(",\"generated\":{\"channel\":");
  out.string(generated->channelId);
  out.raw(",\"fingerprint\":\"");
  out.raw(hex);
  out.raw("\"}");
}

void writeEmotionGroups(TextOut& out, const std::vector<EmotionGroup>& groups) {
  if (groups.empty()) return;
  out.raw(",\n\"emotionGroups\":[");
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (g) out.raw(",");
    out.raw("{\"id\":");
    out.string(groups[g].id);
    out.raw(",\"name\":");
    out.string(validUtf8Prefix(groups[g].name, kMaxNameBytes));
    out.raw(",\"members\":[");
    for (std::size_t k = 0; k < groups[g].members.size(); ++k) {
      if (k) out.raw(",");
      out.raw("{\"channel\":");
      out.string(groups[g].members[k].channelId);
      out.raw(",\"degree\":");
      out.quantity(groups[g].members[k].degree, kEmotionDegree);
      out.raw("}");
    }
    out.raw("]}");
  }
  out.raw("]");
}

}  // namespace ink::io
