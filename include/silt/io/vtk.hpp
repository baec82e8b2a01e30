// SPDX-License-Identifier: MIT
/// @file
/// ParaView output: particle frames as VTK XML UnstructuredGrid files (.vtu), and a time series
/// as a ParaView collection (.pvd) listing the frames.
///
/// Layout follows the VTK XML file format (version 1.0, header_type UInt64). Each array is one
/// binary block, stored in one of three ways (VtkEncoding):
///  - appended_raw (the default): every DataArray names an offset into one
///    `<AppendedData encoding="raw">` section after the XML, which holds each block as a UInt64
///    byte count and the values in host byte order, back to back;
///  - inline_base64: each DataArray holds its block (byte count and values) as base64 text;
///  - zlib: appended, each block zlib-compressed in 32 KiB pieces behind VTK's compression
///    header (piece count, piece size, size of the last partial piece, compressed sizes; all
///    UInt64), with compressor="vtkZLibDataCompressor". Only where SILT_WITH_ZLIB is defined
///    (the examples' CMake option SILT_USE_ZLIB): the headers need zlib for nothing else.
/// Raw is about 25% smaller than base64 and needs no decoding; zlib is smaller still but costs
/// time to write (docs/validation.md's frame sizes). Each particle is one VTK_VERTEX cell, so
/// ParaView draws the points directly.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <ranges>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "silt/core/types.hpp"
#include "silt/io/atomic_file.hpp"
#include "silt/io/detail/base64.hpp"

#ifdef SILT_WITH_ZLIB
#include <zlib.h>
#endif

namespace silt::io {

/// How a frame stores its arrays (see the file comment).
enum class VtkEncoding {
  appended_raw,   ///< one raw appended section: the default
  inline_base64,  ///< base64 text inside each DataArray
  zlib,           ///< appended, zlib-compressed (only with SILT_WITH_ZLIB)
};

/// Whether this build can write `encoding` (zlib needs SILT_WITH_ZLIB).
[[nodiscard]] constexpr bool vtk_encoding_available(VtkEncoding encoding) {
#ifdef SILT_WITH_ZLIB
  (void)encoding;
  return true;
#else
  return encoding != VtkEncoding::zlib;
#endif
}

/// The encodings by the names of the examples' --frame-encoding: raw, base64, zlib.
inline constexpr std::pair<std::string_view, VtkEncoding> vtk_encoding_names[] = {
    {"raw", VtkEncoding::appended_raw},
    {"base64", VtkEncoding::inline_base64},
    {"zlib", VtkEncoding::zlib}};

namespace detail {

/// The VTK type name of an arithmetic type: Float32, Float64, Int8 ... UInt64.
template <class T>
constexpr std::string_view vtk_type_name() {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "VTK arrays hold numbers");
  if constexpr (std::is_floating_point_v<T>) {
    static_assert(sizeof(T) == 4 || sizeof(T) == 8, "VTK has Float32 and Float64 only");
    return sizeof(T) == 4 ? "Float32" : "Float64";
  } else if constexpr (std::is_signed_v<T>) {
    constexpr std::string_view names[] = {"Int8", "Int16", "", "Int32", "", "", "", "Int64"};
    return names[sizeof(T) - 1];
  } else {
    constexpr std::string_view names[] = {"UInt8", "UInt16", "", "UInt32", "", "", "", "UInt64"};
    return names[sizeof(T) - 1];
  }
}

/// True for silt::Vec<Dim, Scalar>.
template <class T>
inline constexpr bool is_vec = false;
template <class Scalar, int Dim>
inline constexpr bool is_vec<Eigen::Matrix<Scalar, Dim, 1>> = (Dim == 2 || Dim == 3);

/// Appends text with the XML attribute specials (& < > ") escaped.
inline void append_xml_escaped(std::string& out, std::string_view text) {
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
}

/// Appends the bytes of a UInt64 in host byte order.
inline void append_uint64(std::string& out, std::uint64_t value) {
  char bytes[sizeof value];
  std::memcpy(bytes, &value, sizeof value);
  out.append(bytes, sizeof value);
}

/// Appends the zlib form of a block's values (without their byte count): VTK's compression
/// header, then the pieces, each compressed on its own.
inline void append_zlib_block(std::string& out, std::span<const std::uint8_t> values) {
#ifdef SILT_WITH_ZLIB
  constexpr std::size_t piece = 32768;  // VTK's default block size
  const std::size_t pieces = (values.size() + piece - 1) / piece;
  std::vector<std::vector<std::uint8_t>> compressed(pieces);
  for (std::size_t k = 0; k < pieces; ++k) {
    const std::size_t begin = k * piece;
    const auto length = static_cast<uLong>(std::min(piece, values.size() - begin));
    uLongf size = compressBound(length);
    compressed[k].resize(size);
    if (compress2(compressed[k].data(), &size, values.data() + begin, length,
                  Z_DEFAULT_COMPRESSION) != Z_OK)
      throw std::runtime_error("VtuFrame: zlib compression failed");
    compressed[k].resize(size);
  }
  append_uint64(out, pieces);
  append_uint64(out, piece);
  append_uint64(out, values.size() % piece);  // 0: the last piece is full
  for (const auto& c : compressed) append_uint64(out, c.size());
  for (const auto& c : compressed) out.append(reinterpret_cast<const char*>(c.data()), c.size());
#else
  (void)out;
  (void)values;
  throw std::invalid_argument("VtuFrame: zlib frames need a build with SILT_WITH_ZLIB");
#endif
}

/// The VTK binary stream (a UInt64 byte count, then the values in host byte order) of count
/// tuples of components values; value(i, c) gives component c of tuple i as a T.
template <class T, class ValueAt>
std::vector<std::uint8_t> vtk_binary(std::size_t count, int components, const ValueAt& value) {
  const std::uint64_t byte_count = count * static_cast<std::size_t>(components) * sizeof(T);
  std::vector<std::uint8_t> bytes(sizeof byte_count + byte_count);
  std::memcpy(bytes.data(), &byte_count, sizeof byte_count);
  std::uint8_t* dst = bytes.data() + sizeof byte_count;
  for (std::size_t i = 0; i < count; ++i) {
    for (int c = 0; c < components; ++c, dst += sizeof(T)) {
      const T v = value(i, c);
      std::memcpy(dst, &v, sizeof(T));
    }
  }
  return bytes;
}

}  // namespace detail

