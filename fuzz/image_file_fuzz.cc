// Image files as the CLI opens them (io/frame_source.h): the input is the file's bytes, written
// to a scratch file and read through open_frame_source, so OpenCV's imread picks the decoder
// from the content (PNG, JPEG, BMP, TIFF, WebP, PNM, ...) as it does for a user's file. A frame
// must come back either decoded, with its grey image the size of the picture, or with `error`
// set and no pixels; nothing may throw. The decoders belong to OpenCV and the image libraries,
// so a crash inside them is theirs, but what waymark does around them (the damage messages
// caught from standard error, the size limit, the conversion to grey) is fuzzed here.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <optional>
#include <span>

#include <waymark/io/frame_source.h>

#include "fuzz_check.h"
#include "scratch_folder.h"

// A small header can declare a picture of a gigapixel, which OpenCV would allocate before
// finding the data missing. Each run should take milliseconds and stay far below the fuzzer's
// memory limit, so the decoders refuse pictures over 4 megapixels here (OpenCV reads this
// setting on its first decode).
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "4194304", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const waymark::fuzz::ScratchFolder folder("image_file");
  const auto path = folder.write("frame.png", std::span(data, size));
  const std::unique_ptr<waymark::FrameSource> source = waymark::open_frame_source({path.string()});
  const std::optional<waymark::Frame> frame = source->next();
  waymark::fuzz::check(frame.has_value(), "an image file gives one frame");
  if (frame->error.empty()) {
    waymark::fuzz::check(!frame->image.empty() && frame->gray.type() == CV_8UC1 &&
                             frame->gray.size() == frame->image.size(),
                         "a decoded frame has a grey image of the picture's size");
  } else {
    waymark::fuzz::check(frame->image.empty() && frame->gray.empty(),
                         "a frame that failed to decode has no pixels");
  }
  waymark::fuzz::check(!source->next().has_value(), "an image file gives only one frame");
  return 0;
}
