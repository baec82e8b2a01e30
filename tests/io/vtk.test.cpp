// SPDX-License-Identifier: MIT
// VTK XML output: in every encoding (inline base64, appended raw, appended zlib) the arrays read
// back to the input, 2D data is padded with z = 0, the cells are one vertex per particle, and a
// series lists every frame in frames.pvd. tests/io/read_frames.py checks the same files with
// VTK 9's own reader.
#include "silt/io/vtk.hpp"

#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "io/vtu_reader.hpp"
#include "support/temp_folder.hpp"

namespace {

namespace fs = std::filesystem;
using silt::Vec;

using silt::io::VtkEncoding;

/// The DataArray element with the given Name: its attributes and its decoded values.
template <class T>
std::vector<T> decode_array(const std::string& xml, const std::string& name,
                            std::string* attributes = nullptr) {
  const auto arrays = silt::test::read_vtu(xml);
  const auto array = arrays.find(name);
  REQUIRE(array != arrays.end());
  if (attributes != nullptr) *attributes = array->second.attributes;
  return array->second.values<T>();
}

/// The encodings this build writes: all three with SILT_WITH_ZLIB.
std::vector<VtkEncoding> encodings() {
  std::vector<VtkEncoding> out;
  for (const auto& [name, encoding] : silt::io::vtk_encoding_names)
    if (silt::io::vtk_encoding_available(encoding)) out.push_back(encoding);
  return out;
}

/// The format attribute a DataArray has in `encoding`.
std::string format_of(VtkEncoding encoding) {
  return encoding == VtkEncoding::inline_base64 ? "format=\"binary\"" : "format=\"appended\"";
}

// Folders named silt_test_io_vtk_<case>.
struct TempFolder : silt::test::TempFolder {
  explicit TempFolder(const std::string& name) : silt::test::TempFolder("io_vtk_" + name, false) {}
};
using silt::test::read_all;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("base64 encodes RFC 4648 test vectors and decodes them back") {
  const std::vector<std::pair<std::string, std::string>> vectors = {{"", ""},
                                                                    {"f", "Zg=="},
                                                                    {"fo", "Zm8="},
                                                                    {"foo", "Zm9v"},
                                                                    {"foob", "Zm9vYg=="},
                                                                    {"fooba", "Zm9vYmE="},
                                                                    {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, encoded] : vectors) {
    const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(plain.data()),
                                              plain.size());
    CHECK(silt::io::detail::base64_encode(bytes) == encoded);
    const std::vector<std::uint8_t> decoded = silt::io::detail::base64_decode(encoded);
    CHECK(std::string(decoded.begin(), decoded.end()) == plain);
  }
  CHECK_THROWS_AS(silt::io::detail::base64_decode("Zm9"), std::invalid_argument);
  CHECK_THROWS_AS(silt::io::detail::base64_decode("Zm9v!A=="), std::invalid_argument);
  CHECK_THROWS_AS(silt::io::detail::base64_decode("Z==="), std::invalid_argument);
}

