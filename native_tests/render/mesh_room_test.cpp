// The two ways of writing a stroke's mesh (core/render/mesh_room.hpp) give the same arrays:
// wasm's, into room made at the end, and the native one, through MeshWriter's appends. Only
// the wasm suites run the first as MeshRoom, so it is held to the second here.
#include "core/render/mesh_room.hpp"

#include <cstring>
#include <random>

#include <gtest/gtest.h>

namespace ink {
namespace {

// A stroke's worth of writes chosen by `seed`: room asked for in pieces (sometimes less than
// is then written in one piece, as a trapezoid sweep's estimate can be), vertices of both
// kinds, copies on the other side, triangles and quads over what is there.
template <class Room>
void writeStroke(MeshWriter& out, unsigned seed, bool over = false) {
  std::mt19937 rng(seed);
  Room room(out, over);
  room.reserve(4, 6);
  std::vector<std::uint32_t> made;
  for (int piece = 0; piece < 40; ++piece) {
    const std::size_t v = 1 + rng() % 6;
    room.ensure(v, 6 * v);
    for (std::size_t k = 0; k < v; ++k) {
      const Vec2 at{double(rng() % 1000) / 7, double(rng() % 1000) / 9};
      const std::uint32_t rgba = rng();
      if (made.empty() || rng() % 3) {
        const bool edge = rng() % 2;
        const float halfWidth = float(rng() % 9), side = rng() % 2 ? 1.0f : -1.0f;
        made.push_back(edge ? room.edgeVertex(at, {0.5, -0.25}, rgba, halfWidth, side) : room.vertex(at, rgba));
      } else {
        const std::uint32_t from = made[rng() % made.size()];
        made.push_back(room.copyOnSide(from, -room.sideOf(from)));
      }
    }
    for (std::size_t k = 0; k < v; ++k) {
      std::uint32_t c[4];
      for (std::uint32_t& x : c) x = made[rng() % made.size()];
      if (rng() % 2) room.triangle(c[0], c[1], c[2]);
      else room.quad(c[0], c[1], c[2], c[3]);
    }
  }
  room.close();
}

bool sameVertices(const std::vector<InkVertex>& a, const std::vector<InkVertex>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(InkVertex)) == 0;
}

TEST(MeshRoom, writing_into_room_gives_the_arrays_the_appends_give) {
  for (unsigned seed = 1; seed <= 50; ++seed) {
    // After some mesh already there (a stroke appended to others), with a base for splicing.
    std::vector<InkVertex> va(seed % 7, InkVertex{1, 2, 3, 4, 5, 6, 7}), vb = va;
    std::vector<std::uint32_t> ia(seed % 5, 9u), ib = ia;
    MeshWriter a{va, ia, 1000 + seed}, b{vb, ib, 1000 + seed};
    writeStroke<DirectMeshRoom>(a, seed);
    writeStroke<AppendingMeshRoom>(b, seed);
    ASSERT_TRUE(sameVertices(va, vb)) << "seed " << seed;
    ASSERT_EQ(ia, ib) << "seed " << seed;
    // A second stroke after the first, into the same arrays.
    writeStroke<DirectMeshRoom>(a, seed + 100);
    writeStroke<AppendingMeshRoom>(b, seed + 100);
    ASSERT_TRUE(sameVertices(va, vb)) << "seed " << seed << ", second stroke";
    ASSERT_EQ(ia, ib) << "seed " << seed << ", second stroke";
  }
}

TEST(MeshRoom, a_room_over_an_earlier_mesh_gives_the_arrays_emptied_and_appended) {
  for (unsigned seed = 1; seed <= 50; ++seed) {
    // Over a longer earlier mesh, a shorter one, and none (the live stroke's, frame by frame).
    for (std::size_t had : {0u, 7u, 400u}) {
      std::vector<InkVertex> va(had, InkVertex{1, 2, 3, 4, 5, 6, 7}), vb = va;
      std::vector<std::uint32_t> ia(3 * had, 9u), ib = ia;
      MeshWriter a{va, ia, 0}, b{vb, ib, 0};
      writeStroke<DirectMeshRoom>(a, seed, true);
      writeStroke<AppendingMeshRoom>(b, seed, true);
      ASSERT_TRUE(sameVertices(va, vb)) << "seed " << seed << ", over " << had;
      ASSERT_EQ(ia, ib) << "seed " << seed << ", over " << had;
      vb.clear();
      ib.clear();
      writeStroke<AppendingMeshRoom>(b, seed);
      ASSERT_TRUE(sameVertices(va, vb)) << "seed " << seed << ", over " << had << ", appended";
      ASSERT_EQ(ia, ib) << "seed " << seed << ", over " << had << ", appended";
    }
  }
}

TEST(MeshRoom, a_room_closed_early_or_never_written_leaves_the_arrays_exact) {
  std::vector<InkVertex> v(3, InkVertex{});
  std::vector<std::uint32_t> i(6, 0u);
  MeshWriter out{v, i, 0};
  {
    DirectMeshRoom room(out);
    room.ensure(100, 300);
  }
  EXPECT_EQ(v.size(), 3u);
  EXPECT_EQ(i.size(), 6u);
  {
    DirectMeshRoom room(out);
    room.ensure(2, 3);
    const std::uint32_t a = room.vertex({1, 1}, 1);
    const std::uint32_t b = room.vertex({2, 2}, 2);
    room.triangle(a, b, 0);
    room.close();
    room.close();  // a second close changes nothing
  }
  EXPECT_EQ(v.size(), 5u);
  EXPECT_EQ(i.size(), 9u);
  EXPECT_EQ(i[6], 3u);
  EXPECT_EQ(i[7], 4u);
}

}  // namespace
}  // namespace ink
