#include <waymark/io/frame_source.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <waymark/core/error.h>
#include <waymark/io/temp_folder_test.h>

namespace waymark {
namespace {

void write_gray_png(const std::filesystem::path& path, int value) {
  ASSERT_TRUE(cv::imwrite(path.string(), cv::Mat(24, 32, CV_8UC1, cv::Scalar(value))));
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

// Frame k is a flat gray of 10 * k + 20, so the order read back can be checked.
void write_video(const std::filesystem::path& path, int frames, double fps) {
  cv::VideoWriter writer(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps,
                         cv::Size(64, 48));
  ASSERT_TRUE(writer.isOpened());
  for (int k = 0; k < frames; ++k) {
    writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(10 * k + 20)));
  }
}

std::vector<Frame> read_all(FrameSource& source) {
  std::vector<Frame> frames;
  while (auto frame = source.next()) frames.push_back(std::move(*frame));
  return frames;
}

TEST(FrameSource, FolderGivesImagesSortedByNameAndIgnoresOtherFiles) {
  TempFolder folder;
  write_gray_png(folder / "b.png", 20);
  write_gray_png(folder / "a.png", 10);
  ASSERT_TRUE(
      cv::imwrite((folder / "c.PNG").string(), cv::Mat(24, 32, CV_8UC3, cv::Scalar(30, 60, 90))));
  write_text(folder / "notes.txt", "not an image");
  FrameSourceOptions options;
  options.images_fps = 10;
  const auto source = open_frame_source({folder.path().string()}, options);
  const std::vector<Frame> frames = read_all(*source);
  ASSERT_EQ(frames.size(), 3u);
  const char* names[] = {"a.png", "b.png", "c.PNG"};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(frames[i].index, i);
    EXPECT_DOUBLE_EQ(frames[i].time_s, i * 0.1);
    EXPECT_EQ(frames[i].source, (folder / names[i]).string());
    EXPECT_EQ(frames[i].gray.type(), CV_8UC1);
    EXPECT_EQ(frames[i].gray.size(), cv::Size(32, 24));
  }
  EXPECT_EQ(frames[0].image.type(), CV_8UC1);
  EXPECT_EQ(frames[0].gray.at<std::uint8_t>(5, 5), 10);
  EXPECT_EQ(frames[1].gray.at<std::uint8_t>(5, 5), 20);
  EXPECT_EQ(frames[2].image.type(), CV_8UC3);
  EXPECT_EQ(frames[2].image.at<cv::Vec3b>(5, 5), cv::Vec3b(30, 60, 90));
  // 0.114 B + 0.587 G + 0.299 R, rounded.
  EXPECT_NEAR(frames[2].gray.at<std::uint8_t>(5, 5), 0.114 * 30 + 0.587 * 60 + 0.299 * 90, 1);
}

TEST(FrameSource, DefaultImageRateIsThirtyFps) {
  TempFolder folder;
  write_gray_png(folder / "0.png", 1);
  write_gray_png(folder / "1.png", 2);
  const auto source = open_frame_source({(folder / "0.png").string(), (folder / "1.png").string()});
  const std::vector<Frame> frames = read_all(*source);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_DOUBLE_EQ(frames[1].time_s, 1.0 / 30.0);
}

// An image that cannot be decoded comes in its place as a frame with an error, and the frames
// after it still come.
TEST(FrameSource, CorruptImageComesAsAFrameWithAnErrorAndTheRestFollow) {
  TempFolder folder;
  write_gray_png(folder / "a.png", 10);
  write_text(folder / "b.jpg", "this is not a jpeg");
  write_gray_png(folder / "c.png", 30);
  const std::vector<Frame> frames = read_all(*open_frame_source({folder.path().string()}));
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_TRUE(frames[0].error.empty()) << frames[0].error;
  EXPECT_NE(frames[1].error.find("b.jpg"), std::string::npos) << frames[1].error;
  EXPECT_TRUE(frames[1].gray.empty());
  EXPECT_EQ(frames[1].index, 1);
  EXPECT_EQ(frames[1].source, (folder / "b.jpg").string());
  EXPECT_TRUE(frames[2].error.empty()) << frames[2].error;
  EXPECT_EQ(frames[2].gray.at<std::uint8_t>(0, 0), 30);
}

