// Every refusal of the studio is a value with a message, and changes nothing: the saved project,
// its revision and what the paper shows stay as they were.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "native_tests/studio/studio_script.hpp"

namespace ink {
namespace {

struct RefusalCase {
  const char* what;
  std::function<Result<>(Studio&, const test::TwoExtremes&, const std::string& instance)> call;
  const char* says;  // a piece of the message
};

template <class T>
Result<> plain(Result<T> r) {
  if (!r) return r.refusal();
  return {};
}

const std::vector<RefusalCase>& refusals() {
  static const std::vector<RefusalCase> list = {
      {"an unknown tool", [](Studio& s, auto&, auto&) { return s.setTool("brush"); }, "the tool is 'pen', 'eraser'"},
      {"an unknown eraser", [](Studio& s, auto&, auto&) { return s.setEraser("half", 10); }, "'whole' or 'partial'"},
      {"an eraser of no size", [](Studio& s, auto&, auto&) { return s.setEraser("whole", 0); }, "radius"},
      {"a NaN colour", [](Studio& s, auto&, auto&) { return s.setBrushColour(NAN, 0, 0, 1); }, "between 0 and 1"},
      {"widths the wrong way", [](Studio& s, auto&, auto&) { return s.setWidthRange(8, 2); }, "at most the largest"},
      {"a negative width", [](Studio& s, auto&, auto&) { return s.setWidthRange(-1, 2); }, "between 0 and"},
      {"a gamma of 0", [](Studio& s, auto&, auto&) { return s.setPressure(true, 0); }, "gamma"},
      {"a stabiliser of 2", [](Studio& s, auto&, auto&) { return s.setStabiliser(2); }, "stabiliser"},
      {"a tolerance of 0", [](Studio& s, auto&, auto&) { return s.setTolerance(0); }, "tolerance"},
      {"an opacity of 2", [](Studio& s, auto&, auto&) { return s.setBrushOpacity(2); }, "opacity"},
      {"an unknown brush", [](Studio& s, auto&, auto&) { return s.setBrushStyle({"crayon", 0, 0.25, 20, 0, ""}); },
       "'solid', 'paint' or 'air'"},
      {"a spacing of 20",
       [](Studio& s, auto&, auto&) { return s.setBrushStyle({"paint", 0, 20, 20, 0, ""}); },
       "spacing is between 0.005 and 10 of the diameter"},
      {"an unknown tip", [](Studio& s, auto&, auto&) { return s.setBrushStyle({"paint", 0, 0.25, 20, 0, "t77"}); },
       "no brush tip 't77'"},
      {"an unknown quality", [](Studio& s, auto&, auto&) { return s.setRenderQuality("ultra"); }, "'high'"},
      {"an unknown model", [](Studio& s, auto&, auto&) { return s.selectModel("m999"); }, "no model m999"},
      {"an unknown channel", [](Studio& s, auto&, auto&) { return s.setChannel("smile", 3); }, "no channel smile"},
      {"a NaN slider", [](Studio& s, auto&, auto&) { return s.setChannel("yaw", NAN); }, "number"},
      {"an extreme where one is", [](Studio& s, auto&, auto&) { return plain(s.createExtreme()); },
       "an extreme already sits at these coordinates"},
      {"an unknown extreme", [](Studio& s, auto&, auto&) { return s.editExtreme("e999"); }, "no extreme e999"},
      {"an unknown blend", [](Studio& s, auto& t, auto&) { return s.setModelBlend(t.model, "cubic"); },
       "'linear' or 'smooth', not 'cubic'"},
      {"a fractional position", [](Studio& s, auto&, auto&) { return s.moveCurve("s1", 1.5); }, "whole number"},
      {"a negative position", [](Studio& s, auto&, auto&) { return s.movePart("p1", -1); }, "whole number"},
      {"an unknown interpolation",
       [](Studio& s, auto&, auto&) { return s.setKey("camera", "zoom", 3, 2, "tbc", 0, 0, 0); },
       "'hold', 'linear', 'ease' or 'tcb', not 'tbc'"},
      {"an unknown property", [](Studio& s, auto&, auto& i) { return s.setProperty(i, "wobble", 1); },
       "unknown property"},
      {"a NaN property", [](Studio& s, auto&, auto& i) { return s.setProperty(i, "yaw", NAN); }, "number"},
      {"a zoom of 0", [](Studio& s, auto&, auto&) { return s.setProperty("camera", "zoom", 0); }, "zoom"},
      {"a half frame rate", [](Studio& s, auto&, auto&) { return s.setFps(24.5); }, "frame rate"},
      {"an unknown pick shape", [](Studio& s, auto&, auto&) { return s.setPickShape("circle"); },
       "'lasso' or 'box', not 'circle'"},
      {"a pivot with nothing picked", [](Studio& s, auto&, auto&) { return s.setPointPivot(1, 2); }, "nothing is picked"},
      {"fractional lattice cells",
       [](Studio& s, auto&, auto&) { return s.setDeformSettings(2.5, 8, 8, true, 80); }, "whole numbers"},
      {"an unknown override", [](Studio& s, auto& t, auto&) {
         return plain(s.addOrderOverride(t.model, "behind", "", "", "", "", 0, 1));
       }, "'extremeOrder' or 'inFront'"},
      {"an IK chain of 0", [](Studio& s, auto&, auto&) { return s.setIkChainLength(0); }, "whole number of bones"},
      {"a NaN pose", [](Studio& s, auto&, auto& i) { return s.poseBone(i, "b1", NAN, 0, 0); }, "finite"},
      {"a pose instance that is not there", [](Studio& s, auto&, auto&) { return s.setPoseInstance("i77"); },
       "no instance i77"},
      {"weights not in threes",
       [](Studio& s, auto& t, auto&) { return s.setBindingWeights(t.model, "p1", "", "b1", {0, 1}); }, "threes"},
      {"a bone with a NaN tail",
       [](Studio& s, auto& t, auto&) { return plain(s.addBone(t.model, "", 0, 0, NAN, 0, "arm")); }, "finite"},
      {"an unknown tip's PNG", [](Studio& s, auto&, auto&) { return plain(s.brushTipPng("t5")); }, "no brush tip t5"},
      {"a tip that is not a PNG", [](Studio& s, auto&, auto&) { return plain(s.addBrushTip("x", "GIF89a")); }, "PNG"},
      {"a model's groups of no model", [](Studio& s, auto&, auto&) { return plain(s.modelGroups("m42")); }, "no model"},
  };
  return list;
}

}  // namespace

TEST(StudioRefusals, every_refusal_says_why_and_changes_nothing) {
  for (const RefusalCase& r : refusals()) {
    Studio s;
    test::TwoExtremes t = test::makeTwoExtremes(s);
    const std::string instance = s.addInstance("").value();
    (void)s.setChannel("yaw", 90);  // onto the side extreme
    s.frame();
    const std::string before = s.saveProject();
    const std::uint64_t revision = s.documentRevision();
    const StudioSnapshot before_ = s.snapshot();
    Result<> got = r.call(s, t, instance);
    EXPECT_FALSE(got.ok()) << r.what;
    EXPECT_FALSE(got.error().empty()) << r.what;
    EXPECT_NE(got.error().find(r.says), std::string::npos) << r.what << ": " << got.error();
    EXPECT_EQ(s.saveProject(), before) << r.what;
    EXPECT_EQ(s.documentRevision(), revision) << r.what;
    // Nothing a panel shows moved: the tools, the selection, the playhead.
    const StudioSnapshot& after = s.snapshot();
    EXPECT_EQ(after.tools.value, before_.tools.value) << r.what;
    EXPECT_EQ(after.selection.value, before_.selection.value) << r.what;
    EXPECT_EQ(after.playhead.value, before_.playhead.value) << r.what;
  }
}

TEST(StudioRefusals, a_refused_extreme_in_the_camera_view_stays_in_the_camera_view) {
  Studio s;
  test::makeTwoExtremes(s);
  ASSERT_TRUE(s.addInstance("").ok());
  s.setCameraView(true);
  Result<std::string> r = s.createExtreme();  // the sliders stand on the side extreme
  EXPECT_EQ(r.error(), "an extreme already sits at these coordinates");
  EXPECT_TRUE(s.cameraView());
  EXPECT_EQ(s.shown(), Shown::Camera);
}

}  // namespace ink
