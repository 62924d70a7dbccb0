#include "core/render/buffer_capacity.hpp"

#include <gtest/gtest.h>

namespace ink {
namespace {

TEST(BufferCapacity, FirstUploadAllocatesAtLeastTheMinimum) {
  const BufferCapacity c = bufferCapacityFor(10, 0, 1024);
  EXPECT_TRUE(c.reallocate);
  EXPECT_EQ(c.capacity, 1024u);
}

TEST(BufferCapacity, GrowsByHalfAgainWhenTheMeshOutgrowsIt) {
  const BufferCapacity c = bufferCapacityFor(4000, 3000, 1024);
  EXPECT_TRUE(c.reallocate);
  EXPECT_EQ(c.capacity, 6000u);
}

TEST(BufferCapacity, KeepsItsBufferWhileTheMeshFits) {
  for (std::size_t needed : {250'000u, 600'000u, 999'999u, 1'000'000u}) {
    const BufferCapacity c = bufferCapacityFor(needed, 1'000'000, 1024);
    EXPECT_FALSE(c.reallocate) << needed;
    EXPECT_EQ(c.capacity, 1'000'000u) << needed;
  }
}

TEST(BufferCapacity, ShrinksWhenTheMeshBecameFarSmaller) {
  // A 10,000-stroke sketch's buffer, then a 200-curve in-between on the paper.
  const BufferCapacity c = bufferCapacityFor(25'000, 1'900'000, 1024);
  EXPECT_TRUE(c.reallocate);
  EXPECT_EQ(c.capacity, 37'500u);
  // And it stays there while the in-between moves.
  EXPECT_FALSE(bufferCapacityFor(26'000, c.capacity, 1024).reallocate);
  EXPECT_FALSE(bufferCapacityFor(12'000, c.capacity, 1024).reallocate);
}

TEST(BufferCapacity, AnEmptyMeshKeepsOnlyTheMinimum) {
  const BufferCapacity c = bufferCapacityFor(0, 1'000'000, 1024);
  EXPECT_TRUE(c.reallocate);
  EXPECT_EQ(c.capacity, 1024u);
  EXPECT_FALSE(bufferCapacityFor(0, 1024, 1024).reallocate);
}

}  // namespace
}  // namespace ink