TEST_CASE("a 3D frame holds the points, vertex cells and every field type") {
  const std::vector<Vec<3, double>> points = {{0.0, 1.0, 2.0}, {-1.5, 1e-9, 3.25}, {7, 8, 9}};
  const std::vector<double> density = {1000.0, 1000.5, 999.25};
  const std::vector<float> pressure = {0.1F, -2.0F, 3e5F};
  const std::vector<std::int32_t> ids = {-7, 0, std::numeric_limits<std::int32_t>::max()};
  const std::vector<std::uint8_t> kinds = {0, 1, 255};
  const std::vector<std::int8_t> phases = {-128, 0, 127};
  const std::vector<std::uint32_t> cells = {1, 2, 4000000000U};
  const std::vector<std::int64_t> keys = {-1, 0, std::numeric_limits<std::int64_t>::max()};
  const std::vector<std::uint64_t> big = {0, 1, std::numeric_limits<std::uint64_t>::max()};
  const std::vector<Vec<3, float>> velocity = {{1, 2, 3}, {4, 5, 6}, {-7, -8, -9}};

  silt::io::VtuFrame frame(points);
  frame.add_scalar("density", density);
  frame.add_scalar("pressure", std::span<const float>(pressure));
  frame.add_scalar("id", ids);
  frame.add_scalar("kind", kinds);
  frame.add_scalar("phase", phases);
  frame.add_scalar("cell", cells);
  frame.add_scalar("key", keys);
  frame.add_scalar("big", big);
  frame.add_vector("velocity", velocity);
  CHECK(frame.point_count() == 3);
  for (const VtkEncoding encoding : encodings()) {
    INFO("encoding " << static_cast<int>(encoding));
    const std::string xml = frame.xml(encoding);

    CHECK(xml.starts_with(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\""));
    CHECK(xml.find("header_type=\"UInt64\"") != std::string::npos);
    CHECK(xml.find("byte_order=\"" +
                   std::string(std::endian::native == std::endian::little ? "Little" : "Big") +
                   "Endian\"") != std::string::npos);
    CHECK(xml.find("<Piece NumberOfPoints=\"3\" NumberOfCells=\"3\">") != std::string::npos);

    std::string attributes;
    CHECK(decode_array<double>(xml, "Points", &attributes) ==
          std::vector<double>{0, 1, 2, -1.5, 1e-9, 3.25, 7, 8, 9});
    CHECK(attributes.find("type=\"Float64\"") != std::string::npos);
    CHECK(attributes.find("NumberOfComponents=\"3\"") != std::string::npos);
    CHECK(attributes.find(format_of(encoding)) != std::string::npos);
    CHECK(decode_array<double>(xml, "density") == density);
    CHECK(decode_array<float>(xml, "pressure", &attributes) == pressure);
    CHECK(attributes.find("type=\"Float32\"") != std::string::npos);
    CHECK(decode_array<std::int32_t>(xml, "id", &attributes) == ids);
    CHECK(attributes.find("type=\"Int32\"") != std::string::npos);
    CHECK(decode_array<std::uint8_t>(xml, "kind", &attributes) == kinds);
    CHECK(attributes.find("type=\"UInt8\"") != std::string::npos);
    CHECK(decode_array<std::int8_t>(xml, "phase", &attributes) == phases);
    CHECK(attributes.find("type=\"Int8\"") != std::string::npos);
    CHECK(decode_array<std::uint32_t>(xml, "cell", &attributes) == cells);
    CHECK(attributes.find("type=\"UInt32\"") != std::string::npos);
    CHECK(decode_array<std::int64_t>(xml, "key", &attributes) == keys);
    CHECK(attributes.find("type=\"Int64\"") != std::string::npos);
    CHECK(decode_array<std::uint64_t>(xml, "big", &attributes) == big);
    CHECK(attributes.find("type=\"UInt64\"") != std::string::npos);
    CHECK(decode_array<float>(xml, "velocity", &attributes) ==
          std::vector<float>{1, 2, 3, 4, 5, 6, -7, -8, -9});
    CHECK(attributes.find("NumberOfComponents=\"3\"") != std::string::npos);

    CHECK(decode_array<std::int64_t>(xml, "connectivity") == std::vector<std::int64_t>{0, 1, 2});
    CHECK(decode_array<std::int64_t>(xml, "offsets") == std::vector<std::int64_t>{1, 2, 3});
    CHECK(decode_array<std::uint8_t>(xml, "types") ==
          std::vector<std::uint8_t>{1, 1, 1});  // VTK_VERTEX
  }
  CHECK(frame.xml() == frame.xml(VtkEncoding::appended_raw));  // the default
}

