#include "core/deform/arc_pieces.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

double polylineLength(std::span<const Vec2> polyline) {
  double total = 0;
  for (std::size_t k = 1; k < polyline.size(); ++k) total += glm::distance(polyline[k - 1], polyline[k]);
  return total;
}

std::string strokeProblem(std::span<const Vec2> polyline, const std::string& what) {
  for (Vec2 p : polyline)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return "the " + what + " has a point that is not a finite number";
  bool distinct = std::any_of(polyline.begin(), polyline.end(), [&](Vec2 p) { return p != polyline.front(); });
  if (!distinct) return "the " + what + " needs at least two distinct points";
  double length = polylineLength(polyline);
  if (!(length > 0) || !std::isfinite(length)) return "the " + what + " has no length";
  return "";
}

std::vector<ArcPiece> cutIntoPieces(std::span<const Vec2> polyline, int count) {
  const double total = polylineLength(polyline);
  std::vector<ArcPiece> pieces(std::size_t(std::max(count, 1)));
  std::size_t vertex = 1;  // the next polyline vertex not yet passed
  double walked = 0;       // arc length up to polyline[vertex - 1]
  Vec2 cut = polyline.front();
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    ArcPiece& piece = pieces[k];
    piece.points.push_back(cut);
    const bool last = k + 1 == pieces.size();
    const double target = total * double(k + 1) / double(pieces.size());
    bool cutFound = false;
    while (vertex < polyline.size()) {
      const double step = glm::distance(polyline[vertex - 1], polyline[vertex]);
      if (!last && walked + step >= target) {
        double f = step > 0 ? std::clamp((target - walked) / step, 0.0, 1.0) : 0.0;
        cut = polyline[vertex - 1] + (polyline[vertex] - polyline[vertex - 1]) * f;
        cutFound = true;
        break;
      }
      walked += step;
      piece.points.push_back(polyline[vertex]);
      ++vertex;
    }
    if (!cutFound) cut = polyline.back();  // the last piece, or rounding left the target unreached
    if (piece.points.back() != cut || piece.points.size() == 1) piece.points.push_back(cut);
    piece.length = polylineLength(piece.points);
  }
  return pieces;
}

double distanceToPiece(const ArcPiece& piece, Vec2 p) {
  double best = glm::distance(p, piece.points.front());
  for (std::size_t k = 1; k < piece.points.size(); ++k) {
    Vec2 a = piece.points[k - 1], ab = piece.points[k] - a;
    double len2 = lengthSquared(ab);
    double f = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, glm::distance(p, a + ab * f));
  }
  return best;
}

}  // namespace ink
