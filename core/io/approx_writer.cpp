// Saving format 11's approximate 3D models: a model's "approx" when it has objects, every number
// on the grid of its rule (core/approx/approx_checks.hpp), particles as parallel arrays (one
// number or three per particle), normals written unit, so what this writes the reader accepts.
#include <cmath>

#include "core/approx/approx_checks.hpp"
#include "core/io/project_writer_parts.hpp"
#include "core/io/utf8.hpp"
#include "core/io/load_limits.hpp"

namespace ink::io {

namespace {

constexpr Quantity quantityOf(const ApproxRule& r) { return {r.lo, r.hi, r.decimals}; }

void vec3(TextOut& out, const glm::dvec3& v, const ApproxRule& r) {
  out.raw("[");
  for (int k = 0; k < 3; ++k) {
    if (k) out.raw(",");
    out.quantity(v[k], quantityOf(r));
  }
  out.raw("]");
}

void transform(TextOut& out, const Transform3& t) {
  out.raw("{\"translate\":");
  vec3(out, t.translate, kApproxTranslate);
  out.raw(",\"rotate\":");
  vec3(out, t.rotate, kApproxRotate);
  out.raw(",\"scale\":");
  vec3(out, t.scale, kApproxScale);
  out.raw("}");
}

template <class F>
void column(TextOut& out, const char* key, const std::vector<SurfaceParticle>& ps, F&& each) {
  out.raw(key);
  out.raw("[");
  bool first = true;
  for (const SurfaceParticle& p : ps) each(p, first);
  out.raw("]");
}

void particles(TextOut& out, const std::vector<SurfaceParticle>& ps) {
  auto comma = [&](bool& first) {
    if (!first) out.raw(",");
    first = false;
  };
  column(out, "{\"object\":", ps, [&](const SurfaceParticle& p, bool& first) {
    comma(first);
    out.integer(p.object);
  });
  column(out, ",\"position\":", ps, [&](const SurfaceParticle& p, bool& first) {
    for (int k = 0; k < 3; ++k) comma(first), out.quantity(p.position[k], quantityOf(kApproxPosition));
  });
  column(out, ",\"normal\":", ps, [&](const SurfaceParticle& p, bool& first) {
    glm::dvec3 n{p.normal.x, p.normal.y, p.normal.z};
    const double length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (!(length > 1e-9) || !std::isfinite(length)) n = {0, 0, -1};
    else if (std::abs(length - 1) > kUnitNormalSlack) n /= length;  // unit already: its digits kept
    // A component rounded to zero on all three axes cannot happen for a unit vector (one is >= 0.57).
    for (int k = 0; k < 3; ++k) comma(first), out.quantity(n[k], quantityOf(kApproxNormal));
  });
  column(out, ",\"radius\":", ps, [&](const SurfaceParticle& p, bool& first) {
    comma(first);
    out.quantity(p.radius, quantityOf(kApproxRadius));
  });
  column(out, ",\"opacity\":", ps, [&](const SurfaceParticle& p, bool& first) {
    comma(first);
    out.quantity(p.opacity, quantityOf(kApproxOpacity));
  });
  column(out, ",\"angle\":", ps, [&](const SurfaceParticle& p, bool& first) {
    comma(first);
    out.quantity(p.angle, quantityOf(kApproxAngle));
  });
  out.raw("}");
}

}  // namespace

void writeApprox(TextOut& out, const DocumentModel& m) {
  const ApproxSpec& a = m.approx;
  if (a.empty()) return;
  out.raw(",\n\"approx\":{\"pivot\":");
  vec3(out, a.pivot, kApproxPivot);
  out.raw(",\"objects\":[");
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const ApproxObject& o = a.objects[i];
    out.raw(i ? ",\n" : "\n");
    out.raw("{\"id\":");
    out.string(o.id);
    out.raw(",\"name\":");
    out.string(validUtf8Prefix(o.name, kMaxNameBytes));
    out.raw(",\"shape\":\"");
    out.raw(toName(o.shape));
    out.raw("\",\"depth\":");
    out.quantity(o.depth, quantityOf(kApproxDepth));
    out.raw(",\"source\":");
    writeStroke(out, o.source);
    out.raw("}");
  }
  out.raw("],\n\"poses\":[");
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    const ApproxPose& p = a.poses[i];
    out.raw(i ? ",\n" : "\n");
    out.raw("{\"extreme\":");
    out.string(p.extremeId);
    out.raw(",\"model\":");
    transform(out, p.model);
    out.raw(",\"objects\":[");
    for (std::size_t k = 0; k < p.objects.size(); ++k) {
      if (k) out.raw(",");
      transform(out, p.objects[k]);
    }
    out.raw("]}");
  }
  out.raw("],\n\"paint\":[");
  for (std::size_t i = 0; i < a.paint.size(); ++i) {
    const PaintStroke& p = a.paint[i];
    out.raw(i ? ",\n" : "\n");
    out.raw("{\"id\":");
    out.string(p.id);
    out.raw(",\"primitive\":");
    out.string(p.primitive);
    out.raw(",\"style\":");
    writeStyle(out, p.style);
    out.raw(",\"particles\":");
    particles(out, p.particles);
    out.raw("}");
  }
  out.raw("],\n\"silhouettes\":[");
  for (std::size_t i = 0; i < a.silhouettes.size(); ++i) {
    const SilhouetteCurve& s = a.silhouettes[i];
    if (i) out.raw(",");
    out.raw("{\"object\":");
    out.string(s.objectId);
    out.raw(",\"rank\":");
    out.integer(s.rank);
    out.raw(",\"curve\":");
    out.string(s.curveId);
    out.raw("}");
  }
  out.raw("]}");
}

}  // namespace ink::io