TEST_CASE("appended frames hold one raw section after the XML, at increasing offsets") {
  // 5000 doubles: 40000 bytes, more than one 32 KiB zlib piece; 4096 doubles fill one exactly.
  std::vector<Vec<2, double>> points(5000);
  std::vector<double> ramp(5000), exact(4096);
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = Vec<2, double>(0.01 * double(i), 1.0);
    ramp[i] = 0.5 * double(i);
  }
  for (std::size_t i = 0; i < exact.size(); ++i) exact[i] = double(i % 7);
  silt::io::VtuFrame frame(points);
  frame.add_scalar("ramp", ramp);
  const std::vector<Vec<2, double>> few(exact.size(), Vec<2, double>::Zero());
  silt::io::VtuFrame full_piece(few);
  full_piece.add_scalar("exact", exact);
  const std::string base64 = frame.xml(VtkEncoding::inline_base64);
  const std::string raw = frame.xml(VtkEncoding::appended_raw);
  for (const VtkEncoding encoding : encodings()) {
    INFO("encoding " << static_cast<int>(encoding));
    const std::string xml = frame.xml(encoding);
    CHECK(decode_array<double>(xml, "ramp") == ramp);
    CHECK(decode_array<double>(full_piece.xml(encoding), "exact") == exact);
    const std::size_t appended = xml.find("<AppendedData encoding=\"raw\">\n   _");
    if (encoding == VtkEncoding::inline_base64) {
      CHECK(appended == std::string::npos);
      continue;
    }
    REQUIRE(appended != std::string::npos);
    CHECK(xml.find("</UnstructuredGrid>") < appended);  // the XML first, then the data
    std::uint64_t previous = 0;
    std::size_t arrays = 0;
    for (std::size_t at = xml.find("offset=\""); at < appended;
         at = xml.find("offset=\"", at + 1)) {
      const std::uint64_t offset = std::stoull(xml.substr(at + 8));
      CHECK((arrays == 0 ? offset == 0 : offset > previous));
      previous = offset;
      ++arrays;
    }
    CHECK(arrays == 5);  // ramp, Points, connectivity, offsets, types
  }
  // Raw is the bytes themselves, base64 a third more; zlib compresses the regular arrays.
  CHECK(raw.size() < base64.size() * 0.8);
  if (silt::io::vtk_encoding_available(VtkEncoding::zlib)) {
    const std::string zlib = frame.xml(VtkEncoding::zlib);
    CHECK(zlib.find("compressor=\"vtkZLibDataCompressor\"") != std::string::npos);
    CHECK(zlib.size() < raw.size() / 2);
  }
}

TEST_CASE("zlib frames need SILT_WITH_ZLIB") {
#ifdef SILT_WITH_ZLIB
  CHECK(silt::io::vtk_encoding_available(VtkEncoding::zlib));
#else
  CHECK_FALSE(silt::io::vtk_encoding_available(VtkEncoding::zlib));
  const silt::io::VtuFrame frame(std::vector<Vec<2, double>>(3));
  CHECK_THROWS_AS(frame.xml(VtkEncoding::zlib), std::invalid_argument);
  CHECK_THROWS_AS(silt::io::VtkSeries("unused", VtkEncoding::zlib), std::invalid_argument);
#endif
  CHECK(silt::io::vtk_encoding_available(VtkEncoding::appended_raw));
  CHECK(silt::io::vtk_encoding_available(VtkEncoding::inline_base64));
}

TEST_CASE("2D points and vectors are padded with z = 0") {
  const std::vector<Vec<2, float>> points = {{1, 2}, {3, 4}};
  const Eigen::Matrix<double, 2, Eigen::Dynamic> velocity{{0.5, -0.5}, {1.5, -1.5}};
  silt::io::VtuFrame frame{std::span<const Vec<2, float>>(points)};
  frame.add_vector("velocity", velocity);
  frame.add_vector("force", std::span<const Vec<2, float>>(points));
  for (const VtkEncoding encoding : encodings()) {
    const std::string xml = frame.xml(encoding);
    std::string attributes;
    CHECK(decode_array<float>(xml, "Points", &attributes) == std::vector<float>{1, 2, 0, 3, 4, 0});
    CHECK(attributes.find("type=\"Float32\"") != std::string::npos);
    CHECK(decode_array<double>(xml, "velocity") == std::vector<double>{0.5, 1.5, 0, -0.5, -1.5, 0});
    CHECK(decode_array<float>(xml, "force") == std::vector<float>{1, 2, 0, 3, 4, 0});
  }
}

TEST_CASE("a frame rejects fields of the wrong length, without name or twice") {
  const std::vector<Vec<2, double>> points(4, Vec<2, double>::Zero());
  silt::io::VtuFrame frame(points);
  CHECK_THROWS_AS(frame.add_scalar("short", std::vector<double>(3)), std::invalid_argument);
  CHECK_THROWS_AS(frame.add_scalar("", std::vector<double>(4)), std::invalid_argument);
  frame.add_scalar("rho", std::vector<double>(4));
  CHECK_THROWS_AS(frame.add_scalar("rho", std::vector<int>(4)), std::invalid_argument);
  frame.add_scalar("a<\"&\">", std::vector<int>(4));
  CHECK(frame.xml().find("Name=\"a&lt;&quot;&amp;&quot;&gt;\"") != std::string::npos);

  const silt::io::VtuFrame empty(std::vector<Vec<3, double>>{});
  for (const VtkEncoding encoding : encodings()) {
    CHECK(empty.xml(encoding).find("NumberOfPoints=\"0\" NumberOfCells=\"0\"") !=
          std::string::npos);
    CHECK(decode_array<double>(empty.xml(encoding), "Points").empty());
  }
}

