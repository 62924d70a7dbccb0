// The studio's gaseous phenomena (docs/gas.md, "In the studio"): a new phenomenon ready for the
// pen, what the Gas panel shows of one (its settings as the file's "gas" object, its path parts,
// its particle count at the playhead and why it draws nothing when it does not), its settings,
// and drawing or clearing one of its path parts. Each edit is planned in
// core/commands/gas_edits and committed as one undo step.
#include <algorithm>

#include "core/commands/gas_edits.hpp"
#include "core/gas/gas_emission.hpp"
#include "core/gas/gas_particles.hpp"
#include "core/gas/gas_path.hpp"
#include "core/io/gas_settings.hpp"
#include "core/studio/studio.hpp"

namespace ink {

namespace {

/// The spec's part id of a role, or why the role is none.
Result<std::string> partOfRole(const GasSpec& g, std::string_view role) {
  if (role == "boundaryA") return g.boundaryA;
  if (role == "boundaryB") return g.boundaryB;
  if (role == "acceleration") return g.acceleration;
  return refuse("no path part \"" + std::string(role) + "\" (the parts: boundaryA, boundaryB, acceleration)");
}

const Part* partById(const DocumentModel& m, const std::string& id) {
  for (const Part& p : m.parts)
    if (p.id == id) return &p;
  return nullptr;
}

/// The first curve of part `id` in an in-between (its strokes carry the model's curve ids).
const Stroke* firstCurve(const DocumentModel& m, const std::string& id, const std::vector<Stroke>& drawing) {
  const Part* p = partById(m, id);
  if (!p || p->curveIds.empty()) return nullptr;
  for (const Stroke& s : drawing)
    if (s.id == p->curveIds.front()) return &s;
  return nullptr;
}

}  // namespace

Result<std::string> Studio::newPhenomenon() {
  Result<std::string> r = done(editor_.commitEdit(planNewPhenomenon(document())));
  if (!r) return r;
  (void)selectModel(r.value());
  if (const DocumentModel* m = model(r.value())) setCurrentPart(m->gas.boundaryA);
  // The phenomenon's origin, where its instance stands in the camera's field, at the paper's
  // centre: drawn around it, the path shows around the middle of the field.
  const View& v = view();
  (void)setView(v.widthCss / 2, v.heightCss / 2, v.zoom, v.rotation);
  return r;
}

std::vector<GasRuleInfo> Studio::gasRules() const {
  std::vector<GasRuleInfo> out;
  for (const GasNumber& n : gasNumbers(GasSpec{})) {
    const GasRule& r = *n.rule;
    double step = 1;
    for (int d = 0; d < r.decimals; ++d) step /= 10;
    out.push_back({std::string(r.field), r.physics, r.lo, r.hi, step, std::string(r.what)});
  }
  return out;
}

Result<GasInfo> Studio::gasInfo(const std::string& modelId) const {
  const DocumentModel* m = model(modelId);
  if (!m) return refuse("no model " + modelId);
  if (!m->gas.isGas) return refuse("model " + modelId + " is not a phenomenon");
  const GasSpec& g = m->gas;
  GasInfo info;
  info.id = m->id;
  info.name = m->name;
  info.settings = io::gasSettingsText(g);
  for (const auto& [role, id] : {std::pair{"boundaryA", &g.boundaryA}, std::pair{"boundaryB", &g.boundaryB},
                                 std::pair{"acceleration", &g.acceleration}}) {
    const Part* p = partById(*m, *id);
    info.parts.push_back({role, *id, p ? p->name : "", p ? int(p->curveIds.size()) : 0});
  }
  info.instances = int(std::count_if(document().scene.instances.begin(), document().scene.instances.end(),
                                     [&](const Instance& in) { return in.modelId == m->id; }));
  info.seconds = currentFrame() / std::max(1, document().timeline.fps);
  if (info.parts[0].curves == 0 || info.parts[1].curves == 0) {
    info.problem = "draw " + (info.parts[0].name.empty() ? std::string("Boundary A") : info.parts[0].name) + " and " +
                   (info.parts[1].name.empty() ? std::string("Boundary B") : info.parts[1].name) + " in an extreme";
    return info;
  }
  // The path at the model's sliders (the view and age the animator looks at it with).
  if (gasPathModel_ != m->id || gasPathRevision_ != documentRevision()) {
    gasPath_.build(*m);
    gasPathModel_ = m->id;
    gasPathRevision_ = documentRevision();
  }
  std::vector<Stroke> drawing;
  gasPath_.evaluateExtreme(sliders_.peek(*m), drawing);
  const Stroke* a = firstCurve(*m, g.boundaryA, drawing);
  const Stroke* b = firstCurve(*m, g.boundaryB, drawing);
  if (!a || !b) {
    info.problem = "draw Boundary A and Boundary B in an extreme";
    return info;
  }
  Result<GasPath> path = GasPath::make(*a, *b, firstCurve(*m, g.acceleration, drawing), g);
  if (!path) {
    info.problem = "the path: " + path.error();
    return info;
  }
  std::vector<GasParticle> particles;
  std::uint64_t alive = 0;
  particlesAt(g, path.value(), info.seconds, std::uint32_t(g.components.size()), std::uint32_t(g.speedlines.size()),
              std::uint32_t(g.afterPhysics.size()), particles, &alive);
  info.particles = int(particles.size());
  info.alive = double(alive);
  if (g.components.empty() && g.speedlines.empty())
    info.problem = "tick a component: a drawn model its particles are drawn with";
  else if (info.instances == 0)
    info.problem = "place an instance of it in the scene";
  return info;
}

Result<> Studio::setGasSettings(const std::string& modelId, std::string_view settings) {
  const DocumentModel* m = model(modelId);
  if (!m) return refuse("no model " + modelId);
  if (!m->gas.isGas) return refuse("model " + modelId + " is not a phenomenon");
  Result<GasSpec> after = io::readGasSettings(settings, m->gas);
  if (!after) return after.refusal();
  return done(editor_.commitEdit(planSetGasSpec(document(), modelId, std::move(after).value()))).withoutValue();
}

Result<> Studio::drawGasPart(const std::string& modelId, std::string_view role) {
  const DocumentModel* m = model(modelId);
  if (!m) return refuse("no model " + modelId);
  if (!m->gas.isGas) return refuse("model " + modelId + " is not a phenomenon");
  Result<std::string> part = partOfRole(m->gas, role);
  if (!part) return part.refusal();
  if (!partById(*m, part.value())) return refuse("the phenomenon has no " + std::string(role) + " part any more");
  if (selected_ != modelId || editor_.target().modelId != modelId) {
    if (Result<> r = selectModel(modelId); !r) return r;
  }
  playhead_.setCameraView(false);
  setCurrentPart(part.value());
  return {};
}

Result<> Studio::clearGasPart(const std::string& modelId, std::string_view role) {
  const DocumentModel* m = model(modelId);
  if (!m) return refuse("no model " + modelId);
  if (!m->gas.isGas) return refuse("model " + modelId + " is not a phenomenon");
  Result<std::string> part = partOfRole(m->gas, role);
  if (!part) return part.refusal();
  return done(editor_.commitEdit(planClearGasPart(document(), modelId, part.value()))).withoutValue();
}

}  // namespace ink
