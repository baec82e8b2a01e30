// SPDX-License-Identifier: MIT
/// @file
/// A reader for the .vtu files io/vtk.hpp writes, in each of their encodings (inline base64,
/// appended raw, appended zlib where the test is built with SILT_WITH_ZLIB), for the tests: it
/// checks the structure it relies on (UInt64 headers, every offset and size) with REQUIREs.
#pragma once

#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <map>
#include <silt/io/detail/base64.hpp>
#include <string>
#include <string_view>
#include <vector>

#ifdef SILT_WITH_ZLIB
#include <zlib.h>
#endif

namespace silt::test {

/// One DataArray of a .vtu file: its attributes and the bytes of its values.
struct VtuArray {
  std::string type;        ///< VTK type name (Float64, UInt8, ...)
  int components = 0;      ///< NumberOfComponents
  std::string format;      ///< binary (inline base64) or appended
  std::string attributes;  ///< the element's opening tag, as written
  std::vector<std::uint8_t> bytes;

  /// The values as T (whose size must divide the byte count).
  template <class T>
  [[nodiscard]] std::vector<T> values() const {
    REQUIRE(bytes.size() % sizeof(T) == 0);
    std::vector<T> out(bytes.size() / sizeof(T));
    if (!out.empty()) std::memcpy(out.data(), bytes.data(), bytes.size());
    return out;
  }
};

namespace detail {

/// The value of attribute `name` in an opening tag ("" when absent).
inline std::string attribute(std::string_view tag, std::string_view name) {
  const std::string key = " " + std::string(name) + "=\"";
  const std::size_t at = tag.find(key);
  if (at == std::string_view::npos) return "";
  const std::size_t begin = at + key.size();
  return std::string(tag.substr(begin, tag.find('"', begin) - begin));
}

inline std::uint64_t read_uint64(std::string_view data, std::size_t at) {
  REQUIRE(at + sizeof(std::uint64_t) <= data.size());
  std::uint64_t value = 0;
  std::memcpy(&value, data.data() + at, sizeof value);
  return value;
}

/// The values of one block at data[at]: a UInt64 byte count and the bytes, or with `zlib` VTK's
/// compression header and the compressed pieces.
inline std::vector<std::uint8_t> read_block(std::string_view data, std::size_t at, bool zlib) {
  if (!zlib) {
    const std::uint64_t count = read_uint64(data, at);
    REQUIRE(at + 8 + count <= data.size());
    const auto* begin = reinterpret_cast<const std::uint8_t*>(data.data() + at + 8);
    return {begin, begin + count};
  }
#ifdef SILT_WITH_ZLIB
  const std::uint64_t pieces = read_uint64(data, at);
  const std::uint64_t piece_size = read_uint64(data, at + 8);
  const std::uint64_t last_size = read_uint64(data, at + 16);
  std::size_t compressed_at = at + 24 + 8 * pieces;
  std::vector<std::uint8_t> out;
  for (std::uint64_t k = 0; k < pieces; ++k) {
    const std::uint64_t compressed = read_uint64(data, at + 24 + 8 * k);
    const std::uint64_t size = k + 1 == pieces && last_size != 0 ? last_size : piece_size;
    REQUIRE(compressed_at + compressed <= data.size());
    std::vector<std::uint8_t> piece(size);
    uLongf length = static_cast<uLongf>(size);
    REQUIRE(uncompress(piece.data(), &length,
                       reinterpret_cast<const Bytef*>(data.data() + compressed_at),
                       static_cast<uLong>(compressed)) == Z_OK);
    REQUIRE(length == size);
    out.insert(out.end(), piece.begin(), piece.end());
    compressed_at += compressed;
  }
  return out;
#else
  FAIL("a zlib frame, but this test is built without SILT_WITH_ZLIB");
  return {};
#endif
}

}  // namespace detail

/// Every DataArray of a .vtu file's text, by Name.
inline std::map<std::string, VtuArray> read_vtu(std::string_view file) {
  REQUIRE(file.starts_with("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\""));
  const std::size_t vtk_file = file.find("<VTKFile");
  const std::string_view root = file.substr(vtk_file, file.find('>', vtk_file) - vtk_file);
  REQUIRE(detail::attribute(root, "header_type") == "UInt64");
  const bool zlib = detail::attribute(root, "compressor") == "vtkZLibDataCompressor";
  REQUIRE((zlib || detail::attribute(root, "compressor").empty()));
  // The XML part ends where the appended data begins (raw bytes may hold anything).
  const std::size_t appended_tag = file.find("<AppendedData encoding=\"raw\">");
  const std::string_view xml = file.substr(0, appended_tag);
  std::string_view data;
  if (appended_tag != std::string_view::npos) {
    const std::size_t underscore = file.find('_', appended_tag);
    REQUIRE(underscore != std::string_view::npos);
    data = file.substr(underscore + 1);
    REQUIRE(file.ends_with("\n  </AppendedData>\n</VTKFile>\n"));
  }
  std::map<std::string, VtuArray> arrays;
  for (std::size_t at = xml.find("<DataArray"); at != std::string_view::npos;
       at = xml.find("<DataArray", at + 1)) {
    const std::size_t close = xml.find('>', at);
    REQUIRE(close != std::string_view::npos);
    VtuArray array;
    array.attributes = std::string(xml.substr(at, close + 1 - at));
    array.type = detail::attribute(array.attributes, "type");
    array.components = std::stoi(detail::attribute(array.attributes, "NumberOfComponents"));
    array.format = detail::attribute(array.attributes, "format");
    if (array.format == "binary") {
      REQUIRE_FALSE(zlib);
      const std::size_t end = xml.find("</DataArray>", close);
      REQUIRE(end != std::string_view::npos);
      const std::vector<std::uint8_t> stream =
          silt::io::detail::base64_decode(xml.substr(close + 1, end - close - 1));
      array.bytes = detail::read_block(
          std::string_view(reinterpret_cast<const char*>(stream.data()), stream.size()), 0, false);
      REQUIRE(array.bytes.size() + 8 == stream.size());
    } else {
      REQUIRE(array.format == "appended");
      REQUIRE(array.attributes.ends_with("/>"));
      REQUIRE(appended_tag != std::string_view::npos);
      array.bytes = detail::read_block(
          data, std::stoull(detail::attribute(array.attributes, "offset")), zlib);
    }
    const std::string name = detail::attribute(array.attributes, "Name");
    REQUIRE(arrays.count(name) == 0);
    arrays.emplace(name, std::move(array));
  }
  return arrays;
}

}  // namespace silt::test