/// One particle frame as a VTK XML UnstructuredGrid (.vtu): points, one VTK_VERTEX cell per
/// particle, and named point data. 2D points and vectors are padded with z = 0.
class VtuFrame {
 public:
  /// A frame of the given particle positions.
  template <int Dim, class Scalar>
  explicit VtuFrame(std::span<const Vec<Dim, Scalar>> points) : point_count_(points.size()) {
    points_ = vector_array<Dim, Scalar>("Points", points.size(),
                                        [&](std::size_t i, int c) { return points[i][c]; });
  }
  /// A frame of the positions in a contiguous range of Vec (e.g. std::vector<Vec<2, double>>).
  template <std::ranges::contiguous_range Range>
  requires detail::is_vec<std::ranges::range_value_t<Range>>
  explicit VtuFrame(const Range& points)
      : VtuFrame(std::span<const std::ranges::range_value_t<Range>>(points)) {}
  /// A frame of the positions stored as the columns of a Dim x N matrix.
  template <int Dim, class Scalar>
  explicit VtuFrame(const Eigen::Matrix<Scalar, Dim, Eigen::Dynamic>& points)
      : point_count_(static_cast<std::size_t>(points.cols())) {
    points_ = vector_array<Dim, Scalar>(
        "Points", point_count_, [&](std::size_t i, int c) { return points(c, Eigen::Index(i)); });
  }

  /// Adds a scalar point field; T is float, double or an 8-, 16-, 32- or 64-bit integer.
  template <class T>
  void add_scalar(std::string name, std::span<const T> values) {
    check_field(name, values.size());
    fields_.push_back(
        {std::move(name), detail::vtk_type_name<T>(), 1,
         detail::vtk_binary<T>(values.size(), 1, [&](std::size_t i, int) { return values[i]; })});
  }
  /// Adds a scalar point field from a contiguous range (e.g. std::vector<double>).
  template <std::ranges::contiguous_range Range>
  requires std::is_arithmetic_v<std::ranges::range_value_t<Range>>
  void add_scalar(std::string name, const Range& values) {
    add_scalar(std::move(name), std::span<const std::ranges::range_value_t<Range>>(values));
  }
  /// Adds a scalar point field from an Eigen column vector.
  template <class T>
  void add_scalar(std::string name, const Eigen::Matrix<T, Eigen::Dynamic, 1>& values) {
    add_scalar(std::move(name), std::span<const T>(values.data(), std::size_t(values.size())));
  }

