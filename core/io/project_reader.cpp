// The project's top level: header (format, version), name, paper, nextId, the stroke list and
// (format 3) the sketch layer's groups, the deformation settings and the brush tips, plus the
// path-naming error helpers every part of the reader uses. The header decides which fields the
// file's version knows.
#include "core/io/project_reader.hpp"

#include <cstdio>
#include <utility>

#include "core/base/number_text.hpp"
#include "core/io/stroke_ids.hpp"

namespace ink::io {

std::string rangeText(Quantity q) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g..%.10g", q.lo, q.hi);
  return buf;
}

std::string shown(std::string_view text) {
  return text.size() <= 40 ? std::string(text) : std::string(text.substr(0, 37)) + "...";
}

std::string shownNumber(double v) { return numberText(v); }

ProjectReader::ProjectReader(std::string_view text, const LoadLimits& limits, const Migrations& table)
    : in_(text, limits.maxDepth), limits_(limits), table_(table) {}

std::string ProjectReader::pathText() const {
  if (path_.empty()) return "top level";
  std::string out;
  for (const Step& s : path_) {
    if (s.key.empty()) {
      out += '[';
      out += std::to_string(s.index);
      out += ']';
    } else {
      if (!out.empty()) out += '.';
      out += s.key;
    }
  }
  return out;
}

bool ProjectReader::fail(const std::string& what) {
  if (error_.empty()) error_ = pathText() + ": " + what;
  return false;
}

bool ProjectReader::failAt(std::size_t index, const std::string& what) {
  Scope s(*this, index);
  return fail(what);
}

bool ProjectReader::recordTextError() {
  if (error_.empty()) error_ = pathText() + ": " + in_.textError();
  return false;
}

bool ProjectReader::expectKind(JsonKind kind, const char* expected) {
  JsonKind k = in_.peek();
  if (k == kind) return true;
  if (k == JsonKind::Invalid || k == JsonKind::End) return check(in_.skipValue());
  return fail(std::string("expected ") + expected + ", got " + describe(k));
}

bool ProjectReader::refuseElement(std::size_t index) {
  JsonKind k = in_.peek();
  if (k == JsonKind::Invalid || k == JsonKind::End) return check(in_.skipValue());
  return failAt(index, std::string("expected a number, got ") + describe(k));
}

bool ProjectReader::skipUnknown(const std::string& key) {
  Scope s(*this, key);
  return check(in_.skipValue());
}

bool ProjectReader::duplicate(const std::string& key) {
  Scope s(*this, key);
  return fail("appears twice in the same object");
}

bool ProjectReader::missing(const char* key) {
  Scope s(*this, key);
  return fail("required field is missing");
}

bool ProjectReader::refuse(const JsonNumber& n, Quantity q, bool finite, std::size_t index,
                           const std::string& what) {
  std::string message = shown(n.text) + (finite ? " is outside " + rangeText(q) : " is not a finite number");
  if (!what.empty()) message += " (" + what + ")";
  return index == std::size_t(-1) ? fail(message) : failAt(index, message);
}

bool ProjectReader::readBool(bool& out) {
  return expectKind(JsonKind::Boolean, "true or false") && check(in_.readBoolean(out));
}

bool ProjectReader::readColor(Rgba& out) {
  if (!expectKind(JsonKind::Array, "a colour [r, g, b, a] of numbers 0..1")) return false;
  float c[4];
  std::size_t count = 0;
  bool ok = in_.elements([&](std::size_t i) {
    if (i >= 4) return fail("expected 4 numbers [r, g, b, a], got more");
    JsonNumber n;
    count = i + 1;
    return expectElementNumber(i) && check(in_.readNumber(n)) && value(n, kFraction, c[i], i);
  });
  if (!check(ok)) return false;
  if (count != 4) return fail("expected 4 numbers [r, g, b, a], got " + std::to_string(count));
  out = {c[0], c[1], c[2], c[3]};
  return true;
}

// --- top level ---------------------------------------------------------------------------

