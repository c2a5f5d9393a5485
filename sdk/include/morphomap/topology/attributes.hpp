#pragma once
// Typed, named attribute columns. A column lives on darts or on the i-cells of one dimension;
// cell columns are indexed by cell id (every dart of a cell carries the same id).
//
// What happens to values when the topology changes is part of the contract:
// - a cell that an unsew splits in two: the new cell receives a copy of every value of the old one;
// - two cells that a sew merges: the column's MergePolicy decides (see MergePolicy).

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <istream>
#include <memory>
#include <ostream>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "morphomap/topology/dart.hpp"

namespace morphomap {

/// What a sew does when it merges two cells that both carry a value. `first` is the cell of the
/// first dart given to sew(i, d, e), `second` the cell of e.
enum class MergePolicy : std::uint8_t {
  keep_first,   ///< the merged cell keeps the value of d's cell (the default)
  keep_second,  ///< the merged cell takes the value of e's cell
  average,      ///< (first + second) / 2, for arithmetic and glm vector types
  custom,       ///< a user function merge(first&, const second&) set on the column
};

const char* to_string(MergePolicy policy);

/// Stable names for the value types that cross plugin boundaries and files.
template <class T>
std::string attribute_type_name() {
  if constexpr (std::is_same_v<T, float>)
    return "float";
  else if constexpr (std::is_same_v<T, double>)
    return "double";
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return "int32";
  else if constexpr (std::is_same_v<T, std::uint32_t>)
    return "uint32";
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return "int64";
  else if constexpr (std::is_same_v<T, std::uint8_t>)
    return "uint8";
  else if constexpr (std::is_same_v<T, glm::vec2>)
    return "vec2";
  else if constexpr (std::is_same_v<T, glm::vec3>)
    return "vec3";
  else if constexpr (std::is_same_v<T, glm::vec4>)
    return "vec4";
  else if constexpr (std::is_same_v<T, glm::dvec3>)
    return "dvec3";
  else
    return typeid(T).name();
}

template <class T>
concept Averageable = requires(T a, T b) {
  { (a + b) * 0.5f } -> std::convertible_to<T>;
};

class AttributeColumnBase {
 public:
  AttributeColumnBase(std::string name, std::string type_name, MergePolicy policy)
      : name_(std::move(name)), type_name_(std::move(type_name)), policy_(policy) {}
  virtual ~AttributeColumnBase() = default;

  const std::string& name() const { return name_; }
  const std::string& type_name() const { return type_name_; }
  MergePolicy merge_policy() const { return policy_; }
  void set_merge_policy(MergePolicy policy);

  virtual std::size_t size() const = 0;
  virtual void resize(std::size_t n) = 0;
  /// Copies the value of slot `from` into slot `to` (a split).
  virtual void copy(std::uint32_t from, std::uint32_t to) = 0;
  /// Merges the value of `second` into `first` following the policy (a sew).
  virtual void merge(std::uint32_t first, std::uint32_t second) = 0;
  /// A sew that joins more than two cells into one: `first` is d's cell, `second` e's cell (may
  /// equal first), `others` the rest. keep_first keeps first, keep_second takes second, average
  /// takes the mean of all of them, custom folds merge(first, second) then merge(first, other) in
  /// order.
  virtual void merge_all(std::uint32_t first, std::uint32_t second,
                         const std::vector<std::uint32_t>& others) = 0;
  /// Resets a slot to the default value (a fresh cell).
  virtual void reset(std::uint32_t slot) = 0;
  virtual std::unique_ptr<AttributeColumnBase> clone() const = 0;
  /// Moves slots so that new[i] = old[order[i]] (compaction).
  virtual void permute(const std::vector<std::uint32_t>& order) = 0;
  virtual std::size_t memory_bytes() const = 0;
  virtual bool is_trivially_serializable() const = 0;
  virtual void write(std::ostream& out) const = 0;
  virtual void read(std::istream& in, std::size_t n) = 0;

 protected:
  virtual bool supports_average() const = 0;
  virtual bool has_custom_merge() const = 0;
  AttributeColumnBase(const AttributeColumnBase&) = default;

 private:
  std::string name_;
  std::string type_name_;
  MergePolicy policy_;
};

template <class T>
class AttributeColumn final : public AttributeColumnBase {
 public:
  using MergeFunction = std::function<void(T& first, const T& second)>;

  AttributeColumn(std::string name, MergePolicy policy)
      : AttributeColumnBase(std::move(name), attribute_type_name<T>(), policy) {}

