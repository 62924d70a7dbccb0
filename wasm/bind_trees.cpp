// Trees (docs/trees.md, "In the project"): presets, adding a tree, what the Trees panel shows,
// rules, settings, seeds and the tree repository's roles. setTreeSettings takes any subset of
// {seed, depth, foliageOrder, trunkWidth, tipWidth, widthExponent, foliageScale, detail,
// windStrength, windDirection, windGusts, open: {name: value}}; the core checks every value.
#include <algorithm>

#include "wasm/bind.hpp"

namespace ink {

using emscripten::val;
using js::toJs;

namespace {

/// The settings object as the core's change: numbers by name, the seed as decimal text (or a
/// whole JS number), open values by name; an unknown name or a value of the wrong kind refused.
Result<TreeSettingsChange> settingsOf(const val& v) {
  if (v.isNull() || v.isUndefined() || v.isArray() || v.typeOf().as<std::string>() != "object")
    return refuse("the settings must be an object, not " + js::kindOf(v));
  TreeSettingsChange c;
  std::pair<const char*, std::optional<double>*> numbers[] = {
      {"depth", &c.depth},           {"foliageOrder", &c.foliageOrder}, {"trunkWidth", &c.trunkWidth},
      {"tipWidth", &c.tipWidth},     {"widthExponent", &c.widthExponent}, {"foliageScale", &c.foliageScale},
      {"detail", &c.detail},         {"windStrength", &c.windStrength}, {"windDirection", &c.windDirection},
      {"windGusts", &c.windGusts}};
  const val keys = val::global("Object").call<val>("keys", v);
  const int n = keys["length"].as<int>();
  for (int i = 0; i < n; ++i) {
    const std::string key = keys[i].as<std::string>();
    const val x = v[key];
    if (key == "seed") {
      if (x.isString()) c.seed = x.as<std::string>();
      else if (Result<double> d = js::fromJs<double>(x, "settings.seed"); d && d.value() >= 0 && d.value() < 9007199254740992.0 &&
                                                                        d.value() == std::floor(d.value()))
        c.seed = std::to_string(std::uint64_t(d.value()));
      else return refuse("settings.seed must be a whole number or its decimal text, not " + js::kindOf(x));
      continue;
    }
    if (key == "open") {
      if (x.isNull() || x.isArray() || x.typeOf().as<std::string>() != "object")
        return refuse("settings.open must be an object {name: value}, not " + js::kindOf(x));
      const val names = val::global("Object").call<val>("keys", x);
      for (int k = 0; k < names["length"].as<int>(); ++k) {
        const std::string name = names[k].as<std::string>();
        Result<double> d = js::fromJs<double>(x[name], "settings.open." + name);
        if (!d) return d.refusal();
        c.open.emplace_back(name, d.value());
      }
      continue;
    }
    auto at = std::find_if(std::begin(numbers), std::end(numbers), [&](const auto& p) { return key == p.first; });
    if (at == std::end(numbers))
      return refuse("no tree setting " + key +
                    " (the settings: seed, depth, foliageOrder, trunkWidth, tipWidth, widthExponent, foliageScale, "
                    "detail, windStrength, windDirection, windGusts, open)");
    Result<double> d = js::fromJs<double>(x, "settings." + key);
    if (!d) return d.refusal();
    *at->second = d.value();
  }
  return c;
}

}  // namespace

void bindTrees(StudioClass& c) {
  c.function("treePresets", +[](const Page& p) { return toJs(p.studio.treePresets()); })
      .function("addTree", +[](Page& p, std::string preset) { return toJs(p.studio.addTree(preset)); })
      .function("treeInfo", +[](const Page& p, std::string model) { return toJs(p.studio.treeInfo(model)); })
      .function("setTreeRules", +[](Page& p, std::string model, std::string text) {
        const TreeRulesOutcome r = p.studio.setTreeRules(model, text);
        return r.ok ? toJs(Result<>{}) : toJs(r);  // {ok: true}, or {ok: false, error, line, column}
      })
      .function("setTreeSettings", +[](Page& p, std::string model, val settings) {
        Result<TreeSettingsChange> change = settingsOf(settings);
        if (!change) return toJs(Result<>(change.refusal()));
        return toJs(p.studio.setTreeSettings(model, change.value()));
      })
      .function("newTreeSeed", +[](Page& p, std::string model) { return toJs(p.studio.newTreeSeed(model)); })
      .function("setTreeRole", +[](Page& p, std::string model, std::string role) {
        return toJs(p.studio.setTreeRole(model, role));
      })
      .function("treeRole", +[](const Page& p, std::string model) { return p.studio.treeRole(model); });
}

}  // namespace ink