  /// Adds a vector point field with 3 components (2D vectors padded with z = 0).
  template <int Dim, class Scalar>
  void add_vector(std::string name, std::span<const Vec<Dim, Scalar>> values) {
    check_field(name, values.size());
    fields_.push_back(vector_array<Dim, Scalar>(
        std::move(name), values.size(), [&](std::size_t i, int c) { return values[i][c]; }));
  }
  /// Adds a vector point field from a contiguous range of Vec.
  template <std::ranges::contiguous_range Range>
  requires detail::is_vec<std::ranges::range_value_t<Range>>
  void add_vector(std::string name, const Range& values) {
    add_vector(std::move(name), std::span<const std::ranges::range_value_t<Range>>(values));
  }
  /// Adds a vector point field stored as the columns of a Dim x N matrix.
  template <int Dim, class Scalar>
  void add_vector(std::string name, const Eigen::Matrix<Scalar, Dim, Eigen::Dynamic>& values) {
    check_field(name, static_cast<std::size_t>(values.cols()));
    fields_.push_back(vector_array<Dim, Scalar>(
        std::move(name), point_count_,
        [&](std::size_t i, int c) { return values(c, Eigen::Index(i)); }));
  }

  /// Number of particles (points, and cells).
  [[nodiscard]] std::size_t point_count() const { return point_count_; }

  /// The whole .vtu file in the given encoding (binary data follows the XML unless
  /// inline_base64). Throws std::invalid_argument for an encoding the build lacks
  /// (vtk_encoding_available).
  [[nodiscard]] std::string xml(VtkEncoding encoding = VtkEncoding::appended_raw) const {
    if (!vtk_encoding_available(encoding))
      throw std::invalid_argument("VtuFrame: zlib frames need a build with SILT_WITH_ZLIB");
    const std::size_t n = point_count_;
    const Array connectivity{
        "connectivity", "Int64", 1,
        detail::vtk_binary<std::int64_t>(n, 1, [](std::size_t i, int) { return std::int64_t(i); })};
    const Array offsets{"offsets", "Int64", 1,
                        detail::vtk_binary<std::int64_t>(
                            n, 1, [](std::size_t i, int) { return std::int64_t(i + 1); })};
    const Array types{"types", "UInt8", 1,
                      detail::vtk_binary<std::uint8_t>(n, 1, [](std::size_t, int) {
                        return std::uint8_t{1};  // VTK_VERTEX
                      })};
    std::size_t size = 1024 + encoded_size(points_) + 2 * encoded_size(connectivity) + 2 * n;
    for (const Array& field : fields_) size += 256 + field.name.size() + encoded_size(field);
    std::string out;
    out.reserve(size);
    out +=
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"";
    out += std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
    out += "\" header_type=\"UInt64\"";
    if (encoding == VtkEncoding::zlib) out += " compressor=\"vtkZLibDataCompressor\"";
    out += ">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"";
    out += std::to_string(n) + "\" NumberOfCells=\"" + std::to_string(n) + "\">\n";
    // Appended encodings: the blocks in the order of their DataArrays, each at its offset.
    std::string appended;
    const auto add = [&](const Array& array) { append_array(out, array, encoding, appended); };
    out += "      <PointData>\n";
    for (const Array& field : fields_) add(field);
    out += "      </PointData>\n      <Points>\n";
    add(points_);
    out += "      </Points>\n      <Cells>\n";
    add(connectivity);
    add(offsets);
    add(types);
    out += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";
    if (encoding != VtkEncoding::inline_base64) {
      out += "  <AppendedData encoding=\"raw\">\n   _";
      out += appended;
      out += "\n  </AppendedData>\n";
    }
    out += "</VTKFile>\n";
    return out;
  }