  std::vector<T>& values() { return values_; }
  const std::vector<T>& values() const { return values_; }
  T& operator[](std::uint32_t slot) { return values_[slot]; }
  const T& operator[](std::uint32_t slot) const { return values_[slot]; }

  /// Sets the function used by MergePolicy::custom and selects that policy.
  void set_merge_function(MergeFunction f) {
    merge_function_ = std::move(f);
    set_merge_policy(MergePolicy::custom);
  }

  std::size_t size() const override { return values_.size(); }
  // A column sized for the first time keeps an eighth more room: address space only until used, so
  // the cells a tear adds (split vertices) do not copy every column of a big map on its first
  // tear. Past that room it doubles, as std::vector would.
  void resize(std::size_t n) override {
    if (n > values_.capacity()) values_.reserve(std::max(n + n / 8, 2 * values_.capacity()));
    values_.resize(n);
  }
  void copy(std::uint32_t from, std::uint32_t to) override { values_[to] = values_[from]; }
  void reset(std::uint32_t slot) override { values_[slot] = T{}; }
  void merge(std::uint32_t first, std::uint32_t second) override {
    switch (merge_policy()) {
      case MergePolicy::keep_first:
        break;
      case MergePolicy::keep_second:
        values_[first] = values_[second];
        break;
      case MergePolicy::average:
        if constexpr (Averageable<T>) values_[first] = T((values_[first] + values_[second]) * 0.5f);
        break;
      case MergePolicy::custom:
        if (merge_function_) merge_function_(values_[first], values_[second]);
        break;
    }
  }
  void merge_all(std::uint32_t first, std::uint32_t second,
                 const std::vector<std::uint32_t>& others) override {
    switch (merge_policy()) {
      case MergePolicy::keep_first:
        break;
      case MergePolicy::keep_second:
        values_[first] = values_[second];
        break;
      case MergePolicy::average:
        if constexpr (Averageable<T>) {
          T sum = values_[first];
          std::size_t n = 1;
          if (second != first) {
            sum = T(sum + values_[second]);
            ++n;
          }
          for (const auto o : others) sum = T(sum + values_[o]);
          n += others.size();
          values_[first] = T(sum * (1.0f / static_cast<float>(n)));
        }
        break;
      case MergePolicy::custom:
        if (merge_function_) {
          if (second != first) merge_function_(values_[first], values_[second]);
          for (const auto o : others) merge_function_(values_[first], values_[o]);
        }
        break;
    }
  }
  std::unique_ptr<AttributeColumnBase> clone() const override {
    return std::make_unique<AttributeColumn<T>>(*this);
  }
  void permute(const std::vector<std::uint32_t>& order) override {
    std::vector<T> moved(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) moved[i] = std::move(values_[order[i]]);
    values_ = std::move(moved);
  }
  std::size_t memory_bytes() const override { return values_.capacity() * sizeof(T); }
  bool is_trivially_serializable() const override { return std::is_trivially_copyable_v<T>; }
  void write(std::ostream& out) const override {
    if constexpr (std::is_trivially_copyable_v<T>)
      out.write(reinterpret_cast<const char*>(values_.data()),
                static_cast<std::streamsize>(values_.size() * sizeof(T)));
  }
  void read(std::istream& in, std::size_t n) override {
    values_.resize(n);
    if constexpr (std::is_trivially_copyable_v<T>)
      in.read(reinterpret_cast<char*>(values_.data()), static_cast<std::streamsize>(n * sizeof(T)));
  }

 protected:
  bool supports_average() const override { return Averageable<T>; }
  bool has_custom_merge() const override { return static_cast<bool>(merge_function_); }

 private:
  std::vector<T> values_;
  MergeFunction merge_function_;
};

// The common columns are instantiated once, in the SDK: their code (and vtables) live in the SDK's
// library, not in whichever pack happened to create the column first.
extern template class AttributeColumn<float>;
extern template class AttributeColumn<double>;
extern template class AttributeColumn<std::int32_t>;
extern template class AttributeColumn<std::uint32_t>;
extern template class AttributeColumn<std::int64_t>;
extern template class AttributeColumn<std::uint8_t>;
extern template class AttributeColumn<glm::vec2>;
extern template class AttributeColumn<glm::vec3>;
extern template class AttributeColumn<glm::vec4>;
extern template class AttributeColumn<glm::dvec3>;

}  // namespace morphomap