// A JPEG cut short decodes with its lower part grey and libjpeg's "Premature end of JPEG file"
// on standard error; that frame is reported as damaged, with libjpeg's words in its error.
TEST(FrameSource, TruncatedJpegIsDamagedNotAPicture) {
  TempFolder folder;
  const std::filesystem::path photo = "/usr/share/doc/opencv-doc/examples/data/left01.jpg";
  ASSERT_TRUE(std::filesystem::exists(photo)) << "opencv-doc is missing: run scripts/setup.sh";
  std::ifstream in(photo, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(folder / "cut.jpg", std::ios::binary) << bytes.substr(0, 2048);
  std::ofstream(folder / "whole.jpg", std::ios::binary) << bytes;
  const std::vector<Frame> frames = read_all(
      *open_frame_source({(folder / "cut.jpg").string(), (folder / "whole.jpg").string()}));
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_NE(frames[0].error.find("damaged"), std::string::npos) << frames[0].error;
  EXPECT_NE(frames[0].error.find("Premature end of JPEG file"), std::string::npos)
      << frames[0].error;
  EXPECT_TRUE(frames[0].gray.empty());
  EXPECT_TRUE(frames[1].error.empty()) << frames[1].error;
  EXPECT_EQ(frames[1].gray.size(), cv::Size(640, 480));
}

// Found by fuzz/image_file_fuzz (its corpus keeps the input): OpenCV gave this file, DICOM's
// mark after its preamble and nothing more, to GDCM, whose failed assert() ended the process.
TEST(FrameSource, DicomFileIsAFrameWithAnErrorNotACrash) {
  TempFolder folder;
  std::ofstream(folder / "scan.png", std::ios::binary) << std::string(128, '\0') << "DICM";
  write_gray_png(folder / "z.png", 30);
  const std::vector<Frame> frames = read_all(*open_frame_source({folder.path().string()}));
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_NE(frames[0].error.find("DICOM"), std::string::npos) << frames[0].error;
  EXPECT_TRUE(frames[0].gray.empty());
  EXPECT_EQ(frames[0].source, (folder / "scan.png").string());
  EXPECT_TRUE(frames[1].error.empty()) << frames[1].error;
  EXPECT_EQ(frames[1].index, 1);
}

TEST(FrameSource, EveryTakesEveryNthFrameAndKeepsIndices) {
  TempFolder folder;
  for (int i = 0; i < 5; ++i) write_gray_png(folder / (std::to_string(i) + ".png"), i);
  FrameSourceOptions options;
  options.every = 2;
  options.images_fps = 4;
  const std::vector<Frame> frames = read_all(*open_frame_source({folder.path().string()}, options));
  ASSERT_EQ(frames.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(frames[i].index, 2 * i);
    EXPECT_DOUBLE_EQ(frames[i].time_s, 2 * i / 4.0);
    EXPECT_EQ(frames[i].gray.at<std::uint8_t>(0, 0), 2 * i);
  }
}

TEST(FrameSource, SkippedCorruptImageIsNotDecoded) {
  TempFolder folder;
  write_gray_png(folder / "a.png", 10);
  write_text(folder / "b.jpg", "corrupt");
  write_gray_png(folder / "c.png", 30);
  FrameSourceOptions options;
  options.every = 2;
  EXPECT_EQ(read_all(*open_frame_source({folder.path().string()}, options)).size(), 2u);
}

TEST(FrameSource, VideoFramesInOrderWithIncreasingTime) {
  TempFolder folder;
  const auto video = folder / "clip.avi";
  write_video(video, 12, 10.0);
  const std::vector<Frame> frames = read_all(*open_frame_source({video.string()}));
  ASSERT_EQ(frames.size(), 12u);
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(frames[k].index, k);
    EXPECT_EQ(frames[k].source, video.string() + "#" + std::to_string(k));
    EXPECT_EQ(frames[k].image.type(), CV_8UC3);
    EXPECT_EQ(frames[k].gray.type(), CV_8UC1);
    EXPECT_NEAR(frames[k].gray.at<std::uint8_t>(24, 32), 10 * k + 20, 3) << k;
    // Written at 10 fps, so the container says 0.1 s apart.
    EXPECT_NEAR(frames[k].time_s, 0.1 * k, 1e-6) << k;
    if (k > 0) {
      EXPECT_GT(frames[k].time_s, frames[k - 1].time_s);
    }
  }
}

