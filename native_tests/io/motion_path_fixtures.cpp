#include "motion_path_fixtures.hpp"

#include "skeleton_fixtures.hpp"

namespace ink::test {

namespace {

void addMotionPath(Document& d) {
  const std::string id = d.scene.instances.at(0).id;
  for (const char* p : {"position.x", "position.y"}) {
    Track t{{id, p}, {}};
    Key a, b;
    a.frame = 0, a.value = 0, a.interpolation = KeyInterpolation::EaseInOut;
    b.frame = 12, b.value = p[9] == 'x' ? 200 : 0;
    t.keys = {a, b};
    std::erase_if(d.timeline.tracks, [&](const Track& old) { return old.target == t.target; });
    d.timeline.tracks.push_back(t);
  }
  MotionPath path;
  path.instance = id;
  path.drawn = {{0, 0}, {40, -60.5}, {100, -100}, {160, -60.25}, {200, 0}};
  path.curve = {{0, 0}, {0, -55.228}, {44.772, -100}, {100, -100}, {155.228, -100}, {200, -55.228}, {200, 0}};
  d.timeline.motionPaths.push_back(path);
}

}  // namespace

Document motionPathDocument() {
  Document d = tiltDocument();
  addMotionPath(d);
  return d;
}

Document formatSevenDocument() {
  Document d = groupLimitsDocument();
  addMotionPath(d);
  return d;
}

}  // namespace ink::test
