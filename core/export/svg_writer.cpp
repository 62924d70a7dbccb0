#include "core/export/svg_writer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "core/export/base64_text.hpp"
#include "core/export/coverage_png.hpp"
#include "core/export/number_text.hpp"
#include "core/export/vector_picture.hpp"
#include "core/render/brush_tips.hpp"

namespace ink {

namespace {

void hexColour(std::string& out, const Rgba& c) {
  static constexpr char kHex[] = "0123456789abcdef";
  out += '#';
  for (float v : {c.r, c.g, c.b}) {
    const int byte = int(std::lround(std::clamp(std::isfinite(v) ? v : 0.0f, 0.0f, 1.0f) * 255.0f));
    out += kHex[byte >> 4];
    out += kHex[byte & 15];
  }
}

float clamp01(float v) { return std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f; }

// ` name="value"` unless the opacity is 1 (the attribute's default).
void opacityAttribute(std::string& out, const char* name, double opacity) {
  std::string text;
  appendNumber(text, opacity, kFactorDecimals);
  if (text == "1") return;
  out += ' ';
  out += name;
  out += "=\"";
  out += text;
  out += '"';
}

void attribute(std::string& out, const char* name, double value, int decimals = kCoordinateDecimals) {
  out += ' ';
  out += name;
  out += "=\"";
  appendNumber(out, value, decimals);
  out += '"';
}

void pathData(std::string& out, const std::vector<Ring>& rings) {
  for (const Ring& ring : rings) {
    if (ring.size() < 2) continue;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      out += k == 0 ? "M" : k == 1 ? "L" : " ";
      appendNumber(out, ring[k].x);
      out += ' ';
      appendNumber(out, ring[k].y);
    }
    out += 'Z';
  }
}

void shapePath(std::string& out, const VectorShape& shape) {
  out += "<path d=\"";
  pathData(out, shape.rings);
  out += "\" fill=\"";
  hexColour(out, shape.colour);
  out += '"';
  opacityAttribute(out, "fill-opacity", clamp01(shape.colour.a));
  if (shape.evenOdd) out += " fill-rule=\"evenodd\"";
  out += "/>\n";
}

// Definitions the body refers to, numbered in the order first needed.
class Defs {
 public:
  // A round tip softened over `softness` of its radius, in `colour`: the dab shader's
  // smoothstep of (r - d) / (softness r), sampled in five stops.
  std::string softTip(const Rgba& colour, float softness) {
    std::string id = "s" + std::to_string(gradients_++);
    text_ += "<radialGradient id=\"" + id + "\">";
    for (int k = 0; k <= 4; ++k) {
      const double cover = 1.0 - k / 4.0;
      text_ += "<stop";
      attribute(text_, "offset", 1.0 - softness + softness * k / 4.0, kFactorDecimals);
      text_ += " stop-color=\"";
      hexColour(text_, colour);
      text_ += '"';
      attribute(text_, "stop-opacity", cover * cover * (3.0 - 2.0 * cover), kFactorDecimals);
      text_ += "/>";
    }
    text_ += "</radialGradient>\n";
    return id;
  }

  // The tip's coverage in `colour`, centred on the origin in tip px; made once per tip and colour.
  std::string tipImage(const BrushTip& tip, const Rgba& colour) {
    std::string colourText;
    hexColour(colourText, colour);
    for (const auto& [key, id] : images_)
      if (key.first == &tip && key.second == colourText) return id;
    std::string id = "t" + std::to_string(images_.size());
    images_.push_back({{&tip, colourText}, id});
    const std::string png = coveragePng(tip.width, tip.height, tipCoverage(tip), colour);
    text_ += "<image id=\"" + id + "\"";
    attribute(text_, "x", -0.5 * tip.width);
    attribute(text_, "y", -0.5 * tip.height);
    attribute(text_, "width", tip.width);
    attribute(text_, "height", tip.height);
    text_ += " preserveAspectRatio=\"none\" href=\"data:image/png;base64,";
    text_ += base64Of(png);
    text_ += "\"/>\n";
    return id;
  }

  const std::string& text() const { return text_; }

 private:
  std::string text_;
  int gradients_ = 0;
  std::vector<std::pair<std::pair<const BrushTip*, std::string>, std::string>> images_;
};

// Paint lays at most its opacity where dabs overlap (a mask blended by max): the group carries
// the strongest dab's opacity and each dab its share of it, exact when all dabs are equal.
// Air accumulates: each dab its own opacity over the others.
void brushDabs(std::string& out, const VectorDabs& d, Defs& defs) {
  float groupOpacity = 1;
  if (d.kind == BrushKind::Paint) {
    groupOpacity = 0;
    for (const Dab& dab : d.dabs) groupOpacity = std::max(groupOpacity, clamp01(dab.opacity));
    if (!(groupOpacity > 0)) return;
  }
  out += "<g";
  std::string image;
  if (d.tip) {
    image = defs.tipImage(*d.tip, d.colour);
  } else {
    out += " fill=\"";
    if (d.softness > 0)
      out += "url(#" + defs.softTip(d.colour, clamp01(d.softness)) + ")";
    else
      hexColour(out, d.colour);
    out += '"';
  }
  opacityAttribute(out, "opacity", groupOpacity);
  out += ">\n";
  for (const Dab& dab : d.dabs) {
    const double opacity = clamp01(dab.opacity) / groupOpacity;
    if (!(opacity > 0) || !(dab.radius > 0)) continue;
    if (d.tip) {
      // The tip's longer side spans the dab's diameter, turned by the dab's angle.
      out += "<use href=\"#" + image + "\" transform=\"translate(";
      appendNumber(out, dab.x);
      out += ' ';
      appendNumber(out, dab.y);
      out += ") rotate(";
      appendNumber(out, dab.angle * 180.0 / std::numbers::pi, kFactorDecimals);
      out += ") scale(";
      appendNumber(out, 2.0 * dab.radius / std::max(d.tip->width, d.tip->height), kFactorDecimals);
      out += ")\"";
      opacityAttribute(out, "opacity", opacity);
    } else {
      out += "<circle";
      attribute(out, "cx", dab.x);
      attribute(out, "cy", dab.y);
      attribute(out, "r", dab.radius);
      opacityAttribute(out, "fill-opacity", opacity);
    }
    out += "/>\n";
  }
  out += "</g>\n";
}

}  // namespace

std::string frameSvg(const DrawingView& drawing, const CameraOutput& output) {
  const OutputFraming framing(output);
  Defs defs;
  std::string body;
  if (output.background != OutputBackground::Transparent) {
    body += "<rect";
    attribute(body, "width", output.width);
    attribute(body, "height", output.height);
    body += " fill=\"";
    hexColour(body, drawing.paper);
    body += '"';
    opacityAttribute(body, "fill-opacity", clamp01(drawing.paper.a));
    body += "/>\n";
  }
  for (const VectorStroke& s : vectorPicture(drawing, framing)) {
    if (s.fill) shapePath(body, *s.fill);
    if (s.outline) shapePath(body, *s.outline);
    if (s.dabs) brushDabs(body, *s.dabs, defs);
  }
  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"";
  attribute(svg, "width", output.width);
  attribute(svg, "height", output.height);
  svg += " viewBox=\"0 0 ";
  appendNumber(svg, output.width);
  svg += ' ';
  appendNumber(svg, output.height);
  svg += "\">\n";
  if (!defs.text().empty()) svg += "<defs>\n" + defs.text() + "</defs>\n";
  svg += body;
  svg += "</svg>\n";
  return svg;
}

}  // namespace ink