  /// A parallel file (.pvtu) over pieces of frames with this frame's arrays, each piece a
  /// .vtu at `sources` (relative to the .pvtu): how ParaView reads one frame of a
  /// distributed run.
  [[nodiscard]] std::string pvtu(std::span<const std::string> sources) const {
    std::string out =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" "
        "byte_order=\"";
    out += std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
    out += "\" header_type=\"UInt64\">\n  <PUnstructuredGrid GhostLevel=\"0\">\n";
    const auto declare = [&](const Array& array) {
      out += "      <PDataArray type=\"";
      out += array.type;
      out += "\" Name=\"";
      detail::append_xml_escaped(out, array.name);
      out += "\" NumberOfComponents=\"" + std::to_string(array.components) + "\"/>\n";
    };
    out += "    <PPointData>\n";
    for (const Array& field : fields_) declare(field);
    out += "    </PPointData>\n    <PPoints>\n";
    declare(points_);
    out += "    </PPoints>\n";
    for (const std::string& source : sources) {
      out += "    <Piece Source=\"";
      detail::append_xml_escaped(out, source);
      out += "\"/>\n";
    }
    out += "  </PUnstructuredGrid>\n</VTKFile>\n";
    return out;
  }

 private:
  struct Array {
    std::string name;
    std::string_view type;  // VTK type name
    int components;
    std::vector<std::uint8_t> bytes;  // the binary stream, before base64
  };

  template <int Dim, class Scalar, class ValueAt>
  static Array vector_array(std::string name, std::size_t count, const ValueAt& value) {
    static_assert(Dim == 2 || Dim == 3, "VTK output supports 2D and 3D");
    return {std::move(name), detail::vtk_type_name<Scalar>(), 3,
            detail::vtk_binary<Scalar>(count, 3, [&](std::size_t i, int c) {
              return c < Dim ? Scalar(value(i, c)) : Scalar(0);
            })};
  }
  void check_field(const std::string& name, std::size_t count) const {
    if (name.empty()) throw std::invalid_argument("VtuFrame: a field needs a name");
    if (count != point_count_) {
      throw std::invalid_argument("VtuFrame: field '" + name + "' has " + std::to_string(count) +
                                  " values for " + std::to_string(point_count_) + " points");
    }
    for (const Array& field : fields_) {
      if (field.name == name) throw std::invalid_argument("VtuFrame: field '" + name + "' twice");
    }
  }
  static std::size_t encoded_size(const Array& array) { return (array.bytes.size() + 2) / 3 * 4; }
  /// Appends the DataArray element of array to out: with its data as base64 (inline_base64),
  /// or naming the offset in `appended` at which its block is added.
  static void append_array(std::string& out, const Array& array, VtkEncoding encoding,
                           std::string& appended) {
    out += "        <DataArray type=\"";
    out += array.type;
    out += "\" Name=\"";
    detail::append_xml_escaped(out, array.name);
    out += "\" NumberOfComponents=\"" + std::to_string(array.components);
    switch (encoding) {
      case VtkEncoding::inline_base64:
        out += "\" format=\"binary\">\n          ";
        detail::base64_encode_append(out, array.bytes);
        out += "\n        </DataArray>\n";
        return;
      case VtkEncoding::appended_raw:
        out += "\" format=\"appended\" offset=\"" + std::to_string(appended.size()) + "\"/>\n";
        appended.append(reinterpret_cast<const char*>(array.bytes.data()), array.bytes.size());
        return;
      case VtkEncoding::zlib:
        out += "\" format=\"appended\" offset=\"" + std::to_string(appended.size()) + "\"/>\n";
        detail::append_zlib_block(appended, std::span(array.bytes).subspan(sizeof(std::uint64_t)));
        return;
    }
  }

  std::size_t point_count_ = 0;
  Array points_;
  std::vector<Array> fields_;
};

