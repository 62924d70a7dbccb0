// Saving format 3's brushes: a stroke's brush (only when it is not the solid line, so plain
// drawings stay as small as before), its airbrush flow, and the embedded tips as base64.
#include <algorithm>

#include "core/io/base64.hpp"
#include "core/io/brush_names.hpp"
#include "core/io/file_quantities.hpp"
#include "core/io/load_limits.hpp"
#include "core/io/project_writer_parts.hpp"
#include "core/io/utf8.hpp"

namespace ink::io {

void writeBrush(TextOut& out, const BrushStyle& brush) {
  const BrushStyle b = onGrid(brush);
  if (b == BrushStyle{}) return;
  out.raw(",\"brush\":{\"kind\":\"");
  out.raw(toName(b.kind));
  out.raw("\",\"softness\":");
  out.quantity(b.softness, kSoftness);
  out.raw(",\"spacing\":");
  out.quantity(b.spacing, kSpacing);
  out.raw(",\"flowRate\":");
  out.quantity(b.flowRate, kFlowRate);
  out.raw(",\"jitter\":");
  out.quantity(b.jitter, kJitter);
  out.raw(",\"seed\":");
  out.integer(std::int64_t(b.seed));
  if (!b.tipId.empty()) {
    out.raw(",\"tip\":");
    out.string(b.tipId);
  }
  if (b.tiltTurns) out.raw(",\"tiltTurns\":true");
  if (b.tiltStretch > 0) {
    out.raw(",\"tiltStretch\":");
    out.quantity(b.tiltStretch, kTiltStretch);
  }
  out.raw("}");
}

void writeLean(TextOut& out, const std::vector<float>& lean) {
  if (lean.size() < 4) return;
  out.raw(",\"lean\":[");
  for (std::size_t i = 0; i + 1 < lean.size(); i += 2) {
    if (i) out.raw(",");
    out.quantity(lean[i], kLean);
    out.raw(",");
    out.quantity(lean[i + 1], kLean);
  }
  out.raw("]");
}

void writeFlow(TextOut& out, const std::vector<float>& flow) {
  if (flow.empty()) return;
  std::vector<std::int64_t> steps;
  steps.reserve(flow.size());
  for (float f : flow) steps.push_back(gridSteps(double(f), kArcPlace));
  // In order, as the reader requires, even if an edit left them unsorted.
  if (!std::is_sorted(steps.begin(), steps.end())) std::sort(steps.begin(), steps.end());
  char* p = out.room(steps.size() * (TextOut::kMaxNumberChars + 1) + 10);
  const char kField[] = ",\"flow\":[";
  p = std::copy(kField, kField + sizeof kField - 1, p);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (i) *p++ = ',';
    p = TextOut::writeGrid(p, steps[i], kArcPlace.decimals);
  }
  *p++ = ']';
  out.advance(p);
}

void writeTips(TextOut& out, const std::vector<BrushTip>& tips) {
  out.raw("[");
  for (std::size_t i = 0; i < tips.size(); ++i) {
    out.raw(i ? ",\n" : "\n");
    out.raw("{\"id\":");
    out.string(tips[i].id);
    out.raw(",\"name\":");
    out.string(validUtf8Prefix(tips[i].name, kMaxNameBytes));
    out.raw(",\"png\":\"");
    out.raw(toBase64(tips[i].png));  // the alphabet needs no escaping
    out.raw("\"}");
  }
  out.raw(tips.empty() ? "]" : "\n]");
}

}  // namespace ink::io
