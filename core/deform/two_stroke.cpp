#include "core/deform/two_stroke.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/common.hpp>

#include "core/deform/arc_pieces.hpp"
#include "core/deform/piece_move.hpp"

namespace ink {

namespace {

std::string gridProblem(const FfdGrid& g) {
  auto cellsOk = [](int c) { return c >= 1 && c <= DeformSettings::kMaxCells; };
  if (!cellsOk(g.cellsX) || !cellsOk(g.cellsY) ||
      g.points.size() != std::size_t(g.cellsX + 1) * std::size_t(g.cellsY + 1))
    return "the deformation grid is malformed (lay it with restGrid)";
  auto finite = [](Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); };
  if (!finite(g.min) || !finite(g.max) || !std::all_of(g.points.begin(), g.points.end(), finite))
    return "the deformation grid has a point that is not a finite number";
  return "";
}

std::string lengthRatioProblem(double source, double deformation) {
  double ratio = std::max(source, deformation) / std::min(source, deformation);
  if (ratio <= kMaxStrokeLengthRatio) return "";
  char text[200];
  std::snprintf(text, sizeof text,
                "the deformation stroke is %.3g times %s than the source stroke (at most %g): draw the source "
                "stroke along the part to change and the deformation stroke about as long",
                ratio, deformation > source ? "longer" : "shorter", kMaxStrokeLengthRatio);
  return text;
}

// A lower bound of the distance from p to anything inside the box [lo, hi].
double distanceToBox(Vec2 p, Vec2 lo, Vec2 hi) { return glm::length(glm::max(glm::max(lo - p, p - hi), Vec2{0, 0})); }

}  // namespace

Result<FfdGrid> deformGrid(const FfdGrid& rest, std::span<const Vec2> source, std::span<const Vec2> deformation,
                            const DeformSettings& settings) {
  for (const std::string& why : {deformSettingsProblem(settings), gridProblem(rest), strokeProblem(source, "source stroke"),
                                 strokeProblem(deformation, "deformation stroke")})
    if (!why.empty()) return refuse(why);
  if (std::string why = lengthRatioProblem(polylineLength(source), polylineLength(deformation)); !why.empty())
    return refuse(why);

  std::vector<ArcPiece> from = cutIntoPieces(source, settings.segments);
  std::vector<ArcPiece> to = cutIntoPieces(deformation, settings.segments);
  std::vector<PieceMove> moves;
  std::vector<Vec2> boxLo, boxHi;  // each source piece's bounding box, to skip far pieces quickly
  for (std::size_t k = 0; k < from.size(); ++k) {
    moves.push_back(pieceMove(from[k].start(), from[k].end(), to[k].start(), to[k].end(), from[k].length));
    Vec2 lo = from[k].points.front(), hi = lo;
    for (Vec2 p : from[k].points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    boxLo.push_back(lo);
    boxHi.push_back(hi);
  }

  FfdGrid result = rest;
  for (Vec2& point : result.points) {
    // The nearest source piece (the first of equally near ones).
    double best = std::numeric_limits<double>::infinity();
    std::size_t nearest = 0;
    for (std::size_t k = 0; k < from.size(); ++k) {
      if (distanceToBox(point, boxLo[k], boxHi[k]) >= best) continue;
      double d = distanceToPiece(from[k], point);
      if (d < best) best = d, nearest = k;
    }
    if (settings.local && best > settings.reach) continue;
    point = moves[nearest].apply(point);
  }
  for (Vec2 p : result.points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      return refuse("the deformation would throw the grid out of range: draw the strokes closer in size");
  return result;
}

}  // namespace ink
