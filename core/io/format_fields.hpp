#pragma once
// The fields that a format version after the first gave a meaning to, named by where they stand.
// A file of an older version may hold the same names: its readers did not know them, so there
// they mean nothing, and the reader skips them in such a file as it skips any unknown field.
#include <cstdint>
#include <initializer_list>

namespace ink::io {

enum class FormatField : std::uint8_t {
  // Format 2.
  Models, Scene, Timeline, StrokeVisible,
  // Format 3.
  Groups, Deform, Tips, StrokeFlow, StyleBrush, ModelGroups, InstanceGroupAngles,
  // Format 4.
  ModelSkeleton, ExtremePartCoords, InstanceBonePoses,
  // Format 5.
  CameraOutput,
  // Format 6.
  BrushTilt, StrokeLean,
  // Format 7.
  MotionPaths, GroupLimits,
  // Format 8.
  ModelTree, ModelTreeRole,
  // Format 9.
  ChannelParts, ExtremeGenerated, ModelEmotionGroups,
  // Format 10.
  ModelGas,
  // Format 11.
  ModelApprox,
};

class FieldSet {
 public:
  FieldSet() = default;
  FieldSet(std::initializer_list<FormatField> fields) {
    for (FormatField f : fields) bits_ |= bit(f);
  }
  bool has(FormatField f) const { return bits_ & bit(f); }
  bool empty() const { return bits_ == 0; }
  FieldSet& operator|=(FieldSet other) {
    bits_ |= other.bits_;
    return *this;
  }
  bool operator==(const FieldSet&) const = default;

 private:
  static std::uint32_t bit(FormatField f) { return std::uint32_t(1) << unsigned(f); }
  std::uint32_t bits_ = 0;
};

}  // namespace ink::io
