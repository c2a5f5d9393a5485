#include "port_archive.hpp"

#include <stdexcept>

namespace morphomap::host {

namespace {

/// Calls f(T{}) with the C++ type of a built-in port type name; false when it is not one.
template <class F>
bool with_port_type(const std::string& type, F&& f) {
  if (type == PortType<bool>::name) return f(bool{}), true;
  if (type == PortType<std::int64_t>::name) return f(std::int64_t{}), true;
  if (type == PortType<double>::name) return f(double{}), true;
  if (type == PortType<std::string>::name) return f(std::string{}), true;
  if (type == PortType<glm::vec3>::name) return f(glm::vec3{}), true;
  if (type == PortType<Ints>::name) return f(Ints{}), true;
  if (type == PortType<Reals>::name) return f(Reals{}), true;
  if (type == PortType<PointPairs>::name) return f(PointPairs{}), true;
  if (type == PortType<Darts>::name) return f(Darts{}), true;
  if (type == PortType<Cells>::name) return f(Cells{}), true;
  return false;
}

template <class T>
void write_value(const T& value, StateWriter& archive) {
  if constexpr (std::is_same_v<T, Cells>) {
    archive.write(value.dimension);
    archive.write(value.darts);
  } else {
    archive.write(value);
  }
}

template <class T>
void read_value(T& value, StateReader& archive) {
  if constexpr (std::is_same_v<T, Cells>) {
    archive.read(value.dimension);
    archive.read(value.darts);
  } else {
    archive.read(value);
  }
}

}  // namespace

bool port_type_has_archive(const std::string& type) {
  return with_port_type(type, [](auto) {});
}

void save_port_value(const PortSlot& slot, StateWriter& archive) {
  const bool known = with_port_type(slot.type, [&](auto tag) {
    using T = decltype(tag);
    const T* value = std::any_cast<T>(&slot.value);
    if (!value)
      throw std::invalid_argument("a port of type '" + slot.type + "' holds another C++ type");
    write_value(*value, archive);
  });
  if (!known)
    throw std::invalid_argument("the port type '" + slot.type + "' has no checkpoint serializer");
}

void load_port_value(PortSlot& slot, StateReader& archive) {
  const bool known = with_port_type(slot.type, [&](auto tag) {
    using T = decltype(tag);
    T value{};
    read_value(value, archive);
    slot.value = std::move(value);
  });
  if (!known)
    throw std::invalid_argument("the port type '" + slot.type + "' has no checkpoint serializer");
}

}  // namespace morphomap::host
