// Saving format 10's phenomena: a phenomenon model's "gas", every field written (the reader
// takes each as optional), numbers on the grids of their rules (core/gas/gas_checks.hpp), so
// what this writes the reader accepts; nothing for any other model.
#include <algorithm>

#include "core/doc/tree_in_project.hpp"
#include "core/gas/gas_checks.hpp"
#include "core/io/file_quantities.hpp"
#include "core/io/gas_settings.hpp"
#include "core/io/project_writer_parts.hpp"

namespace ink::io {

namespace {

constexpr Quantity quantityOf(const GasRule& r) { return {r.lo, r.hi, r.decimals}; }

void ids(TextOut& out, const char* key, const std::vector<std::string>& list) {
  out.raw(",\"");
  out.raw(key);
  out.raw("\":[");
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (i) out.raw(",");
    out.string(list[i]);
  }
  out.raw("]");
}

void number(TextOut& out, const GasRule& r, double v) {
  out.raw(",\"");
  out.raw(r.field);
  out.raw("\":");
  out.quantity(v, quantityOf(r));
}

}  // namespace

GasSpec gasOnFile(const GasSpec& g) {
  if (!g.isGas) return GasSpec{};
  GasSpec out = g;
  for (const GasNumber& n : gasNumbers(g)) {
    const double v = onGrid(n.value, quantityOf(*n.rule));
    const GasRule* r = n.rule;
    if (r == &kGasRate) out.rate = v;
    else if (r == &kGasCount) out.count = int(v);
    else if (r == &kGasStart) out.startSeconds = v;
    else if (r == &kGasStop) out.stopSeconds = v;
    else if (r == &kGasSpeed) out.speed = v;
    else if (r == &kGasAccelerationHeight) out.accelerationHeight = v;
    else if (r == &kGasDepthScale) out.depthScale = v;
    else if (r == &kGasSpeedDeviation) out.speedDeviation = v;
    else if (r == &kGasOrientationDeviation) out.orientationDeviation = v;
    else if (r == &kGasMassDeviation) out.massDeviation = v;
    else if (r == &kGasMassInfluence) out.massInfluence = v;
    else if (r == &kGasSize) out.size = v;
    else if (r == &kGasSpeedlineShare) out.speedlineShare = v;
    else if (r == &kGasBucketDepth) out.bucketDepth = v;
    else if (r == &kGasGravity) out.physics.gravity = v;
    else if (r == &kGasGroundY) out.physics.groundY = v;
    else if (r == &kGasBounce) out.physics.bounce = v;
    else if (r == &kGasFriction) out.physics.friction = v;
    else if (r == &kGasPhysicsSeconds) out.physics.seconds = v;
  }
  // The reader refuses a stop before the start: such a spec emits nothing, as a stop at the start.
  if (out.stopSeconds >= 0 && out.stopSeconds < out.startSeconds) out.stopSeconds = out.startSeconds;
  return out;
}

void writeGasObject(TextOut& out, const GasSpec& spec) {
  const GasSpec g = gasOnFile(spec);
  out.raw("{\"boundaryA\":");
  out.string(g.boundaryA);
  out.raw(",\"boundaryB\":");
  out.string(g.boundaryB);
  out.raw(",\"acceleration\":");
  out.string(g.acceleration);
  out.raw(",\"emission\":");
  out.string(toName(g.emission));
  number(out, kGasRate, g.rate);
  out.raw(",\"count\":");
  out.integer(g.count);
  out.raw(",\"replaceFinished\":");
  out.raw(g.replaceFinished ? "true" : "false");
  number(out, kGasStart, g.startSeconds);
  number(out, kGasStop, g.stopSeconds);
  number(out, kGasSpeed, g.speed);
  number(out, kGasAccelerationHeight, g.accelerationHeight);
  number(out, kGasDepthScale, g.depthScale);
  number(out, kGasSpeedDeviation, g.speedDeviation);
  number(out, kGasOrientationDeviation, g.orientationDeviation);
  number(out, kGasMassDeviation, g.massDeviation);
  number(out, kGasMassInfluence, g.massInfluence);
  number(out, kGasSize, g.size);
  out.raw(",\"alignToFlow\":");
  out.raw(g.alignToFlow ? "true" : "false");
  ids(out, "components", g.components);
  ids(out, "speedlines", g.speedlines);
  number(out, kGasSpeedlineShare, g.speedlineShare);
  ids(out, "afterPhysics", g.afterPhysics);
  out.raw(",\"outlines\":");
  out.string(toName(g.outlines));
  number(out, kGasBucketDepth, g.bucketDepth);
  out.raw(",\"seed\":");
  out.string(seedText(g.seed));
  out.raw(",\n\"physics\":{\"enabled\":");
  out.raw(g.physics.enabled ? "true" : "false");
  number(out, kGasGravity, g.physics.gravity);
  number(out, kGasGroundY, g.physics.groundY);
  number(out, kGasBounce, g.physics.bounce);
  number(out, kGasFriction, g.physics.friction);
  number(out, kGasPhysicsSeconds, g.physics.seconds);
  out.raw("}}");
}

void writeGas(TextOut& out, const DocumentModel& m) {
  if (!m.gas.isGas) return;
  out.raw(",\n\"gas\":");
  writeGasObject(out, m.gas);
}

std::string gasSettingsText(const GasSpec& spec) {
  GasSpec gas = spec;
  gas.isGas = true;
  TextOut out;
  writeGasObject(out, gas);
  return out.take();
}

}  // namespace ink::io
