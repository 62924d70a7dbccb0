#include "core/commands/extreme_ops.hpp"

#include <cmath>

#include "core/model/channel_values.hpp"
#include "core/stroke/samples_along.hpp"

namespace ink {

namespace {
std::optional<std::size_t> extremeAt(const Model& m, const std::vector<double>& coords,
                                     const std::string& except) {
  for (std::size_t i = 0; i < m.extremes.size(); ++i)
    if (m.extremes[i].id != except && sameChannelCoords(m.channels, m.extremes[i].coords, coords))
      return i;
  return std::nullopt;
}
}  // namespace

double channelDistance(const Model& m, const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (std::size_t c = 0; c < m.channels.size() && c < a.size() && c < b.size(); ++c) {
    const Channel& ch = m.channels[c];
    double d = std::abs(a[c] - b[c]);
    if (ch.periodic()) d = std::min(std::fmod(d, 360.0), 360.0 - std::fmod(d, 360.0));
    double range = ch.max - ch.min;
    d /= range > 0 ? range : 1.0;
    sum += d * d;
  }
  return std::sqrt(sum);
}

std::optional<std::size_t> nearestExtreme(const Model& m, const std::vector<double>& coords) {
  std::optional<std::size_t> best;
  double bestD = 0;
  for (std::size_t i = 0; i < m.extremes.size(); ++i) {
    double d = channelDistance(m, m.extremes[i].coords, coords);
    if (!best || d < bestD) best = i, bestD = d;
  }
  return best;
}

std::string normaliseCoords(const Model& m, std::vector<double>& coords) {
  if (coords.size() != m.channels.size())
    return "expected " + std::to_string(m.channels.size()) + " channel values, got " +
           std::to_string(coords.size());
  for (std::size_t c = 0; c < coords.size(); ++c) {
    const Channel& ch = m.channels[c];
    if (!std::isfinite(coords[c])) return "channel " + ch.name + " value is not a number";
    // On the file's grid, yaw wrapped after snapping (359.99996 is 360, which is 0), so the
    // coordinates are what a saved file gives back and the reader's rules can be checked here.
    if (ch.periodic()) {
      coords[c] = double(coordinateStep(ch, coords[c])) / kChannelGridScale;
    } else {
      coords[c] = snapChannelValue(coords[c]);
      if (coords[c] < ch.min || coords[c] > ch.max) return "channel " + ch.name + " value out of its range";
    }
  }
  return {};
}

StepsPlan planCreateExtreme(const Model& m, std::string id, std::vector<double> coords) {
  if (std::string err = normaliseCoords(m, coords); !err.empty()) return refuse(err);
  if (extremeAt(m, coords, {})) return refuse("an extreme already sits at these coordinates");
  if (m.extremeIndex(id)) return refuse("extreme id already used: " + id);
  Extreme e;
  if (auto n = nearestExtreme(m, coords)) e = m.extremes[*n];
  e.id = id;
  e.coords = std::move(coords);
  e.partCoords.clear();  // a new extreme is the whole model's, whatever it was copied from
  e.generated.reset();   // and the animator's: a copy of a generated version is no longer the generator's
  return ModelSteps{step::InsertExtreme{m.id, m.extremes.size(), std::move(e)}};
}

StepsPlan planInbetweenExtreme(const Model& m, std::string id, std::vector<double> coords, const ExpressionCache& cache) {
  if (m.extremes.empty()) return refuse("the model has no extremes to in-between: create one first");
  if (std::string err = normaliseCoords(m, coords); !err.empty()) return refuse(err);
  if (extremeAt(m, coords, {})) return refuse("an extreme already sits at these coordinates");
  if (m.extremeIndex(id)) return refuse("extreme id already used: " + id);
  Extreme e;
  e.id = std::move(id);
  cache.evaluateExtreme(coords, e.curves);
  // The pen's samples of the nearest whole-model extreme, carried onto each blended curve, so
  // the new extreme's curves can be oversketched and erased in part as drawn ones are.
  const Extreme* nearest = nullptr;
  double best = 0;
  for (const Extreme& x : m.extremes) {
    if (!x.partCoords.empty()) continue;
    const double d = channelDistance(m, x.coords, coords);
    if (!nearest || d < best) nearest = &x, best = d;
  }
  if (nearest)
    for (Stroke& c : e.curves)
      for (const Stroke& from : nearest->curves)
        if (from.id == c.id) c.samples = from.path == c.path ? from.samples : samplesAlong(from.samples, c.path);
  e.coords = std::move(coords);
  return ModelSteps{step::InsertExtreme{m.id, m.extremes.size(), std::move(e)}};
}

StepsPlan planMoveExtreme(const Model& m, const std::string& extremeId, std::vector<double> coords) {
  auto i = m.extremeIndex(extremeId);
  if (!i) return refuse("no extreme " + extremeId);
  if (std::string err = normaliseCoords(m, coords); !err.empty()) return refuse(err);
  if (extremeAt(m, coords, extremeId)) return refuse("an extreme already sits at these coordinates");
  if (m.extremes[*i].coords == coords) return ModelSteps{};
  return ModelSteps{step::SetCoords{m.id, extremeId, m.extremes[*i].coords, std::move(coords)}};
}

StepsPlan planDeleteExtreme(const Model& m, const std::string& extremeId) {
  auto i = m.extremeIndex(extremeId);
  if (!i) return refuse("no extreme " + extremeId);
  if (m.extremes.size() == 1) return refuse("a model keeps at least one extreme");
  return ModelSteps{step::RemoveExtreme{m.id, *i, m.extremes[*i]}};
}

}  // namespace ink