namespace {
enum TopField {
  kFormat, kVersion, kName, kPaper, kNextId, kSampleLayout, kStrokes, kModels, kScene, kTimeline,
  kGroups, kDeform, kTips, kTopFields
};
constexpr std::string_view kTopNames[kTopFields] = {"format", "version", "name", "paper", "nextId",
                                                    "sampleLayout", "strokes", "models", "scene",
                                                    "timeline", "groups", "deform", "tips"};

int topField(const std::string& key) {
  for (int i = 0; i < kTopFields; ++i)
    if (key == kTopNames[i]) return i;
  return -1;
}

// The top-level fields a format version after the first added.
bool addedLater(int field, FieldSet unknown) {
  switch (field) {
    case kModels: return unknown.has(FormatField::Models);
    case kScene: return unknown.has(FormatField::Scene);
    case kTimeline: return unknown.has(FormatField::Timeline);
    case kGroups: return unknown.has(FormatField::Groups);
    case kDeform: return unknown.has(FormatField::Deform);
    case kTips: return unknown.has(FormatField::Tips);
    default: return false;
  }
}
}  // namespace

struct ProjectReader::Header {
  JsonKind formatKind = JsonKind::End, versionKind = JsonKind::End;  // End: not seen
  std::string format;
  JsonNumber version;
};

bool ProjectReader::checkHeader(const Header& h) {
  {
    Scope s(*this, "format");
    if (h.formatKind == JsonKind::End)
      return fail("missing, so this is not an Inkbetween project (expected \"inkbetween\")");
    if (h.formatKind != JsonKind::String)
      return fail(std::string("not an Inkbetween project (expected \"inkbetween\", got ") +
                  describe(h.formatKind) + ")");
    if (h.format != "inkbetween")
      return fail("not an Inkbetween project (expected \"inkbetween\", got \"" + shown(h.format) + "\")");
  }
  Scope s(*this, "version");
  if (h.versionKind == JsonKind::End) return fail("required field is missing");
  if (h.versionKind != JsonKind::Number)
    return fail(std::string("expected an integer format version, got ") + describe(h.versionKind));
  std::int64_t v;
  bool hugeInteger = h.version.integer && !h.version.negative;
  if (!toInteger(h.version, v) && !hugeInteger)
    return fail("expected an integer format version, got " + shown(h.version.text));
  if (hugeInteger && !toInteger(h.version, v)) v = INT64_MAX;
  if (v > table_.current())
    return fail("file is from a newer Inkbetween (format " + shown(h.version.text) +
                "); this version reads up to " + std::to_string(table_.current()));
  if (v < table_.oldest)
    return fail("format " + std::to_string(v) + " is older than any this Inkbetween reads (oldest " +
                std::to_string(table_.oldest) + ")");
  fileVersion_ = int(v);
  unknown_ = table_.unknownIn(fileVersion_);
  return true;
}

Result<Document> ProjectReader::read() {
  auto refused = [&]() -> Result<Document> {
    return ink::refuse(error_.empty() ? "top level: the file could not be read" : error_);
  };
  JsonKind root = in_.peek();
  if (root == JsonKind::End) return fail("the file is empty"), refused();
  if (!expectKind(JsonKind::Object, "an object (an Inkbetween project)")) return refused();

  Document doc;
  Header header;
  bool headerChecked = false;
  std::uint32_t seen = 0;
  // A field the file's version knows, met for the first time.
  auto take = [&](int field) {
    if (seen & (1u << field)) return duplicate(std::string(kTopNames[field]));
    seen |= 1u << field;
    return true;
  };
  std::vector<std::pair<int, std::size_t>> deferred;  // fields met before the header: offsets
  bool ok = in_.members([&](const std::string& key) {
    int field = topField(key);
    if (field < 0) return skipUnknown(key);
    if ((field == kFormat || field == kVersion) && !take(field)) return false;
    if (field == kFormat) {
      header.formatKind = in_.peek();
      return header.formatKind == JsonKind::String ? check(in_.readString(&header.format))
                                                   : skipUnknown(key);
    }
    if (field == kVersion) {
      header.versionKind = in_.peek();
      return header.versionKind == JsonKind::Number ? check(in_.readNumber(header.version))
                                                    : skipUnknown(key);
    }
    // What a field means depends on the version, so nothing is read before the header is known.
    if (!headerChecked && header.formatKind != JsonKind::End && header.versionKind != JsonKind::End) {
      if (!checkHeader(header)) return false;
      headerChecked = true;
    }
    if (headerChecked) {
      if (addedLater(field, unknown_)) return skipUnknown(key);
      return take(field) && readTopField(field, doc);
    }
    deferred.emplace_back(field, in_.offset());
    return skipUnknown(key);
  });
  if (!check(ok)) return refused();
  if (!in_.atEnd()) {
    fail("malformed JSON at byte " + std::to_string(in_.offset()) + ": text after the project object");
    return refused();
  }
  if (!headerChecked && !checkHeader(header)) return refused();
  for (auto [field, offset] : deferred) {
    if (addedLater(field, unknown_)) continue;
    in_.seek(offset);
    if (!take(field) || !readTopField(field, doc)) return refused();
  }
  if (!(seen & (1u << kStrokes))) return missing("strokes"), refused();
  // References may point forwards in the text (an instance before its model), so they are
  // checked once everything is read.
  if (!checkDocument(doc)) return refused();
  doc.nextId = safeNextId(doc, doc.nextId);
  return doc;
}

