// Base64 for embedded brush tips: the RFC 4648 test vectors, every byte value, and the texts a
// strict reader refuses.
#include <gtest/gtest.h>

#include "core/io/base64.hpp"

namespace ink {

TEST(Base64, encodes_the_rfc_4648_test_vectors) {
  const std::pair<const char*, const char*> vectors[] = {{"", ""},         {"f", "Zg=="},         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},  {"foob", "Zm9vYg=="},  {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (auto [plain, coded] : vectors) {
    SCOPED_TRACE(plain);
    EXPECT_EQ(io::toBase64(plain), coded);
    Result<std::string> back = io::fromBase64(coded);
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(back.value(), plain);
    EXPECT_EQ(io::base64DecodedSize(coded), std::string(plain).size());
  }
}

TEST(Base64, every_byte_value_at_every_length_comes_back) {
  std::string bytes;
  for (int i = 0; i < 256; ++i) bytes += char(i);
  for (std::size_t n = 0; n <= bytes.size(); n += 1 + n / 8) {
    std::string part = bytes.substr(bytes.size() - n);  // ends in 0xff: high bits matter
    Result<std::string> back = io::fromBase64(io::toBase64(part));
    ASSERT_TRUE(back.ok()) << n;
    EXPECT_EQ(back.value(), part) << n;
  }
}

TEST(Base64, texts_outside_the_alphabet_or_its_padding_are_refused_with_where) {
  const std::pair<const char*, const char*> bad[] = {
      {"Zm9", "not base64: 3 characters is not a multiple of 4"},
      {"Zm 9", "not base64: character 2 is \" \""},
      {"Zm9v\nYg==", "not base64: 9 characters is not a multiple of 4"},
      {"Zg=a", "not base64: character 2 is \"=\""},
      {"Z===", "not base64: character 1 is \"=\""},
      {"Zm-_", "not base64: character 2 is \"-\""},
      {"Zm9\x80", "not base64: character 3 is byte 0x80"},
  };
  for (auto [text, error] : bad) {
    SCOPED_TRACE(text);
    Result<std::string> r = io::fromBase64(text);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.error(), error);
  }
}

}  // namespace ink
