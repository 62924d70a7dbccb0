// A table of broken files: each is refused (never half-loaded), with a message that starts with
// the path in the file of what is wrong.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"

namespace ink {

namespace {
const std::string kPath = R"("path":{"points":[0,0,1,1,2,2,3,3],"widths":[1,1,1,1],"alphas":[1,1,1,1]})";

std::string project(const std::string& strokes, const std::string& extra = "") {
  return test::currentHeader() + extra + R"("strokes":[)" + strokes + "]}";
}
// One stroke with id s1 and a valid path, plus `fields` (which may replace the path).
std::string stroke(const std::string& fields = "", bool withPath = true) {
  std::string s = R"({"id":"s1")";
  if (withPath) s += "," + kPath;
  if (!fields.empty()) s += "," + fields;
  return s + "}";
}
std::string withPath(const std::string& points, const std::string& widths, const std::string& alphas) {
  return project(R"({"id":"s1","path":{"points":[)" + points + R"(],"widths":[)" + widths +
                 R"(],"alphas":[)" + alphas + "]}}");
}

struct BrokenText {
  const char* what;
  std::string text;
  std::string errorStart;  // the message must begin with this: path and what is wrong
};

std::vector<BrokenText> brokenTexts() {
  const std::string deepArrays = std::string(100'000, '[') + std::string(100'000, ']');
  std::string deepObjects;
  for (int i = 0; i < 100'000; ++i) deepObjects += R"({"a":)";
  deepObjects += "1" + std::string(100'000, '}');
  const std::string whole = project(stroke());
  const std::string truncated = whole.substr(0, whole.find("1,1,2") + 1);  // ends in "[0,0,1"
  return {
      {"malformed JSON", R"({"format":"inkbetween",)", "top level: malformed JSON at byte 23"},
      {"truncated inside a stroke", truncated, "strokes[0].path.points: malformed JSON at byte " + std::to_string(truncated.size())},
      {"empty text", "", "top level: the file is empty"},
      {"only whitespace", " \n\t ", "top level: the file is empty"},
      {"not an object", "[1,2,3]", "top level: expected an object (an Inkbetween project), got an array"},
      {"a bare string", R"("inkbetween")", "top level: expected an object"},
      {"garbage", "hello", "top level: malformed JSON at byte 0"},
      {"wrong format", R"({"format":"svg","version":1,"strokes":[]})", R"(format: not an Inkbetween project (expected "inkbetween", got "svg"))"},
      {"format missing", R"({"version":1,"strokes":[]})", "format: missing, so this is not an Inkbetween project"},
      {"format not a string", R"({"format":1,"version":1,"strokes":[]})", "format: not an Inkbetween project (expected \"inkbetween\", got a number)"},
      {"newer version", R"({"format":"inkbetween","version":12,"strokes":[]})", "version: file is from a newer Inkbetween (format 12); this version reads up to 11"},
      {"version far in the future", R"({"format":"inkbetween","version":123456789012345678901234,"strokes":[]})", "version: file is from a newer Inkbetween (format 123456789012345678901234)"},
      {"version not an integer", R"({"format":"inkbetween","version":1.5,"strokes":[]})", "version: expected an integer format version, got 1.5"},
      {"version as a string", R"({"format":"inkbetween","version":"1","strokes":[]})", "version: expected an integer format version, got a string"},
      {"version missing", R"({"format":"inkbetween","strokes":[]})", "version: required field is missing"},
      {"version older than any", R"({"format":"inkbetween","version":0,"strokes":[]})", "version: format 0 is older than any this Inkbetween reads (oldest 1)"},
      {"strokes not an array", R"({"format":"inkbetween","version":1,"strokes":{}})", "strokes: expected an array of strokes, got an object"},
      {"strokes missing", R"({"format":"inkbetween","version":1})", "strokes: required field is missing"},
      {"stroke not an object", project("7"), "strokes[0]: expected a stroke object, got a number"},
      {"missing id", project(R"({)" + kPath + "}"), "strokes[0].id: required field is missing"},
      {"empty id", project(R"({"id":"",)" + kPath + "}"), "strokes[0].id: a stroke id must not be empty"},
      {"a format-1 file's errors name its version", R"({"format":"inkbetween","version":1,"strokes":[{"id":"s1"}]})", "strokes[0].path: required field is missing (a format-1 file)"},
      {"a format-1 file's text errors name their path", R"({"format":"inkbetween","version":1,"strokes":[{"id":"s1","path":{"points":[0,1e999]}}]})", "strokes[0].path.points[1]: 1e999 is not a finite number"},
      {"a format-1 file's repeated field", R"({"format":"inkbetween","version":1,"strokes":[{"id":"s1","id":"s2"}]})", "strokes[0].id: appears twice in the same object"},
      {"duplicate id", project(stroke() + "," + stroke()), R"(strokes[1].id: duplicate id "s1" (also strokes[0].id))"},
      {"field twice", project(R"({"id":"s1","id":"s2",)" + kPath + "}"), "strokes[0].id: appears twice in the same object"},
      {"missing path", project(R"({"id":"s1"})"), "strokes[0].path: required field is missing"},
      {"colour of 3 numbers", project(stroke(R"("style":{"color":[0,0,0]})")), "strokes[0].style.color: expected 4 numbers [r, g, b, a], got 3"},
      {"colour of 5 numbers", project(stroke(R"("style":{"color":[0,0,0,1,1]})")), "strokes[0].style.color: expected 4 numbers [r, g, b, a], got more"},
      {"colour out of 0..1", project(stroke(R"("style":{"color":[0,0,1.5,1]})")), "strokes[0].style.color[2]: 1.5 is outside 0..1"},
      {"huge number in a colour", project(stroke(R"("style":{"color":[0,0,1e999,1]})")), "strokes[0].style.color[2]: 1e999 is not a finite number"},
      {"huge number in points", withPath("0,0,1,1e999,2,2,3,3", "1,1,1,1", "1,1,1,1"), "strokes[0].path.points[3]: 1e999 is not a finite number"},
      {"coordinate beyond 1e9", withPath("2e9,0,1,1,2,2,3,3", "1,1,1,1", "1,1,1,1"), "strokes[0].path.points[0]: 2e9 is outside -1000000000..1000000000"},
      {"negative width", withPath("0,0,1,1,2,2,3,3", "1,-1,1,1", "1,1,1,1"), "strokes[0].path.widths[1]: -1 is outside 0..10000"},
      {"alpha above 1", withPath("0,0,1,1,2,2,3,3", "1,1,1,1", "1,1,1,2"), "strokes[0].path.alphas[3]: 2 is outside 0..1"},
      {"points not 3n+1", withPath("0,0,1,1,2,2", "1,1,1", "1,1,1"), "strokes[0].path.points: expected 3n+1 control points (x, y pairs), got 3 points"},
      {"points not pairs", withPath("0,0,1,1,2,2,3", "1,1,1,1", "1,1,1,1"), "strokes[0].path.points: expected x, y pairs, got 7 numbers"},
      {"no points", withPath("", "", ""), "strokes[0].path.points: expected at least one control point"},
      {"points not an array", project(R"({"id":"s1","path":{"points":"0,0","widths":[1],"alphas":[1]}})"), "strokes[0].path.points: expected an array of numbers"},
      {"a string among points", withPath(R"(0,0,"1",1)", "1,1", "1,1"), "strokes[0].path.points[2]: expected a number, got a string"},
      {"widths count mismatch", withPath("0,0,1,1,2,2,3,3", "1,1,1", "1,1,1,1"), "strokes[0].path.widths: expected one value per control point (4), got 3"},
      {"alphas missing", project(R"({"id":"s1","path":{"points":[0,0],"widths":[1]}})"), "strokes[0].path.alphas: required field is missing"},
      {"samples not a multiple of 6", project(stroke(R"("samples":[1,2,0.5,0,0,0,1,2])")), "strokes[0].samples: expected 6 numbers per sample [x, y, pressure, tiltX, tiltY, timeMs], got 8 numbers"},
      {"sample pressure above 1", project(stroke(R"("samples":[1,2,0.5,0,0,0,1,2,1.5,0,0,4])")), "strokes[0].samples[8]: 1.5 is outside 0..1 (pressure of sample 1)"},
      {"sample tilt beyond 90", project(stroke(R"("samples":[1,2,0.5,91,0,0])")), "strokes[0].samples[3]: 91 is outside -90..90 (tiltX of sample 0)"},
      {"unknown device", project(stroke(R"("device":"stylus")")), R"(strokes[0].device: expected "pen", "mouse" or "touch", got "stylus")"},
      {"closed not a boolean", project(stroke(R"("closed":"yes")")), "strokes[0].closed: expected true or false, got a string"},
      {"fill of the wrong type", project(stroke(R"("style":{"fill":"red"})")), "strokes[0].style.fill: expected a colour [r, g, b, a] of numbers 0..1, got a string"},
      {"gamma out of range", project(stroke(R"("style":{"pressure":{"gamma":0}})")), "strokes[0].style.pressure.gamma: 0 is outside 0.1..10"},
      {"negative tolerance", project(stroke(R"("fit":{"tolerance":-1})")), "strokes[0].fit.tolerance: -1 is outside 0.001..1000"},
      {"fitter version not an integer", project(stroke(R"("fit":{"fitterVersion":1.5})")), "strokes[0].fit.fitterVersion: expected an integer from 0 to 1000000000, got 1.5"},
      {"nextId zero", project("", R"("nextId":0,)"), "nextId: expected an integer from 1 to 2^53, got 0"},
      {"name not a string", project("", R"("name":["a"],)"), "name: expected a string, got an array"},
      {"paper of 2 numbers", project("", R"("paper":[1,1],)"), "paper: expected 4 numbers [r, g, b, a], got 2"},
      {"other sample layout", project("", R"("sampleLayout":["x","y","timeMs"],)"), "sampleLayout: this version reads samples as"},
      {"hostile nesting, arrays", project("", R"("x":)" + deepArrays + ","), "x: nesting deeper than 64 levels at byte"},
      {"hostile nesting, objects", project(stroke(R"("notes":)" + deepObjects)), "strokes[0].notes: nesting deeper than 64 levels at byte"},
      {"hostile nesting at the top", deepArrays, "top level: expected an object"},
      {"text after the project", project("") + " {}", "top level: malformed JSON at byte"},
      {"leading zero", withPath("0,01,1,1", "1,1", "1,1"), "strokes[0].path.points: malformed JSON at byte"},
      {"trailing comma", withPath("0,0,", "1", "1"), "strokes[0].path.points: malformed JSON at byte"},
      {"invalid UTF-8 in an id", project("{\"id\":\"s\xC3\x28\"," + kPath + "}"), "strokes[0].id: malformed JSON at byte"},
      {"raw newline in a name", project("", "\"name\":\"a\nb\","), "name: malformed JSON at byte"},
      {"unpaired surrogate", project("", R"("name":"\ud800x",)"), "name: malformed JSON at byte"},
  };
}
}  // namespace

TEST(BadProjectFiles, each_is_refused_with_its_path_and_problem) {
  auto cases = brokenTexts();
  ASSERT_GE(cases.size(), 25u);
  for (const BrokenText& c : cases) {
    SCOPED_TRACE(c.what);
    LoadResult r = loadProject(c.text);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.error().substr(0, c.errorStart.size()), c.errorStart) << "full error: " << r.error();
  }
}

TEST(BadProjectFiles, the_cases_are_broken_only_where_they_say) {
  // The helpers themselves build loadable files, so each case fails for its own reason.
  EXPECT_TRUE(loadProject(project(stroke())).ok());
  EXPECT_TRUE(loadProject(withPath("0,0,1,1,2,2,3,3", "1,1,1,1", "1,1,1,1")).ok());
  EXPECT_TRUE(loadProject(project(stroke(R"("samples":[1,2,0.5,0,0,0,1,2,1,0,0,4])"))).ok());
}

TEST(BadProjectFiles, format_and_version_are_judged_first_wherever_they_stand) {
  LoadResult wrongFormat = loadProject(R"({"strokes":[{"nonsense":true}],"version":1,"format":"svg"})");
  EXPECT_EQ(wrongFormat.error().substr(0, 7), "format:") << wrongFormat.error();
  LoadResult newer = loadProject(R"({"name":7,"strokes":5,"version":12,"format":"inkbetween"})");
  EXPECT_EQ(newer.error().substr(0, 8), "version:") << newer.error();
  LoadResult late = loadProject(R"({"strokes":[{"id":"a",)" + kPath + R"(}],"version":1,"format":"inkbetween"})");
  EXPECT_TRUE(late.ok()) << late.error();
  EXPECT_EQ(late.value().strokes.size(), 1u);
}

TEST(BadProjectFiles, counts_beyond_the_limits_are_refused_before_reading_on) {
  LoadOptions small;
  small.limits.maxStrokes = 2;
  small.limits.maxSamplesPerStroke = 1;
  small.limits.maxControlPointsPerStroke = 4;
  small.limits.maxTextBytes = 10'000;
  std::string three = project(R"({"id":"a",)" + kPath + R"(},{"id":"b",)" + kPath + R"(},{"id":"c",)" + kPath + "}");
  EXPECT_EQ(loadProject(three, small).error(), "strokes: more than 2 strokes (the limit)");
  EXPECT_TRUE(loadProject(three).ok());
  std::string twoSamples = project(stroke(R"("samples":[1,2,0.5,0,0,0,1,2,1,0,0,4])"));
  EXPECT_EQ(loadProject(twoSamples, small).error(), "strokes[0].samples: more than 1 samples (the limit)");
  std::string sevenPoints = withPath("0,0,1,1,2,2,3,3,4,4,5,5,6,6", "1,1,1,1,1,1,1", "1,1,1,1,1,1,1");
  EXPECT_EQ(loadProject(sevenPoints, small).error(), "strokes[0].path.points: more than 4 control points (the limit)");
  // The size check comes first: this text is not even JSON, and is refused for its size.
  EXPECT_EQ(loadProject(std::string(10'001, '@'), small).error(),
            "top level: the text is 10001 bytes, more than the limit of 10000");
}

TEST(BadProjectFiles, default_limits_are_the_documented_ones) {
  io::LoadLimits limits;
  EXPECT_EQ(limits.maxTextBytes, 128u << 20);
  EXPECT_EQ(limits.maxStrokes, 1'000'000u);
  EXPECT_EQ(limits.maxSamplesPerStroke, 1'000'000u);
  EXPECT_EQ(limits.maxDepth, 64);
}

TEST(ProjectFiles, unknown_fields_are_ignored_at_every_level) {
  std::string text = R"({"format":"inkbetween","version":1,"futureTopLevel":{"a":[1,{"b":null}]},
    "strokes":[{"id":"s1","layerOfTheFuture":"ink","path":{"points":[0,0],"widths":[1],"alphas":[1],"curvature":[0]},
    "style":{"color":[0,0,0,1],"texture":"paper","pressure":{"enabled":true,"jitter":0.5}},
    "fit":{"tolerance":1,"algorithm":"schneider"}}]})";
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r.value().strokes.size(), 1u);
  EXPECT_EQ(r.value().strokes[0].path.points.size(), 1u);
}

TEST(ProjectFiles, optional_fields_take_their_defaults) {
  LoadResult r = loadProject(project(stroke()));
  ASSERT_TRUE(r.ok()) << r.error();
  const Document& d = r.value();
  EXPECT_EQ(d.name, Document{}.name);
  EXPECT_EQ(d.paper, Document{}.paper);
  const Stroke& s = d.strokes[0];
  EXPECT_EQ(s.device, Device::Pen);
  EXPECT_FALSE(s.closed);
  EXPECT_EQ(s.style, StrokeStyle{});
  FitSettings firstFitter;
  firstFitter.fitterVersion = io::kFirstFitterVersion;  // the format's default, not today's fitter
  EXPECT_EQ(s.fit, firstFitter);
  EXPECT_TRUE(s.samples.empty());
  EXPECT_EQ(d.nextId, 2u) << "nextId defaults past the ids in use";
}

TEST(ProjectFiles, a_stroke_of_an_older_fitter_keeps_its_version_and_its_curve) {
  // Samples on a straight line under a curve no fitter would make of them: what is drawn is the
  // stored curve, never a silent refit by today's fitter.
  std::string fields = R"("path":{"points":[0,0,5,-4,-2,7,3,3],"widths":[1,1,1,1],"alphas":[1,1,1,1]},)"
                       R"("samples":[0,0,0.5,0,0,0,1,1,0.5,0,0,4,2,2,0.5,0,0,8,3,3,0.5,0,0,12])";
  for (std::string fit : {R"(,"fit":{"tolerance":1,"fitterVersion":1})", ""}) {
    LoadResult r = loadProject(project(stroke(fields + fit, false)));
    ASSERT_TRUE(r.ok()) << r.error();
    const Stroke& s = r.value().strokes[0];
    EXPECT_EQ(s.fit.fitterVersion, 1);
    EXPECT_NE(s.fit.fitterVersion, kFitterVersion);
    ASSERT_EQ(s.path.points.size(), 4u);
    EXPECT_EQ(s.path.points[1], (Vec2{5, -4})) << "the stored curve, not a refit";
    EXPECT_EQ(s.path.points[2], (Vec2{-2, 7}));
    Document back = r.value();
    LoadResult again = loadProject(saveProject(back));
    ASSERT_TRUE(again.ok()) << again.error();
    EXPECT_EQ(again.value().strokes[0].fit.fitterVersion, 1) << "saving does not restamp it";
  }
}

TEST(ProjectFiles, next_id_that_would_reuse_an_id_is_raised_on_load) {
  LoadResult r = loadProject(project(R"({"id":"s5",)" + kPath + "}", R"("nextId":2,)"));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().nextId, 6u);
  LoadResult ahead = loadProject(project(R"({"id":"s5",)" + kPath + "}", R"("nextId":40,)"));
  EXPECT_EQ(ahead.value().nextId, 40u);
}

}  // namespace ink