bool ProjectReader::readTopField(int field, Document& doc) {
  Scope s(*this, kTopNames[field]);
  switch (field) {
    case kName: return readText(doc.name, kMaxNameBytes);
    case kPaper: return readColor(doc.paper);
    case kNextId: return readNextId(doc.nextId);
    case kSampleLayout: return readSampleLayout();
    case kStrokes: return readStrokes(doc.strokes);
    case kModels: return readModels(doc.models);
    case kScene: return readScene(doc.scene);
    case kTimeline: return readTimeline(doc.timeline);
    case kGroups: return readGroups(doc.groups);
    case kDeform: return readDeform(doc.deform);
    case kTips: return readTips(doc.tips);
    default: return check(in_.skipValue());
  }
}

bool ProjectReader::readNextId(std::uint64_t& out) {
  if (!expectKind(JsonKind::Number, "an integer")) return false;
  JsonNumber n;
  if (!check(in_.readNumber(n))) return false;
  std::int64_t v;
  if (!toInteger(n, v) || v < 1 || std::uint64_t(v) > kMaxNextId)
    return fail("expected an integer from 1 to 2^53, got " + shown(n.text));
  out = std::uint64_t(v);
  return true;
}

bool ProjectReader::readSampleLayout() {
  static constexpr std::string_view kLayout[] = {"x", "y", "pressure", "tiltX", "tiltY", "timeMs"};
  const char* expected = "this version reads samples as [\"x\", \"y\", \"pressure\", \"tiltX\", \"tiltY\", \"timeMs\"]";
  if (!expectKind(JsonKind::Array, "an array of names")) return false;
  std::size_t count = 0;
  std::string name;
  bool ok = in_.elements([&](std::size_t i) {
    count = i + 1;
    if (i >= 6 || in_.peek() != JsonKind::String) return fail(expected);
    return check(in_.readString(&name)) && (name == kLayout[i] || fail(expected));
  });
  return check(ok) && (count == 6 || fail(expected));
}

bool ProjectReader::readText(std::string& out, std::size_t maxBytes) {
  if (!expectKind(JsonKind::String, "a string") || !check(in_.readString(&out))) return false;
  if (out.size() > maxBytes) return fail("longer than " + std::to_string(maxBytes) + " bytes");
  return true;
}

bool ProjectReader::readIdText(std::string& out) {
  if (!readText(out, kMaxIdBytes)) return false;
  return !out.empty() || fail("an id must not be empty");
}

// One limit for the whole file: the sketch layer and every extreme's curves.
bool ProjectReader::countStroke() {
  return ++strokesRead_ <= limits_.maxStrokes ||
         fail("more than " + std::to_string(limits_.maxStrokes) + " strokes (the limit)");
}

bool ProjectReader::readStrokes(std::vector<Stroke>& out) {
  if (!expectKind(JsonKind::Array, "an array of strokes")) return false;
  bool ok = in_.elements([&](std::size_t i) {
    if (!countStroke()) return false;
    Scope s(*this, i);
    out.emplace_back();
    return readStroke(out.back(), i, ids_, "strokes");
  });
  return check(ok);
}

}  // namespace ink::io