/// A time series for ParaView: <out_dir>/frames.pvd listing <out_dir>/frames/frame_NNNNNN.vtu.
class VtkSeries {
 public:
  /// A series written under out_dir in the given encoding; the folders are created on the
  /// first write. Throws std::invalid_argument for an encoding the build lacks.
  /// With `pieces` > 1 each of that many processes writes piece `piece` of every frame
  /// (frames/frame_NNNNNN_<piece>.vtu), and piece 0 also the frame's .pvtu over the pieces and
  /// frames.pvd listing the .pvtu files.
  explicit VtkSeries(std::filesystem::path out_dir,
                     VtkEncoding encoding = VtkEncoding::appended_raw, int piece = 0,
                     int pieces = 1)
      : out_dir_(std::move(out_dir)), encoding_(encoding), piece_(piece), pieces_(pieces) {
    if (!vtk_encoding_available(encoding))
      throw std::invalid_argument("VtkSeries: zlib frames need a build with SILT_WITH_ZLIB");
    if (pieces < 1 || piece < 0 || piece >= pieces)
      throw std::invalid_argument("VtkSeries: piece " + std::to_string(piece) + " of " +
                                  std::to_string(pieces) + " pieces");
  }

  /// Writes the next frame atomically, then rewrites frames.pvd (atomically) to list every
  /// frame written so far; ParaView can open the series while the run goes on.
  void write(double time, const VtuFrame& frame) {
    if (!std::isfinite(time)) throw std::invalid_argument("VtkSeries: time must be finite");
    if (times_.empty()) std::filesystem::create_directories(out_dir_ / "frames");
    const std::size_t k = times_.size();
    if (pieces_ == 1) {
      write_file_atomically(out_dir_ / frame_path(k), frame.xml(encoding_));
    } else {
      write_file_atomically(out_dir_ / piece_path(k, piece_), frame.xml(encoding_));
      if (piece_ == 0) {
        std::vector<std::string> sources;
        for (int p = 0; p < pieces_; ++p) sources.push_back(piece_path(k, p).filename().string());
        write_file_atomically(out_dir_ / listed_path(k), frame.pvtu(sources));
      }
    }
    times_.push_back(time);
    if (piece_ != 0) return;
    std::string pvd =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"";
    pvd += std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
    pvd += "\" header_type=\"UInt64\">\n  <Collection>\n";
    for (std::size_t k = 0; k < times_.size(); ++k) {
      char buffer[32];
      const auto end = std::to_chars(buffer, buffer + sizeof buffer, times_[k]).ptr;
      pvd += "    <DataSet timestep=\"" + std::string(buffer, end) +
             "\" group=\"\" part=\"0\" file=\"";
      detail::append_xml_escaped(pvd, listed_path(k).generic_string());
      pvd += "\"/>\n";
    }
    pvd += "  </Collection>\n</VTKFile>\n";
    write_file_atomically(pvd_path(), pvd);
  }

  /// Number of frames written.
  [[nodiscard]] std::size_t frames_written() const { return times_.size(); }
  /// The collection file, <out_dir>/frames.pvd.
  [[nodiscard]] std::filesystem::path pvd_path() const { return out_dir_ / "frames.pvd"; }
  /// Path of frame k relative to out_dir: frames/frame_%06d.vtu.
  [[nodiscard]] static std::filesystem::path frame_path(std::size_t k) {
    return std::filesystem::path("frames") / (frame_stem(k) + ".vtu");
  }
  /// The file frames.pvd lists for frame k: frame_path(k), or over pieces its .pvtu.
  [[nodiscard]] std::filesystem::path listed_path(std::size_t k) const {
    return pieces_ == 1 ? frame_path(k)
                        : std::filesystem::path("frames") / (frame_stem(k) + ".pvtu");
  }
  /// Path of piece p of frame k relative to out_dir: frames/frame_%06d_<p>.vtu.
  [[nodiscard]] static std::filesystem::path piece_path(std::size_t k, int p) {
    return std::filesystem::path("frames") / (frame_stem(k) + "_" + std::to_string(p) + ".vtu");
  }

 private:
  [[nodiscard]] static std::string frame_stem(std::size_t k) {
    std::string digits = std::to_string(k);
    if (digits.size() < 6) digits.insert(0, 6 - digits.size(), '0');
    return "frame_" + digits;
  }

  std::filesystem::path out_dir_;
  VtkEncoding encoding_;
  int piece_;
  int pieces_;
  std::vector<double> times_;
};

}  // namespace silt::io
