#include <waymark/io/internal/decoder_messages.h>

#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace waymark::internal {
namespace {

TEST(DecoderMessages, TakesWhatIsWrittenToStandardErrorAsOneLine) {
  const std::string messages = decoder_messages_of([] {
    std::fputs("Premature end of JPEG file\n", stderr);
    const char raw[] = "written to the descriptor\n";
    ASSERT_EQ(::write(STDERR_FILENO, raw, sizeof raw - 1), static_cast<ssize_t>(sizeof raw - 1));
  });
  EXPECT_EQ(messages, "Premature end of JPEG file; written to the descriptor");
}

TEST(DecoderMessages, NothingWrittenIsEmpty) {
  EXPECT_EQ(decoder_messages_of([] {}), "");
}

// Standard error is the terminal's again afterwards, also when the decoder throws: a second
// capture sees only its own text.
TEST(DecoderMessages, StandardErrorIsRestoredAfterAThrow) {
  EXPECT_THROW(decoder_messages_of([] {
                 std::fputs("first\n", stderr);
                 throw std::runtime_error("decoder failed");
               }),
               std::runtime_error);
  EXPECT_EQ(decoder_messages_of([] { std::fputs("second\n", stderr); }), "second");
}

}  // namespace
}  // namespace waymark::internal
