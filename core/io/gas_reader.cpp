// Format 10: a phenomenon model's "gas" (docs/file-format.md, "Gaseous phenomena"). Every
// field is optional and takes GasSpec's default; each number is read against its rule of
// core/gas/gas_checks.hpp (the rule set the commands use), so a bad one is refused with its
// path. Part and component references are checked once every model is read (a component may
// come later in the file): checkPhenomena.
#include "core/doc/tree_in_project.hpp"
#include "core/gas/gas_checks.hpp"
#include "core/io/gas_settings.hpp"
#include "core/io/project_reader.hpp"

namespace ink::io {

namespace {
constexpr Quantity quantityOf(const GasRule& r) { return {r.lo, r.hi, r.decimals}; }
}  // namespace

bool ProjectReader::readGas(GasSpec& out) {
  static constexpr std::string_view kNames[] = {
      "boundaryA",      "boundaryB",         "acceleration",   "emission",           "rate",
      "count",          "replaceFinished",   "startSeconds",   "stopSeconds",        "speed",
      "accelerationHeight", "depthScale",    "speedDeviation", "orientationDeviation", "massDeviation",
      "massInfluence",  "size",              "alignToFlow",    "components",         "speedlines",
      "speedlineShare", "afterPhysics",      "outlines",       "bucketDepth",        "seed",
      "physics"};
  if (!expectKind(JsonKind::Object, "a gas object {boundaryA, boundaryB, acceleration, emission, ...}")) return false;
  out.isGas = true;
  std::uint32_t seen = 0;
  std::int64_t n = 0;
  auto ids = [&](std::vector<std::string>& list) {
    list.clear();
    return readList(kMaxGasComponents, "components", "an array of model ids", [&](std::size_t) {
      list.emplace_back();
      return readIdText(list.back());
    });
  };
  auto onField = [&](int field) {
    switch (field) {
      // A part id, or "" for none yet.
      case 0: return readText(out.boundaryA, kMaxIdBytes);
      case 1: return readText(out.boundaryB, kMaxIdBytes);
      case 2: return readText(out.acceleration, kMaxIdBytes);
      case 3: {
        static constexpr GasEmission kEmissions[] = {GasEmission::Rate, GasEmission::Count};
        return readName(out.emission, kEmissions);
      }
      case 4: return readScalar(out.rate, quantityOf(kGasRate));
      case 5: return readInteger(n, std::int64_t(kGasCount.lo), std::int64_t(kGasCount.hi)) && (out.count = int(n), true);
      case 6: return readBool(out.replaceFinished);
      case 7: return readScalar(out.startSeconds, quantityOf(kGasStart));
      case 8: return readScalar(out.stopSeconds, quantityOf(kGasStop));
      case 9: return readScalar(out.speed, quantityOf(kGasSpeed));
      case 10: return readScalar(out.accelerationHeight, quantityOf(kGasAccelerationHeight));
      case 11: return readScalar(out.depthScale, quantityOf(kGasDepthScale));
      case 12: return readScalar(out.speedDeviation, quantityOf(kGasSpeedDeviation));
      case 13: return readScalar(out.orientationDeviation, quantityOf(kGasOrientationDeviation));
      case 14: return readScalar(out.massDeviation, quantityOf(kGasMassDeviation));
      case 15: return readScalar(out.massInfluence, quantityOf(kGasMassInfluence));
      case 16: return readScalar(out.size, quantityOf(kGasSize));
      case 17: return readBool(out.alignToFlow);
      case 18: return ids(out.components);
      case 19: return ids(out.speedlines);
      case 20: return readScalar(out.speedlineShare, quantityOf(kGasSpeedlineShare));
      case 21: return ids(out.afterPhysics);
      case 22: {
        static constexpr GasOutlines kOutlines[] = {GasOutlines::Each, GasOutlines::Common};
        return readName(out.outlines, kOutlines);
      }
      case 23: return readScalar(out.bucketDepth, quantityOf(kGasBucketDepth));
      case 24: {
        std::string text;
        if (!readText(text, 40)) return false;
        Result<std::uint64_t> seed = seedOfText(text);
        if (!seed) return fail(seed.error());
        out.seed = seed.value();
        return true;
      }
      default: return readGasPhysics(out.physics);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  if (std::optional<GasProblem> p = checkGasNumbers(out)) return failGas(*p);
  return true;
}

bool ProjectReader::failGas(const GasProblem& p) {
  std::optional<Scope> group, field, index;  // left in reverse order
  if (!p.group.empty()) group.emplace(*this, p.group);
  field.emplace(*this, p.field);
  if (p.index) index.emplace(*this, *p.index);
  return fail(p.why);
}

Result<GasSpec> ProjectReader::readGasSettings(GasSpec base) {
  auto refused = [&]() -> Result<GasSpec> { return ink::refuse(error_.empty() ? "the settings could not be read" : error_); };
  if (in_.peek() == JsonKind::End) return fail("the settings are empty"), refused();
  if (!readGas(base)) return refused();
  if (!in_.atEnd()) return fail("text after the settings object"), refused();
  return base;
}

bool ProjectReader::readGasPhysics(GasPhysics& out) {
  static constexpr std::string_view kNames[] = {"enabled", "gravity", "groundY", "bounce", "friction", "seconds"};
  if (!expectKind(JsonKind::Object, "an object {enabled, gravity, groundY, bounce, friction, seconds}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readBool(out.enabled);
      case 1: return readScalar(out.gravity, quantityOf(kGasGravity));
      case 2: return readScalar(out.groundY, quantityOf(kGasGroundY));
      case 3: return readScalar(out.bounce, quantityOf(kGasBounce));
      case 4: return readScalar(out.friction, quantityOf(kGasFriction));
      default: return readScalar(out.seconds, quantityOf(kGasPhysicsSeconds));
    }
  };
  return readFields(kNames, seen, onField);
}

bool ProjectReader::checkPhenomena(const Document& doc) {
  Scope list(*this, "models");
  for (std::size_t mi = 0; mi < doc.models.size(); ++mi) {
    const DocumentModel& m = doc.models[mi];
    if (!m.gas.isGas) continue;
    Scope model(*this, mi), gas(*this, "gas");
    std::vector<std::string> parts;
    for (const Part& p : m.parts) parts.push_back(p.id);
    auto statusOf = [&](const std::string& id) {
      if (id == m.id) return GasComponentStatus::Itself;
      for (const DocumentModel& other : doc.models) {
        if (other.id != id) continue;
        if (other.gas.isGas) return GasComponentStatus::Phenomenon;
        if (other.tree.isTree) return GasComponentStatus::Tree;
        return GasComponentStatus::Ordinary;
      }
      return GasComponentStatus::Missing;
    };
    if (std::optional<GasProblem> p = checkGasReferences(m.gas, parts, statusOf)) return failGas(*p);
  }
  return true;
}

Result<GasSpec> readGasSettings(std::string_view text, const GasSpec& base) {
  const LoadLimits limits;
  if (text.size() > 1'000'000) return refuse("the settings text is longer than 1,000,000 bytes");
  ProjectReader reader(text, limits, projectMigrations());
  return reader.readGasSettings(base);
}

}  // namespace ink::io
