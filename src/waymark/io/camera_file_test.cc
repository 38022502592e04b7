#include <waymark/io/camera_file.h>

#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <waymark/core/error.h>
#include <waymark/io/temp_folder_test.h>

namespace waymark {
namespace {

const std::filesystem::path kOpenCvSample =
    "/usr/share/doc/opencv-doc/examples/data/left_intrinsics.yml";

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

// Every coefficient non-zero and distinct, so a swapped pair shows.
Camera rational_camera() {
  Distortion d;
  d.k1 = 0.41;
  d.k2 = -0.12;
  d.p1 = 0.0013;
  d.p2 = -0.0021;
  d.k3 = 0.017;
  d.k4 = 0.36;
  d.k5 = -0.044;
  d.k6 = 0.0091;
  return Camera(812.25, 809.5, 641.75, 359.125, 1280, 720, d);
}

void expect_same_camera(const Camera& a, const Camera& b) {
  EXPECT_EQ(a.fx_px(), b.fx_px());
  EXPECT_EQ(a.fy_px(), b.fy_px());
  EXPECT_EQ(a.cx_px(), b.cx_px());
  EXPECT_EQ(a.cy_px(), b.cy_px());
  EXPECT_EQ(a.width_px(), b.width_px());
  EXPECT_EQ(a.height_px(), b.height_px());
  EXPECT_EQ(a.distortion().opencv_order(), b.distortion().opencv_order());
}

// Runs `f`, expects FormatError and returns its message.
template <typename F>
std::string format_error_of(F f) {
  try {
    f();
  } catch (const FormatError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected FormatError";
  return "";
}

const char* const kRosFile = R"(image_width: 640
image_height: 480
camera_name: front
camera_matrix:
  rows: 3
  cols: 3
  data: [500.5, 0, 319.5, 0, 501.25, 239.75, 0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.25, 0.075, 0.001, -0.002, -0.0125]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [500.5, 0, 319.5, 0, 0, 501.25, 239.75, 0, 0, 0, 1, 0]
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(LoadCamera, ReadsOpenCvCalibrationSampleUnchanged) {
  ASSERT_TRUE(std::filesystem::exists(kOpenCvSample))
      << kOpenCvSample << " is missing: run scripts/setup.sh (it installs opencv-doc)";
  const Camera camera = load_camera(kOpenCvSample);
  // Values typed from the file's text.
  EXPECT_EQ(camera.width_px(), 640);
  EXPECT_EQ(camera.height_px(), 480);
  EXPECT_DOUBLE_EQ(camera.fx_px(), 5.3591573396163199e+02);
  EXPECT_DOUBLE_EQ(camera.fy_px(), 5.3591573396163199e+02);
  EXPECT_DOUBLE_EQ(camera.cx_px(), 3.4228315473308373e+02);
  EXPECT_DOUBLE_EQ(camera.cy_px(), 2.3557082909788173e+02);
  const Distortion& d = camera.distortion();
  EXPECT_DOUBLE_EQ(d.k1, -2.6637260909660682e-01);
  EXPECT_DOUBLE_EQ(d.k2, -3.8588898922304653e-02);
  EXPECT_DOUBLE_EQ(d.p1, 1.7831947042852964e-03);
  EXPECT_DOUBLE_EQ(d.p2, -2.8122100441115472e-04);
  EXPECT_DOUBLE_EQ(d.k3, 2.3839153080878486e-01);
  EXPECT_EQ(d.k4, 0);
  EXPECT_EQ(d.k5, 0);
  EXPECT_EQ(d.k6, 0);
}

TEST(LoadCamera, RosFileWithStandardYamlDirective) {
  TempFolder folder;
  write_text(folder / "front.yaml", std::string("%YAML 1.2\n---\n") + kRosFile);
  EXPECT_EQ(load_camera(folder / "front.yaml").fy_px(), 501.25);
}

TEST(LoadCamera, ReadsRosCameraInfo) {
  TempFolder folder;
  write_text(folder / "front.yaml", kRosFile);
  const Camera camera = load_camera(folder / "front.yaml");
  EXPECT_EQ(camera.width_px(), 640);
  EXPECT_EQ(camera.height_px(), 480);
  EXPECT_EQ(camera.fx_px(), 500.5);
  EXPECT_EQ(camera.fy_px(), 501.25);
  EXPECT_EQ(camera.cx_px(), 319.5);
  EXPECT_EQ(camera.cy_px(), 239.75);
  EXPECT_EQ(camera.distortion().k1, -0.25);
  EXPECT_EQ(camera.distortion().k2, 0.075);
  EXPECT_EQ(camera.distortion().p1, 0.001);
  EXPECT_EQ(camera.distortion().p2, -0.002);
  EXPECT_EQ(camera.distortion().k3, -0.0125);
}

TEST(SaveCamera, OpenCvRoundTripKeepsAllEightCoefficients) {
  TempFolder folder;
  for (const char* name : {"camera.yml", "camera.xml", "camera.json"}) {
    save_camera_opencv(folder / name, rational_camera());
    SCOPED_TRACE(name);
    expect_same_camera(load_camera(folder / name), rational_camera());
  }
}

TEST(SaveCamera, OpenCvRoundTripOfFiveCoefficientCamera) {
  TempFolder folder;
  Distortion d;
  d.k1 = -0.3;
  d.k3 = 0.125;
  d.p2 = 0.0005;
  const Camera camera(600, 601, 320, 240, 640, 480, d);
  save_camera_opencv(folder / "five.yml", camera);
  expect_same_camera(load_camera(folder / "five.yml"), camera);
}

TEST(SaveCamera, RosRoundTripKeepsAllEightCoefficients) {
  TempFolder folder;
  save_camera_ros(folder / "cam.yaml", rational_camera(), "left_cam");
  expect_same_camera(load_camera(folder / "cam.yaml"), rational_camera());
  std::ifstream in(folder / "cam.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("distortion_model: rational_polynomial"), std::string::npos) << text;
  EXPECT_NE(text.find("camera_name: left_cam"), std::string::npos) << text;
  // Numbers in their shortest exact form, as a person would type them.
  EXPECT_NE(text.find("data: [0.41, -0.12, 0.0013, -0.0021, 0.017, 0.36, -0.044, 0.0091]"),
            std::string::npos)
      << text;
}

TEST(SaveCamera, RosPlumbBobRoundTrip) {
  TempFolder folder;
  write_text(folder / "in.yaml", kRosFile);
  const Camera camera = load_camera(folder / "in.yaml");
  save_camera_ros(folder / "out.yaml", camera, "front");
  expect_same_camera(load_camera(folder / "out.yaml"), camera);
  std::ifstream in(folder / "out.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("distortion_model: plumb_bob"), std::string::npos) << text;
}

TEST(SaveCamera, OpenCvFileStorageReadsWhatWeWrite) {
  TempFolder folder;
  CameraFileExtras extras;
  extras.avg_reprojection_error_px = 0.25;
  extras.per_view_reprojection_errors_px = {0.125, 0.375};
  save_camera_opencv(folder / "cam.yml", rational_camera(), extras);

  cv::FileStorage storage((folder / "cam.yml").string(), cv::FileStorage::READ);
  ASSERT_TRUE(storage.isOpened());
  EXPECT_EQ(static_cast<int>(storage["image_width"]), 1280);
  EXPECT_EQ(static_cast<int>(storage["image_height"]), 720);
  cv::Mat k, d, per_view;
  storage["camera_matrix"] >> k;
  storage["distortion_coefficients"] >> d;
  storage["per_view_reprojection_errors"] >> per_view;
  ASSERT_EQ(k.rows, 3);
  ASSERT_EQ(k.cols, 3);
  EXPECT_EQ(k.at<double>(0, 0), 812.25);
  EXPECT_EQ(k.at<double>(1, 1), 809.5);
  EXPECT_EQ(k.at<double>(0, 2), 641.75);
  EXPECT_EQ(k.at<double>(1, 2), 359.125);
  EXPECT_EQ(k.at<double>(2, 2), 1.0);
  ASSERT_EQ(d.rows, 8);
  ASSERT_EQ(d.cols, 1);
  const double expected_d[8] = {0.41, -0.12, 0.0013, -0.0021, 0.017, 0.36, -0.044, 0.0091};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(d.at<double>(i), expected_d[i]) << i;
  EXPECT_EQ(static_cast<double>(storage["avg_reprojection_error"]), 0.25);
  ASSERT_EQ(per_view.total(), 2u);
  EXPECT_EQ(per_view.at<double>(0), 0.125);
  EXPECT_EQ(per_view.at<double>(1), 0.375);
}

TEST(SaveCamera, InvalidExtrasAreRejectedBeforeWriting) {
  TempFolder folder;
  CameraFileExtras extras;
  extras.per_view_reprojection_errors_px = {0.5, -1.0};
  EXPECT_THROW(save_camera_opencv(folder / "cam.yml", rational_camera(), extras), InvalidArgument);
  EXPECT_FALSE(std::filesystem::exists(folder / "cam.yml"));
}

TEST(SaveCamera, MissingFolderIsIoError) {
  TempFolder folder;
  EXPECT_THROW(save_camera_opencv(folder / "no" / "cam.yml", rational_camera()), IoError);
  EXPECT_THROW(save_camera_ros(folder / "no" / "cam.yaml", rational_camera(), "x"), IoError);
}

TEST(LoadCamera, MissingFileIsIoError) {
  TempFolder folder;
  EXPECT_THROW(load_camera(folder / "absent.yml"), IoError);
  EXPECT_THROW(load_camera(folder.path()), IoError);
}

TEST(LoadCamera, BinaryFileIsNamedAsSuchWithoutItsBytes) {
  TempFolder folder;
  const auto path = folder / "photo.yml";
  // A JPEG's first bytes: what a user gets by passing an image as --camera.
  write_text(path, std::string("\xff\xd8\xff\xe0\x00\x10JFIF\x00\x01", 12));
  try {
    load_camera(path);
    FAIL();
  } catch (const FormatError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("not a text file"), std::string::npos) << message;
    for (const char c : message) EXPECT_GE(static_cast<unsigned char>(c), 0x20) << message;
  }
}

TEST(LoadCamera, RosMissingKeyNamesFileAndKey) {
  TempFolder folder;
  const auto path = folder / "cam.yaml";
  write_text(path, replaced(kRosFile, "image_height: 480\n", ""));
  const std::string message = format_error_of([&] { load_camera(path); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("image_height"), std::string::npos) << message;
}

TEST(LoadCamera, RosWrongShapesAreFormatErrors) {
  TempFolder folder;
  const auto path = folder / "cam.yaml";
  write_text(path, replaced(kRosFile, "  rows: 3\n  cols: 3\n  data: [500.5",
                            "  rows: 2\n  cols: 3\n  data: [500.5"));
  EXPECT_NE(format_error_of([&] { load_camera(path); }).find("camera_matrix"), std::string::npos);

  write_text(path, replaced(kRosFile, "data: [-0.25, 0.075, 0.001, -0.002, -0.0125]",
                            "data: [-0.25, 0.075, 0.001, -0.002]"));
  EXPECT_NE(format_error_of([&] { load_camera(path); }).find("distortion_coefficients"),
            std::string::npos);

  write_text(path, replaced(kRosFile, "  cols: 4\n", "  cols: 3\n"));
  EXPECT_NE(format_error_of([&] { load_camera(path); }).find("projection_matrix"),
            std::string::npos);

  write_text(path, replaced(kRosFile, "image_width: 640", "image_width: wide"));
  EXPECT_NE(format_error_of([&] { load_camera(path); }).find("image_width"), std::string::npos);
}

TEST(LoadCamera, RosUnsupportedDistortionModelIsFormatError) {
  TempFolder folder;
  const auto path = folder / "cam.yaml";
  write_text(path, replaced(kRosFile, "plumb_bob", "equidistant"));
  const std::string message = format_error_of([&] { load_camera(path); });
  EXPECT_NE(message.find("equidistant"), std::string::npos) << message;
  EXPECT_NE(message.find("plumb_bob"), std::string::npos) << message;
}

TEST(LoadCamera, InvalidYamlIsFormatErrorWithLine) {
  TempFolder folder;
  const auto path = folder / "cam.yaml";
  write_text(path, "image_width: 640\ncamera_matrix: [1, 2\n");
  const std::string message = format_error_of([&] { load_camera(path); });
  EXPECT_NE(message.find("line"), std::string::npos) << message;
  write_text(path, "");
  EXPECT_NE(format_error_of([&] { load_camera(path); }).find(path.string()), std::string::npos);
}

TEST(LoadCamera, InvalidCameraValuesAreFormatErrors) {
  TempFolder folder;
  const auto path = folder / "cam.yaml";
  write_text(path, replaced(kRosFile, "data: [500.5, 0, 319.5", "data: [-500.5, 0, 319.5"));
  EXPECT_NE(format_error_of([&] { load_camera(path); }).find(path.string()), std::string::npos);
  write_text(path, replaced(kRosFile, "data: [500.5, 0, 319.5", "data: [500.5, 2, 319.5"));
  EXPECT_NE(format_error_of([&] { load_camera(path); }).find("skew"), std::string::npos);
}

TEST(LoadCamera, OpenCvMissingKeyAndWrongShapeAreFormatErrors) {
  TempFolder folder;
  const auto path = folder / "cam.yml";
  const std::string good =
      "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
      "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
      "   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n"
      "distortion_coefficients: !!opencv-matrix\n   rows: 5\n   cols: 1\n   dt: d\n"
      "   data: [ -0.2, 0.05, 0., 0., 0. ]\n";
  write_text(path, good);
  EXPECT_EQ(load_camera(path).fx_px(), 500.0);

  write_text(path, replaced(good, "image_width: 640\n", ""));
  std::string message = format_error_of([&] { load_camera(path); });
  EXPECT_NE(message.find("image_width"), std::string::npos) << message;
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;

  write_text(path, replaced(replaced(good, "rows: 5\n", "rows: 3\n"), "-0.2, 0.05, ", ""));
  message = format_error_of([&] { load_camera(path); });
  EXPECT_NE(message.find("distortion_coefficients"), std::string::npos) << message;

  write_text(path, replaced(good,
                            "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n"
                            "   dt: d\n   data: [ 500., 0., 320., 0., 500., 240., 0., 0., "
                            "1. ]\n",
                            "camera_matrix: 500\n"));
  message = format_error_of([&] { load_camera(path); });
  EXPECT_NE(message.find("camera_matrix"), std::string::npos) << message;

  write_text(path, "%YAML:1.0\n---\nimage_width: [640\n");
  message = format_error_of([&] { load_camera(path); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
}

// Found by fuzz/camera_file_fuzz (its corpus keeps the input): OpenCV's XML reader crashed on
// a file that ends inside a tag.
TEST(LoadCamera, OpenCvXmlCutOffInsideATagIsFormatError) {
  TempFolder folder;
  const auto path = folder / "cam.xml";
  write_text(path, "<?xml version=\n");
  std::string message = format_error_of([&] { load_camera(path); });
  EXPECT_NE(message.find("</opencv_storage>"), std::string::npos) << message;
  write_text(path, "<?xml version=\"1.0\"?>\n<opencv_storage>\n<image_width a=\n");
  message = format_error_of([&] { load_camera(path); });
  EXPECT_NE(message.find("</opencv_storage>"), std::string::npos) << message;
}

// Found by fuzz/camera_file_fuzz (its corpus keeps the input): OpenCV's YAML parser threw
// std::length_error, which escaped.
TEST(LoadCamera, OpenCvParserFailureOutsideOpenCvErrorsIsFormatError) {
  TempFolder folder;
  const auto path = folder / "cam.yml";
  write_text(path, "%YAML:1.0\n---\nimage_width:\n   rows: 3\n   : 5\n");
  const std::string message = format_error_of([&] { load_camera(path); });
  EXPECT_NE(message.find("not a valid OpenCV FileStorage file"), std::string::npos) << message;
}

// Found by fuzz/camera_file_fuzz (its corpus keeps the input): OpenCV allocated the declared
// shape, 80 GB here, before finding too few numbers.
TEST(LoadCamera, OpenCvHugeMatrixShapeIsFormatError) {
  TempFolder folder;
  const auto path = folder / "cam.yml";
  write_text(path,
             "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
             "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
             "   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n"
             "distortion_coefficients: !!opencv-matrix\n   rows: 5\n   cols: 2000000000\n"
             "   dt: d\n   data: [ -0.2, 0.05, 0., 0., 0. ]\n");
  const std::string message = format_error_of([&] { load_camera(path); });
  EXPECT_NE(message.find("distortion_coefficients"), std::string::npos) << message;
}

// Found by fuzz/camera_file_fuzz (its corpus keeps the input): OpenCV's own assertion escaped.
TEST(LoadCamera, OpenCvTopLevelListIsFormatError) {
  TempFolder folder;
  const auto path = folder / "cam.yml";
  write_text(path, "%YAML:1.0\n- 640\n- 480\n");
  const std::string message = format_error_of([&] { load_camera(path); });
  EXPECT_NE(message.find("top level is not a map"), std::string::npos) << message;
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
}

TEST(LoadCamera, OpenCvYamlWithoutHeaderIsExplained) {
  TempFolder folder;
  const auto path = folder / "cam.yml";
  write_text(path,
             "image_width: 640\nimage_height: 480\n"
             "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
             "   data: [ 500., 0., 320., 0., 500., 240., 0., 0., 1. ]\n");
  const std::string message = format_error_of([&] { load_camera(path); });
  EXPECT_NE(message.find("%YAML:1.0"), std::string::npos) << message;
}

}  // namespace
}  // namespace waymark
