// Format 11: a model's approximate 3D objects, "approx" (docs/file-format.md, "Approximate 3D
// models"). Each number is read against its rule of core/approx/approx_checks.hpp (the rule set
// the commands use); the references (poses' extremes, primitives, silhouette curves) are checked
// once the whole model is read (its extremes may come later in the file): checkModelApprox.
#include <cmath>
#include <deque>

#include "core/approx/approx_checks.hpp"
#include "core/io/project_reader.hpp"

namespace ink::io {

namespace {
constexpr Quantity quantityOf(const ApproxRule& r) { return {r.lo, r.hi, r.decimals}; }
}  // namespace

bool ProjectReader::readApprox(ApproxSpec& out) {
  static constexpr std::string_view kNames[] = {"pivot", "objects", "poses", "paint", "silhouettes"};
  if (!expectKind(JsonKind::Object, "an approx object {pivot, objects, poses, paint, silhouettes}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readVec3(out.pivot, quantityOf(kApproxPivot));
      case 1:
        return readList(kMaxApproxObjects, "objects", "an array of objects", [&](std::size_t) {
          out.objects.emplace_back();
          return readApproxObject(out.objects.back());
        });
      case 2:
        return readList(limits_.maxExtremesPerModel, "poses", "an array of poses", [&](std::size_t) {
          out.poses.emplace_back();
          return readApproxPose(out.poses.back());
        });
      case 3:
        return readList(kMaxPaintStrokes, "paint strokes", "an array of paint strokes", [&](std::size_t) {
          out.paint.emplace_back();
          return readPaintStroke(out.paint.back());
        });
      default:
        return readList(kMaxSilhouetteCurves, "silhouette curves", "an array of silhouette curves", [&](std::size_t) {
          out.silhouettes.emplace_back();
          return readSilhouetteCurve(out.silhouettes.back());
        });
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  if (!(seen & 2u) || out.objects.empty()) return missing("objects");
  return true;
}

bool ProjectReader::readApproxObject(ApproxObject& out) {
  static constexpr std::string_view kNames[] = {"id", "name", "shape", "depth", "source"};
  if (!expectKind(JsonKind::Object, "an object {id, name, shape, depth, source}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(out.id);
      case 1: return readText(out.name, kMaxNameBytes);
      case 2: {
        static constexpr ApproxShape kShapes[] = {ApproxShape::Auto, ApproxShape::Ellipsoid, ApproxShape::Inflated};
        return readName(out.shape, kShapes);
      }
      case 3: return readScalar(out.depth, quantityOf(kApproxDepth));
      default: {
        IdIndex ids;
        if (!countStroke()) return false;
        return readStroke(out.source, 0, ids, "source");
      }
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  if (!(seen & 1u)) return missing("id");
  if (!(seen & (1u << 4))) return missing("source");
  return true;
}

bool ProjectReader::readTransform3(Transform3& out) {
  static constexpr std::string_view kNames[] = {"translate", "rotate", "scale"};
  if (!expectKind(JsonKind::Object, "a transform {translate, rotate, scale}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readVec3(out.translate, quantityOf(kApproxTranslate));
      case 1: return readVec3(out.rotate, quantityOf(kApproxRotate));
      default: return readVec3(out.scale, quantityOf(kApproxScale));
    }
  };
  return readFields(kNames, seen, onField);
}

bool ProjectReader::readApproxPose(ApproxPose& out) {
  static constexpr std::string_view kNames[] = {"extreme", "model", "objects"};
  if (!expectKind(JsonKind::Object, "a pose {extreme, model, objects}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(out.extremeId);
      case 1: return readTransform3(out.model);
      default:
        return readList(kMaxApproxObjects, "object transforms", "an array of transforms", [&](std::size_t) {
          out.objects.emplace_back();
          return readTransform3(out.objects.back());
        });
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  return (seen & 1u) || missing("extreme");
}

bool ProjectReader::readPaintStroke(PaintStroke& out) {
  static constexpr std::string_view kNames[] = {"id", "primitive", "style", "particles"};
  if (!expectKind(JsonKind::Object, "a paint stroke {id, primitive, style, particles}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(out.id);
      case 1: return readText(out.primitive, kMaxIdBytes);
      case 2: return readStyle(out.style);
      default: return readParticles(out.particles);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  if (!(seen & 1u)) return missing("id");
  return (seen & (1u << 3)) || missing("particles");
}

bool ProjectReader::readParticles(std::vector<SurfaceParticle>& out) {
  static constexpr std::string_view kNames[] = {"object", "position", "normal", "radius", "opacity", "angle"};
  if (!expectKind(JsonKind::Object, "an object of particle arrays {object, position, normal, radius, opacity, angle}"))
    return false;
  std::vector<double> columns[6];
  static constexpr std::size_t kPer[] = {1, 3, 3, 1, 1, 1};
  const Quantity quantities[] = {{0, double(kMaxApproxObjects - 1), 0}, quantityOf(kApproxPosition),
                                 quantityOf(kApproxNormal),           quantityOf(kApproxRadius),
                                 quantityOf(kApproxOpacity),          quantityOf(kApproxAngle)};
  std::uint32_t seen = 0;
  auto onField = [&](int f) {
    return readNumbers(columns[f], quantities[f], kMaxApproxParticles * kPer[f], "particle values");
  };
  if (!readFields(kNames, seen, onField)) return false;
  for (int f = 0; f < 6; ++f)
    if (!(seen & (1u << f))) return missing(kNames[f].data());
  const std::size_t count = columns[0].size();
  for (int f = 1; f < 6; ++f)
    if (columns[f].size() != count * kPer[f]) {
      Scope s(*this, kNames[f]);
      return fail("expected " + std::to_string(count * kPer[f]) + " numbers (" + std::to_string(kPer[f]) +
                  " per particle, " + std::to_string(count) + " particles), got " + std::to_string(columns[f].size()));
    }
  out.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    SurfaceParticle& p = out[i];
    if (columns[0][i] != std::floor(columns[0][i])) {
      Scope s(*this, "object");
      return failAt(i, "an object index is a whole number, not " + shownNumber(columns[0][i]));
    }
    p.object = std::uint32_t(columns[0][i]);
    glm::dvec3 n{columns[2][i * 3], columns[2][i * 3 + 1], columns[2][i * 3 + 2]};
    const double length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (!(length > 1e-9)) {
      Scope s(*this, "normal");
      return failAt(i * 3, "particle " + std::to_string(i) + "'s normal is zero");
    }
    // Renormalised when not unit to the file's rounding (a unit normal written on the grid is
    // kept as it is, so saving what was read writes the very same digits).
    if (std::abs(length - 1) > kUnitNormalSlack) n /= length;
    for (int k = 0; k < 3; ++k) {
      p.position[k] = float(columns[1][i * 3 + k]);
      p.normal[k] = float(n[k]);
    }
    p.radius = float(columns[3][i]);
    p.opacity = float(columns[4][i]);
    p.angle = float(columns[5][i]);
  }
  return true;
}

bool ProjectReader::readSilhouetteCurve(SilhouetteCurve& out) {
  static constexpr std::string_view kNames[] = {"object", "rank", "curve"};
  if (!expectKind(JsonKind::Object, "a silhouette curve {object, rank, curve}")) return false;
  std::uint32_t seen = 0;
  std::int64_t rank = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readIdText(out.objectId);
      case 1: return readInteger(rank, 0, 1'000'000) && (out.rank = std::uint32_t(rank), true);
      default: return readIdText(out.curveId);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  for (int f = 0; f < 3; ++f)
    if (!(seen & (1u << f))) return missing(kNames[f].data());
  return true;
}

bool ProjectReader::checkModelApprox(const DocumentModel& m) {
  if (m.approx.empty()) return true;
  Scope approx(*this, "approx");
  if (m.gas.isGas || m.tree.isTree) return fail("a tree or a phenomenon cannot hold approximate 3D objects");
  std::optional<ApproxProblem> p = checkApprox(m.approx, m);
  if (!p) return true;
  std::deque<Scope> scopes;  // the problem's path below "approx"
  for (const ApproxPathStep& s : p->at) {
    if (s.key.empty()) scopes.emplace_back(*this, s.index);
    else scopes.emplace_back(*this, s.key);
  }
  return fail(p->why);
}

}  // namespace ink::io
