#pragma once
// What image decoders print while they work. libjpeg and libpng, inside OpenCV, report damage
// they decode around ("Premature end of JPEG file", "Corrupt JPEG data: 12 extraneous bytes")
// as text on the process's standard error and still return a picture, partly grey. Catching
// that text is the only way to learn that a frame was not decoded whole, and it keeps the
// libraries' words out of the user's terminal.

#include <functional>
#include <string>

namespace waymark::internal {

// Runs `decode` with file descriptor 2 pointing at a temporary file and returns what was
// written there (empty when nothing was), with line breaks turned into "; ". Not for use while
// other threads write to standard error: their text would be taken too.
std::string decoder_messages_of(const std::function<void()>& decode);

}  // namespace waymark::internal
