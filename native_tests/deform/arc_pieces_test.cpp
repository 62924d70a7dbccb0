#include "core/deform/arc_pieces.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace ink {

TEST(ArcPieces, a_stroke_is_cut_into_pieces_of_equal_arc_length) {
  // An L shape with uneven sampling: 30 px along x in three samples, then 90 px up in one.
  std::vector<Vec2> stroke{{0, 0}, {5, 0}, {30, 0}, {30, 0}, {30, 90}};
  for (int n : {1, 2, 3, 7, 64}) {
    std::vector<ArcPiece> pieces = cutIntoPieces(stroke, n);
    ASSERT_EQ(pieces.size(), std::size_t(n));
    EXPECT_EQ(pieces.front().start(), stroke.front());
    EXPECT_EQ(pieces.back().end(), stroke.back());
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      EXPECT_NEAR(pieces[k].length, 120.0 / n, 1e-9) << n << " " << k;
      if (k > 0) EXPECT_EQ(pieces[k].start(), pieces[k - 1].end());
    }
  }
}

TEST(ArcPieces, a_piece_keeps_the_corners_it_passes) {
  std::vector<Vec2> stroke{{0, 0}, {30, 0}, {30, 90}};
  std::vector<ArcPiece> pieces = cutIntoPieces(stroke, 2);  // cuts at 60 px: (30, 30)
  EXPECT_EQ(pieces[0].points, (std::vector<Vec2>{{0, 0}, {30, 0}, {30, 30}}));
  EXPECT_EQ(pieces[1].points, (std::vector<Vec2>{{30, 30}, {30, 90}}));
}

TEST(ArcPieces, distance_to_a_piece_is_to_its_nearest_segment) {
  ArcPiece piece{{{0, 0}, {10, 0}, {10, 10}}, 20};
  EXPECT_DOUBLE_EQ(distanceToPiece(piece, {5, -3}), 3);
  EXPECT_DOUBLE_EQ(distanceToPiece(piece, {14, 5}), 4);
  EXPECT_DOUBLE_EQ(distanceToPiece(piece, {-3, -4}), 5);
}

TEST(ArcPieces, unusable_strokes_are_named_with_the_reason) {
  const double nan = std::nan(""), inf = INFINITY;
  EXPECT_EQ(strokeProblem(std::vector<Vec2>{{0, 0}, {1, 1}}, "source stroke"), "");
  EXPECT_NE(strokeProblem(std::vector<Vec2>{}, "source stroke").find("two distinct points"), std::string::npos);
  EXPECT_NE(strokeProblem(std::vector<Vec2>{{3, 4}}, "source stroke").find("two distinct points"), std::string::npos);
  EXPECT_NE(strokeProblem(std::vector<Vec2>{{3, 4}, {3, 4}, {3, 4}}, "x").find("two distinct points"), std::string::npos);
  EXPECT_NE(strokeProblem(std::vector<Vec2>{{0, 0}, {nan, 1}}, "x").find("finite"), std::string::npos);
  EXPECT_NE(strokeProblem(std::vector<Vec2>{{0, 0}, {1, inf}}, "x").find("finite"), std::string::npos);
  // Finite points whose distance overflows have no usable length.
  EXPECT_NE(strokeProblem(std::vector<Vec2>{{-1e308, 0}, {1e308, 0}}, "x").find("no length"), std::string::npos);
  EXPECT_NE(strokeProblem(std::vector<Vec2>{{3, 4}}, "deformation stroke").find("deformation stroke"), std::string::npos);
}

}  // namespace ink
