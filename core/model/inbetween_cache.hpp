#pragma once
// Everything about a model that does not depend on the query, computed once: the surrounding
// extremes' structure (grid or triangulation) and every curve refined to a common segment
// structure across the extremes. The caller rebuilds it when the model changes (e.g. on a new
// document revision); evaluate() then only blends.
#include <string>
#include <vector>

#include "core/model/surrounding.hpp"

namespace ink {

class InbetweenCache {
 public:
  void build(const Model& model);
  /// The in-between drawing at `coords` (one value per channel; missing or NaN values are the
  /// channel's default), back to front, written into `out` reusing its memory.
  void evaluate(const std::vector<double>& coords, std::vector<Stroke>& out) const;
  Blend blend(const std::vector<double>& coords) const { return surroundings_.linear(coords); }
  const Surroundings& surroundings() const { return surroundings_; }
  std::size_t curveCount() const { return curves_.size(); }

 private:
  struct Version {
    bool present = false;  // the curve exists in this extreme (always, in a valid model)
    bool visible = false;
    bool closed = false;
    Device device = Device::Pen;
    FitSettings fit;
    StrokeStyle style;
    StrokePath path;  // refined to the curve's common structure
  };
  struct Curve {
    std::string id;
    std::vector<Version> versions;  // one per extreme
  };
  bool fill(const Curve& curve, const std::vector<ExtremeWeight>& linear,
            const std::vector<ExtremeWeight>& shape, std::size_t nearest, Stroke& out) const;

  Surroundings surroundings_;
  bool smooth_ = false;
  std::vector<Curve> curves_;
  std::vector<std::vector<std::size_t>> order_;  // per extreme: curve indices, back to front
};

}  // namespace ink
