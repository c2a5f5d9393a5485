#include "studio/outlet_summary.hpp"

#include <algorithm>
#include <cstring>
#include <sstream>

#include <glm/vec3.hpp>

namespace morphomap::host::studio {
namespace {

constexpr std::size_t kFirst = 8;  // entries shown

std::string text_of(double x) {
  std::ostringstream out;
  out.precision(9);
  out << x;
  return out.str();
}
std::string text_of(std::int64_t x) {
  return std::to_string(x);
}
std::string text_of(std::uint32_t x) {
  return std::to_string(x);
}
std::string text_of(const glm::vec3& v) {
  return "(" + text_of(double{v.x}) + ", " + text_of(double{v.y}) + ", " + text_of(double{v.z}) +
         ")";
}
std::string text_of(const PointPair& p) {
  return "(" + std::to_string(p.a) + ", " + std::to_string(p.b) + ")";
}

// What a value is: its size, its first entries and, for numbers, its range.
struct Shape {
  std::size_t size = 0;
  nlohmann::json first = nlohmann::json::array();
  std::optional<double> min, max, value;
};

template <class T>
Shape list_shape(const std::vector<T>& items, bool numeric) {
  Shape s;
  s.size = items.size();
  for (std::size_t i = 0; i < items.size() && i < kFirst; ++i) s.first.push_back(text_of(items[i]));
  if constexpr (std::is_arithmetic_v<T>) {
    if (numeric && !items.empty()) {
      const auto [lo, hi] = std::minmax_element(items.begin(), items.end());
      s.min = static_cast<double>(*lo);
      s.max = static_cast<double>(*hi);
    }
  }
  return s;
}

// `number`: the value a condition compares; `ranged`: it also has a min and a max (a number).
Shape scalar_shape(std::string text, std::optional<double> number = {}, bool ranged = false) {
  Shape s;
  s.size = 1;
  s.first.push_back(std::move(text));
  s.value = number;
  if (ranged) s.min = s.max = number;
  return s;
}

std::optional<Shape> shape_of(const PortSlot& slot) {
  const std::any& v = slot.value;
  if (const auto* b = std::any_cast<bool>(&v))
    return scalar_shape(*b ? "true" : "false", *b ? 1.0 : 0.0);
  if (const auto* i = std::any_cast<std::int64_t>(&v))
    return scalar_shape(text_of(*i), static_cast<double>(*i), true);
  if (const auto* r = std::any_cast<double>(&v)) return scalar_shape(text_of(*r), *r, true);
  if (const auto* s = std::any_cast<std::string>(&v)) return scalar_shape(*s);
  if (const auto* p = std::any_cast<glm::vec3>(&v)) return scalar_shape(text_of(*p));
  if (const auto* l = std::any_cast<Ints>(&v)) return list_shape(*l, true);
  if (const auto* l = std::any_cast<Reals>(&v)) return list_shape(*l, true);
  if (const auto* l = std::any_cast<PointPairs>(&v)) return list_shape(*l, false);
  if (const auto* l = std::any_cast<Darts>(&v)) return list_shape(*l, false);
  if (const auto* c = std::any_cast<Cells>(&v)) return list_shape(c->darts, false);
  return std::nullopt;
}

void feed(std::uint64_t& h, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
}

template <class T>
void feed_list(std::uint64_t& h, const std::vector<T>& items) {
  const std::size_t n = items.size();
  feed(h, &n, sizeof n);
  if (!items.empty()) feed(h, items.data(), items.size() * sizeof(T));
}

}  // namespace

nlohmann::json summarize(const std::string& outlet, const PortSlot& slot) {
  nlohmann::json j{{"outlet", outlet}, {"type", slot.type}};
  const std::optional<Shape> shape = shape_of(slot);
  if (!shape) {
    j["size"] = 0;
    j["first"] = nlohmann::json::array({"(a value of type " + slot.type + ")"});
    return j;
  }
  j["size"] = shape->size;
  j["first"] = shape->first;
  if (shape->min) j["min"] = *shape->min;
  if (shape->max) j["max"] = *shape->max;
  return j;
}

std::uint64_t value_fingerprint(const PortSlot& slot) {
  std::uint64_t h = 1469598103934665603ull;
  const std::any& v = slot.value;
  if (const auto* b = std::any_cast<bool>(&v)) feed(h, b, sizeof *b);
  if (const auto* i = std::any_cast<std::int64_t>(&v)) feed(h, i, sizeof *i);
  if (const auto* r = std::any_cast<double>(&v)) feed(h, r, sizeof *r);
  if (const auto* s = std::any_cast<std::string>(&v)) feed(h, s->data(), s->size());
  if (const auto* p = std::any_cast<glm::vec3>(&v)) feed(h, p, sizeof *p);
  if (const auto* l = std::any_cast<Ints>(&v)) feed_list(h, *l);
  if (const auto* l = std::any_cast<Reals>(&v)) feed_list(h, *l);
  if (const auto* l = std::any_cast<PointPairs>(&v)) feed_list(h, *l);
  if (const auto* l = std::any_cast<Darts>(&v)) feed_list(h, *l);
  if (const auto* c = std::any_cast<Cells>(&v)) {
    feed(h, &c->dimension, sizeof c->dimension);
    feed_list(h, c->darts);
  }
  return h;
}

std::optional<double> measure(const PortSlot& slot, std::string_view what) {
  const std::optional<Shape> shape = shape_of(slot);
  if (!shape) return std::nullopt;
  if (what == "size") return static_cast<double>(shape->size);
  if (what == "value") return shape->value;
  if (what == "min") return shape->min;
  if (what == "max") return shape->max;
  return std::nullopt;
}

}  // namespace morphomap::host::studio
