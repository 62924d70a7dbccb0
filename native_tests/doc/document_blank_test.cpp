#include <gtest/gtest.h>

#include "core/doc/document.hpp"

namespace ink {
namespace {

TEST(DocumentBlank, ANewDocumentIsBlankWhateverItsIdCounter) {
  Document d;
  EXPECT_TRUE(isBlank(d));
  d.nextId = 42;  // ids handed out and their strokes undone: nothing left to lose
  EXPECT_TRUE(isBlank(d));
}

TEST(DocumentBlank, AnythingTheAnimatorMadeIsWork) {
  auto changed = [](auto change) {
    Document d;
    change(d);
    return !isBlank(d);
  };
  EXPECT_TRUE(changed([](Document& d) { d.strokes.emplace_back(); }));
  EXPECT_TRUE(changed([](Document& d) { d.models.emplace_back(); }));
  EXPECT_TRUE(changed([](Document& d) { d.scene.instances.emplace_back(); }));
  EXPECT_TRUE(changed([](Document& d) { d.timeline.fps = d.timeline.fps + 1; }));
  EXPECT_TRUE(changed([](Document& d) { d.groups.emplace_back(); }));
  EXPECT_TRUE(changed([](Document& d) { d.tips.emplace_back(); }));
  EXPECT_TRUE(changed([](Document& d) { d.paper = Rgba{0, 0, 0, 1}; }));
  EXPECT_TRUE(changed([](Document& d) { d.name = "shot 12"; }));
}

}  // namespace
}  // namespace ink
