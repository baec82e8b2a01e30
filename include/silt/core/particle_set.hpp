// SPDX-License-Identifier: MIT
/// @file
/// Structure-of-arrays particle storage holding exactly the fields named at compile time.
#pragma once

#include <cstddef>
#include <silt/core/detail/type_list.hpp>
#include <silt/core/fields.hpp>
#include <silt/core/types.hpp>
#include <span>
#include <tuple>
#include <vector>

namespace silt {

/// One contiguous array per field tag.
template <int Dim, class Scalar, class Tag>
struct FieldColumn {
  using value_type = typename Tag::template type<Dim, Scalar>;
  std::vector<value_type> values;
};

template <int Dim, class Scalar, class FieldList>
class ParticleSet;

/// Particle arrays for the tags in `detail::TypeList<Tags...>`; `get<Tag>()` returns the array.
template <int Dim, class Scalar, class... Tags>
class ParticleSet<Dim, Scalar, detail::TypeList<Tags...>> {
 public:
  using field_list = detail::TypeList<Tags...>;

  /// Whether this set stores field Tag.
  template <class Tag>
  static constexpr bool has = detail::contains_v<Tag, Tags...>;

  template <class Tag>
  [[nodiscard]] auto& get() {
    static_assert(has<Tag>, "silt::ParticleSet: this solver has no such particle field");
    return std::get<FieldColumn<Dim, Scalar, Tag>>(columns_).values;
  }
  template <class Tag>
  [[nodiscard]] const auto& get() const {
    static_assert(has<Tag>, "silt::ParticleSet: this solver has no such particle field");
    return std::get<FieldColumn<Dim, Scalar, Tag>>(columns_).values;
  }

  [[nodiscard]] std::size_t size() const { return std::get<0>(columns_).values.size(); }

  /// Resizes every field to n particles (new entries value-initialised).
  void resize(std::size_t n) {
    (std::get<FieldColumn<Dim, Scalar, Tags>>(columns_).values.resize(n), ...);
  }

  /// Keeps the particles whose keep[i] is true, in order, dropping the others from every field;
  /// returns the number dropped.
  std::size_t keep_only(const std::vector<unsigned char>& keep) {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < keep.size(); ++i) {
      if (!keep[i]) continue;
      if (kept != i)
        (move_entry(std::get<FieldColumn<Dim, Scalar, Tags>>(columns_).values, i, kept), ...);
      ++kept;
    }
    const std::size_t dropped = size() - kept;
    resize(kept);
    return dropped;
  }

  /// Appends every particle of `other` after this set's.
  void append(const ParticleSet& other) {
    (append_column(std::get<FieldColumn<Dim, Scalar, Tags>>(columns_).values,
                   std::get<FieldColumn<Dim, Scalar, Tags>>(other.columns_).values),
     ...);
  }

  /// Calls f(tag, array) for every field, in declaration order.
  template <class F>
  void for_each_field(F&& f) {
    (f(Tags{}, std::get<FieldColumn<Dim, Scalar, Tags>>(columns_).values), ...);
  }
  template <class F>
  void for_each_field(F&& f) const {
    (f(Tags{}, std::get<FieldColumn<Dim, Scalar, Tags>>(columns_).values), ...);
  }

  /// Bytes of field storage per particle (the sum of the element sizes).
  static constexpr std::size_t bytes_per_particle() {
    return (0 + ... + sizeof(typename Tags::template type<Dim, Scalar>));
  }

 private:
  template <class T>
  static void append_column(std::vector<T>& column, const std::vector<T>& more) {
    column.insert(column.end(), more.begin(), more.end());
  }
  template <class T>
  static void move_entry(std::vector<T>& column, std::size_t from, std::size_t to) {
    column[to] = column[from];
  }

  std::tuple<FieldColumn<Dim, Scalar, Tags>...> columns_;
};

}  // namespace silt
