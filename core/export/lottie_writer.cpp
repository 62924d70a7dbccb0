#include "core/export/lottie_writer.hpp"

#include <algorithm>
#include <cmath>

#include "core/anim/timeline.hpp"
#include "core/export/number_text.hpp"
#include "core/export/vector_picture.hpp"

namespace ink {

namespace {

constexpr const char* kStaticTransform =
    "\"ks\":{\"o\":{\"a\":0,\"k\":100},\"r\":{\"a\":0,\"k\":0},\"p\":{\"a\":0,\"k\":[0,0,0]},"
    "\"a\":{\"a\":0,\"k\":[0,0,0]},\"s\":{\"a\":0,\"k\":[100,100,100]}}";
// Every group ends with its transform; ours place nothing (paths are already in output px).
constexpr const char* kGroupTransform =
    "{\"ty\":\"tr\",\"p\":{\"a\":0,\"k\":[0,0]},\"a\":{\"a\":0,\"k\":[0,0]},\"s\":{\"a\":0,\"k\":[100,100]},"
    "\"r\":{\"a\":0,\"k\":0},\"o\":{\"a\":0,\"k\":100},\"sk\":{\"a\":0,\"k\":0},\"sa\":{\"a\":0,\"k\":0}}";

float clamp01(float v) { return std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f; }

void point(std::string& out, double x, double y) {
  out += '[';
  appendNumber(out, x);
  out += ',';
  appendNumber(out, y);
  out += ']';
}

void ringPath(std::string& out, const Ring& ring) {
  out += "{\"ty\":\"sh\",\"ks\":{\"a\":0,\"k\":{\"c\":true,\"v\":[";
  for (std::size_t k = 0; k < ring.size(); ++k) {
    if (k) out += ',';
    point(out, ring[k].x, ring[k].y);
  }
  // A polygon: every tangent is zero.
  std::string zeros;
  for (std::size_t k = 0; k < ring.size(); ++k) zeros += k ? ",[0,0]" : "[0,0]";
  out += "],\"i\":[" + zeros + "],\"o\":[" + zeros + "]}}},";
}

// A fill of everything before it in its group: colour 0..1, opacity 0..100, rule 1 nonzero or
// 2 even-odd.
void fill(std::string& out, const Rgba& c, double opacity, bool evenOdd) {
  out += "{\"ty\":\"fl\",\"c\":{\"a\":0,\"k\":[";
  appendNumber(out, clamp01(c.r), kFactorDecimals);
  out += ',';
  appendNumber(out, clamp01(c.g), kFactorDecimals);
  out += ',';
  appendNumber(out, clamp01(c.b), kFactorDecimals);
  out += ",1]},\"o\":{\"a\":0,\"k\":";
  appendNumber(out, std::clamp(opacity, 0.0, 1.0) * 100.0, kCoordinateDecimals);
  out += evenOdd ? "},\"r\":2}," : "},\"r\":1},";
}

void shapeGroup(std::string& out, const VectorShape& s, const char* name) {
  out += "{\"ty\":\"gr\",\"nm\":\"";
  out += name;
  out += "\",\"it\":[";
  for (const Ring& r : s.rings)
    if (r.size() >= 2) ringPath(out, r);
  fill(out, s.colour, clamp01(s.colour.a), s.evenOdd);
  out += kGroupTransform;
  out += "]},";
}

void circle(std::string& out, const Dab& d) {
  out += "{\"ty\":\"el\",\"d\":1,\"p\":{\"a\":0,\"k\":";
  point(out, d.x, d.y);
  out += "},\"s\":{\"a\":0,\"k\":";
  point(out, 2.0 * d.radius, 2.0 * d.radius);
  out += "}},";
}

// A group's transform with its opacity (0..1).
void groupTransform(std::string& out, double opacity) {
  out += "{\"ty\":\"tr\",\"p\":{\"a\":0,\"k\":[0,0]},\"a\":{\"a\":0,\"k\":[0,0]},\"s\":{\"a\":0,\"k\":[100,100]},"
         "\"r\":{\"a\":0,\"k\":0},\"o\":{\"a\":0,\"k\":";
  appendNumber(out, std::clamp(opacity, 0.0, 1.0) * 100.0);
  out += "},\"sk\":{\"a\":0,\"k\":0},\"sa\":{\"a\":0,\"k\":0}}";
}

// A soft round tip: a radial gradient from the dab's centre to its rim, fully covered to
// (1 - softness) of the radius, then the dab shader's smoothstep in five stops.
void softFill(std::string& out, const Dab& d, const Rgba& c, float softness, double opacity) {
  out += "{\"ty\":\"gf\",\"t\":2,\"r\":1,\"o\":{\"a\":0,\"k\":";
  appendNumber(out, std::clamp(opacity, 0.0, 1.0) * 100.0);
  out += "},\"s\":{\"a\":0,\"k\":";
  point(out, d.x, d.y);
  out += "},\"e\":{\"a\":0,\"k\":";
  point(out, d.x + d.radius, d.y);
  out += "},\"h\":{\"a\":0,\"k\":0},\"a\":{\"a\":0,\"k\":0},\"g\":{\"p\":5,\"k\":{\"a\":0,\"k\":[";
  std::string colours, alphas;
  for (int k = 0; k <= 4; ++k) {
    const double at = 1.0 - softness + softness * k / 4.0, cover = 1.0 - k / 4.0;
    for (std::string* list : {&colours, &alphas}) {
      if (!list->empty()) *list += ',';
      appendNumber(*list, at, kFactorDecimals);
    }
    for (float v : {c.r, c.g, c.b}) {
      colours += ',';
      appendNumber(colours, clamp01(v), kFactorDecimals);
    }
    alphas += ',';
    appendNumber(alphas, cover * cover * (3.0 - 2.0 * cover), kFactorDecimals);
  }
  out += colours + ',' + alphas + "]}}},";
}

// Paint covers at most its opacity where dabs overlap (a mask blended by max): hard round
// dabs are one union of circles under one fill at the strongest dab's opacity (exact when
// the dabs are equal); soft ones a group at that opacity, each dab its share of it. Air
// accumulates: one group a dab, each with its own opacity. Textured tips are drawn round.
void dabGroups(std::string& out, const VectorDabs& d) {
  float strongest = 0;
  for (const Dab& dab : d.dabs) strongest = std::max(strongest, clamp01(dab.opacity));
  const bool paint = d.kind == BrushKind::Paint, soft = d.softness > 0 && !d.tip;
  out += "{\"ty\":\"gr\",\"nm\":\"dabs\",\"it\":[";
  if (paint && !soft) {
    for (const Dab& dab : d.dabs)
      if (dab.radius > 0) circle(out, dab);
    fill(out, d.colour, strongest, false);
    out += kGroupTransform;
  } else {
    const double group = paint ? strongest : 1.0;
    for (const Dab& dab : d.dabs) {
      if (!(dab.radius > 0) || !(dab.opacity > 0) || !(group > 0)) continue;
      const double opacity = clamp01(dab.opacity) / group;
      out += "{\"ty\":\"gr\",\"it\":[";
      circle(out, dab);
      if (soft)
        softFill(out, dab, d.colour, clamp01(d.softness), opacity);
      else
        fill(out, d.colour, opacity, false);
      out += kGroupTransform;
      out += "]},";
    }
    groupTransform(out, group);
  }
  out += "]},";
}

void layerHead(std::string& out, int index, int type, const std::string& name) {
  out += "{\"ddd\":0,\"ind\":" + std::to_string(index) + ",\"ty\":" + std::to_string(type) + ",\"nm\":\"" + name +
         "\",\"sr\":1,";
}

void layerTail(std::string& out, int in, int outFrame) {
  out += ",\"ao\":0,\"ip\":" + std::to_string(in) + ",\"op\":" + std::to_string(outFrame) + ",\"st\":0,\"bm\":0}";
}

}  // namespace

Result<> LottieWriter::begin(const CameraOutput& output, const Rgba& paper, int fps, int frameCount) {
  if (fps < 1 || fps > 1000) return refuse("the frame rate must be 1 to 1000 frames a second");
  if (frameCount < 1 || frameCount > kMaxFrameCount)
    return refuse("an animation has 1 to " + std::to_string(kMaxFrameCount) + " frames");
  output_ = output;
  paper_ = paper;
  fps_ = fps;
  frameCount_ = frameCount;
  layers_.clear();
  begun_ = true;
  return {};
}

Result<> LottieWriter::addFrame(const DrawingView& drawing) {
  if (!begun_) return refuse("no Lottie export under way");
  if (framesAdded() >= frameCount_)
    return refuse("the animation has " + std::to_string(frameCount_) + " frames: all of them are in");
  const int k = framesAdded();
  const std::vector<VectorStroke> picture = vectorPicture(drawing, OutputFraming(output_));
  std::string layer;
  layerHead(layer, k + 1, 4, "frame " + std::to_string(k));
  layer += kStaticTransform;
  layer += ",\"shapes\":[";
  // Lottie draws its first shape on top: the drawing order backwards.
  for (auto s = picture.rbegin(); s != picture.rend(); ++s) {
    layer += "{\"ty\":\"gr\",\"nm\":\"stroke\",\"it\":[";
    if (s->outline) shapeGroup(layer, *s->outline, "line");
    if (s->dabs) dabGroups(layer, *s->dabs);
    if (s->fill) shapeGroup(layer, *s->fill, "fill");
    layer += kGroupTransform;
    layer += "]},";
  }
  if (layer.back() == ',') layer.pop_back();
  layer += ']';
  layerTail(layer, k, k + 1);
  layers_.push_back(std::move(layer));
  return {};
}

Result<std::string> LottieWriter::finish() {
  if (!begun_) return refuse("no Lottie export under way");
  if (framesAdded() < frameCount_)
    return refuse("the export has " + std::to_string(framesAdded()) + " of " + std::to_string(frameCount_) +
                  " frames: add the rest first");
  std::string out = "{\"v\":\"5.7.0\",\"fr\":" + std::to_string(fps_) + ",\"ip\":0,\"op\":" + std::to_string(frameCount_) +
                    ",\"w\":" + std::to_string(output_.width) + ",\"h\":" + std::to_string(output_.height) +
                    ",\"nm\":\"Inkbetween\",\"ddd\":0,\"assets\":[],\"layers\":[";
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    if (k) out += ',';
    out += layers_[k];
  }
  if (output_.background != OutputBackground::Transparent) {
    // The paper under every frame: a solid layer, listed last (Lottie lists layers top first).
    std::string colour = "#";
    static constexpr char kHex[] = "0123456789abcdef";
    for (float v : {paper_.r, paper_.g, paper_.b}) {
      const int byte = int(std::lround(clamp01(v) * 255.0f));
      colour += kHex[byte >> 4];
      colour += kHex[byte & 15];
    }
    out += ',';
    layerHead(out, frameCount_ + 1, 1, "paper");
    out += "\"ks\":{\"o\":{\"a\":0,\"k\":";
    appendNumber(out, clamp01(paper_.a) * 100.0);
    out += "},\"r\":{\"a\":0,\"k\":0},\"p\":{\"a\":0,\"k\":[0,0,0]},\"a\":{\"a\":0,\"k\":[0,0,0]},"
           "\"s\":{\"a\":0,\"k\":[100,100,100]}},";
    out += "\"sw\":" + std::to_string(output_.width) + ",\"sh\":" + std::to_string(output_.height) + ",\"sc\":\"" +
           colour + "\"";
    layerTail(out, 0, frameCount_);
  }
  out += "]}";
  cancel();
  return out;
}

void LottieWriter::cancel() {
  begun_ = false;
  frameCount_ = 0;
  layers_.clear();
}

}  // namespace ink
