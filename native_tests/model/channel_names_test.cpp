// Each enum's name reads back as the same value; names nobody spells are no value at all.
#include <gtest/gtest.h>

#include "core/anim/key_names.hpp"
#include "core/model/channel_names.hpp"

namespace ink {

TEST(EnumNames, every_channel_kind_and_blend_reads_back_from_its_name) {
  for (ChannelKind k : {ChannelKind::Yaw, ChannelKind::Pitch, ChannelKind::Custom})
    EXPECT_EQ(channelKindFromName(toName(k)), k) << toName(k);
  for (BlendMode b : {BlendMode::Linear, BlendMode::Smooth}) EXPECT_EQ(blendModeFromName(toName(b)), b);
  EXPECT_NE(toName(ChannelKind::Yaw), toName(ChannelKind::Pitch));
  EXPECT_EQ(channelKindFromName("roll"), std::nullopt);
  EXPECT_EQ(blendModeFromName("Smooth"), std::nullopt) << "names are case-sensitive";
}

TEST(EnumNames, every_interpolation_reads_back_from_its_name) {
  const KeyInterpolation all[] = {KeyInterpolation::Hold, KeyInterpolation::Linear,
                                  KeyInterpolation::EaseInOut, KeyInterpolation::KochanekBartels};
  for (KeyInterpolation i : all) EXPECT_EQ(keyInterpolationFromName(toName(i)), i) << toName(i);
  EXPECT_EQ(toName(KeyInterpolation::KochanekBartels), "tcb") << "the file's spelling";
  EXPECT_EQ(keyInterpolationFromName("tbc"), std::nullopt);
  EXPECT_EQ(keyInterpolationFromName(""), std::nullopt);
}

}  // namespace ink