// opencv-doc's Megamind.avi, 270 frames at a constant 23.976 fps: FFmpeg stamps its first frame
// 41.7 ms and its last 0. Frame k is k / 23.976 s after the first, the last one included.
TEST(FrameSource, VideoTimeCountsFromTheFirstFrame) {
  const std::filesystem::path video = "/usr/share/doc/opencv-doc/examples/data/Megamind.avi";
  ASSERT_TRUE(std::filesystem::exists(video)) << "opencv-doc is missing: run scripts/setup.sh";
  const std::vector<Frame> frames = read_all(*open_frame_source({video.string()}));
  ASSERT_EQ(frames.size(), 270u);
  const double period_s = 1001.0 / 24000.0;  // 23.976 fps
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_NEAR(frames[k].time_s, k * period_s, 1e-3) << "frame " << k;
  }
}

TEST(FrameSource, VideoWithEvery) {
  TempFolder folder;
  const auto video = folder / "clip.avi";
  write_video(video, 10, 10.0);
  FrameSourceOptions options;
  options.every = 3;
  const std::vector<Frame> frames = read_all(*open_frame_source({video.string()}, options));
  ASSERT_EQ(frames.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(frames[i].index, 3 * i);
    EXPECT_EQ(frames[i].source, video.string() + "#" + std::to_string(3 * i));
    EXPECT_NEAR(frames[i].gray.at<std::uint8_t>(24, 32), 30 * i + 20, 3) << i;
  }
}

TEST(FrameSource, SeveralInputsPlayInTurnWithTimeNeverDecreasing) {
  TempFolder folder;
  const auto video = folder / "clip.avi";
  write_video(video, 3, 10.0);
  write_gray_png(folder / "still.png", 5);
  FrameSourceOptions options;
  options.images_fps = 2;
  const std::vector<Frame> frames = read_all(*open_frame_source(
      {(folder / "still.png").string(), video.string(), (folder / "still.png").string()}, options));
  ASSERT_EQ(frames.size(), 5u);
  const double expected_s[] = {0.0, 0.5, 0.6, 0.7, 1.2};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(frames[i].index, i);
    EXPECT_NEAR(frames[i].time_s, expected_s[i], 1e-6) << i;
  }
  EXPECT_EQ(frames[1].source, video.string() + "#0");
}

TEST(FrameSource, BadInputsAreErrorsNamingThem) {
  TempFolder folder;
  const auto expect_io_error = [](const std::vector<std::string>& inputs,
                                  const std::string& named) {
    try {
      open_frame_source(inputs);
      ADD_FAILURE() << "expected IoError for " << named;
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
    }
  };
  expect_io_error({(folder / "missing.png").string()}, "missing.png");
  write_text(folder / "readme.txt", "text");
  expect_io_error({folder.path().string()}, folder.path().string());
  expect_io_error({(folder / "readme.txt").string()}, "readme.txt");
  write_text(folder / "broken.avi", "not a video at all");
  expect_io_error({(folder / "broken.avi").string()}, "broken.avi");
}

TEST(FrameSource, CameraThatIsNotThereIsIoError) {
  try {
    open_frame_source({"camera:63"});
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("camera:63"), std::string::npos) << e.what();
  }
}

TEST(FrameSource, InvalidArgumentsAreRejected) {
  EXPECT_THROW(open_frame_source({}), InvalidArgument);
  EXPECT_THROW(open_frame_source({"camera:"}), InvalidArgument);
  EXPECT_THROW(open_frame_source({"camera:front"}), InvalidArgument);
  EXPECT_THROW(open_frame_source({"camera:-1"}), InvalidArgument);
  EXPECT_THROW(open_frame_source({"camera:1x"}), InvalidArgument);
  FrameSourceOptions options;
  options.every = 0;
  EXPECT_THROW(options.validate(), InvalidArgument);
  options = {};
  options.images_fps = 0;
  EXPECT_THROW(options.validate(), InvalidArgument);
  options.images_fps = std::nan("");
  EXPECT_THROW(options.validate(), InvalidArgument);
}

}  // namespace
}  // namespace waymark
