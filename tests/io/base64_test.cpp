// Base64 as VoxCAD uses it for BASE64 and ZLIB layers (RFC 4648 test vectors).
#include "io/base64.h"

#include <gtest/gtest.h>

namespace evovox::io {
namespace {

std::vector<unsigned char> bytes(std::string_view s) { return {s.begin(), s.end()}; }

TEST(Base64, EncodesRfc4648Vectors) {
  const std::pair<const char*, const char*> vectors[] = {{"", ""},
                                                         {"f", "Zg=="},
                                                         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="},
                                                         {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, encoded] : vectors) {
    EXPECT_EQ(base64_encode(bytes(plain)), encoded);
    EXPECT_EQ(base64_decode(encoded), bytes(plain));
  }
}

TEST(Base64, RoundTripsEveryByte) {
  std::vector<unsigned char> all(256);
  for (int i = 0; i < 256; ++i) all[i] = static_cast<unsigned char>(i);
  EXPECT_EQ(base64_decode(base64_encode(all)), all);
}

TEST(Base64, SkipsWhitespaceAndAcceptsMissingPadding) {
  EXPECT_EQ(base64_decode(" Zm9v\n YmE= \r\n"), bytes("fooba"));
  EXPECT_EQ(base64_decode("Zm9vYmE"), bytes("fooba"));
  EXPECT_EQ(base64_decode("Zg"), bytes("f"));
}

TEST(Base64, RejectsBadInput) {
  EXPECT_FALSE(base64_decode("Zm9*"));      // not in the alphabet
  EXPECT_FALSE(base64_decode("Zm9vY"));     // one sextet cannot make a byte
  EXPECT_FALSE(base64_decode("Zg==Zg=="));  // data after padding
  EXPECT_FALSE(base64_decode("Zg="));       // padding that does not complete the group
  EXPECT_FALSE(base64_decode("===="));
  EXPECT_FALSE(base64_decode("Zm9v\x80"));
}

}  // namespace
}  // namespace evovox::io