TEST_CASE("a series writes frames under frames/ and lists each in frames.pvd") {
  const TempFolder folder("series");
  silt::io::VtkSeries series(folder.path / "run", VtkEncoding::inline_base64);
  CHECK(series.frames_written() == 0);
  CHECK_FALSE(fs::exists(folder.path / "run"));  // created on the first write

  const std::vector<double> times = {0.0, 0.5, 1.25};
  std::vector<std::string> xmls;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::vector<Vec<2, double>> points(k + 1, Vec<2, double>(double(k), 1.0));
    silt::io::VtuFrame frame(points);
    frame.add_scalar("k", std::vector<int>(k + 1, int(k)));
    series.write(times[k], frame);
    xmls.push_back(frame.xml(VtkEncoding::inline_base64));
    CHECK(series.frames_written() == k + 1);
  }
  const std::string pvd = read_all(folder.path / "run" / "frames.pvd");
  CHECK(pvd.find("<VTKFile type=\"Collection\" version=\"1.0\"") != std::string::npos);
  CHECK(count(pvd, "<DataSet ") == 3);
  CHECK(pvd.find("timestep=\"0\" group=\"\" part=\"0\" file=\"frames/frame_000000.vtu\"") !=
        std::string::npos);
  CHECK(pvd.find("timestep=\"0.5\" group=\"\" part=\"0\" file=\"frames/frame_000001.vtu\"") !=
        std::string::npos);
  CHECK(pvd.find("timestep=\"1.25\" group=\"\" part=\"0\" file=\"frames/frame_000002.vtu\"") !=
        std::string::npos);
  for (std::size_t k = 0; k < times.size(); ++k) {
    CHECK(read_all(folder.path / "run" / silt::io::VtkSeries::frame_path(k)) == xmls[k]);
  }
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(folder.path)) {
    CHECK(entry.path().extension() != ".tmp");
    files += entry.is_regular_file() ? 1 : 0;
  }
  CHECK(files == 4);  // frames.pvd and three frames
  CHECK_THROWS_AS(series.write(std::nan(""), silt::io::VtuFrame(std::vector<Vec<2, double>>{})),
                  std::invalid_argument);
}

TEST_CASE("a series over pieces: each writes its .vtu, piece 0 the .pvtu and frames.pvd") {
  const TempFolder folder("pieces");
  silt::io::VtkSeries piece0(folder.path / "run", VtkEncoding::appended_raw, 0, 2);
  silt::io::VtkSeries piece1(folder.path / "run", VtkEncoding::appended_raw, 1, 2);
  const std::vector<Vec<2, double>> points0(3, Vec<2, double>(0.0, 1.0));
  const std::vector<Vec<2, double>> points1(2, Vec<2, double>(1.0, 1.0));
  silt::io::VtuFrame frame0(points0), frame1(points1);
  frame0.add_scalar("k", std::vector<int>(3, 0));
  frame1.add_scalar("k", std::vector<int>(2, 1));
  piece1.write(0.5, frame1);
  piece0.write(0.5, frame0);
  const fs::path frames = folder.path / "run" / "frames";
  CHECK(read_all(frames / "frame_000000_0.vtu") == frame0.xml());
  CHECK(read_all(frames / "frame_000000_1.vtu") == frame1.xml());
  const std::string pvtu = read_all(frames / "frame_000000.pvtu");
  CHECK(pvtu.find("<VTKFile type=\"PUnstructuredGrid\"") != std::string::npos);
  CHECK(pvtu.find("<PDataArray type=\"Int32\" Name=\"k\" NumberOfComponents=\"1\"/>") !=
        std::string::npos);
  CHECK(pvtu.find("<Piece Source=\"frame_000000_0.vtu\"/>") != std::string::npos);
  CHECK(pvtu.find("<Piece Source=\"frame_000000_1.vtu\"/>") != std::string::npos);
  const std::string pvd = read_all(folder.path / "run" / "frames.pvd");
  CHECK(pvd.find("file=\"frames/frame_000000.pvtu\"") != std::string::npos);
  CHECK_THROWS_AS(silt::io::VtkSeries(folder.path, VtkEncoding::appended_raw, 2, 2),
                  std::invalid_argument);
}
