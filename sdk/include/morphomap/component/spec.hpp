#pragma once
// What a component declares about itself: its family, parameters, ports and the state variables
// it reads and writes. The host checks models against specs before any frame runs.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

namespace morphomap {

/// The paper's five families, plus control flow and I/O.
enum class Family : std::uint8_t {
  sensor,
  global_clusterer,
  local_clusterer,
  cell_selector,
  topological_modifier,
  animator,
  control_flow,
  io,
};
const char* to_string(Family family);
std::optional<Family> family_from_string(const std::string& name);

/// Two integers, as a list parameter of pairs holds them (dart or point indices).
using IntPair = std::array<std::int64_t, 2>;
/// Parameter values: the types a model file can write in "params". An enumeration's value is its
/// name (a string); a list parameter's is a vector (docs/components/spec-format.md).
using ParamValue =
    std::variant<bool, std::int64_t, double, std::string, glm::vec3, std::vector<std::int64_t>,
                 std::vector<double>, std::vector<std::string>, std::vector<IntPair>>;
/// enumeration: one of a fixed set of names; ints, reals, strings, pairs: lists.
enum class ParamType : std::uint8_t {
  boolean,
  integer,
  real,
  string,
  vec3,
  enumeration,
  ints,
  reals,
  strings,
  pairs
};
const char* to_string(ParamType type);
std::optional<ParamType> param_type_from_string(const std::string& name);
/// The type a value is stored as (an enumeration's value is a string).
ParamType type_of(const ParamValue& value);
/// The value as JSON text, as a model file writes it: true, 3, 0.5, "name", [1, 2, 3],
/// [[0, 1], [2, 3]].
std::string to_string(const ParamValue& value);
/// A number as a person writes it: 0, 1e-06, 2.5 (for messages and listings).
std::string format_number(double value);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::real;
  ParamValue default_value = 0.0;
  std::optional<double> min, max;  // for integer and real, and each entry of ints and reals
  std::string doc;
  std::vector<std::string> choices = {};  // enumeration: the names it may take, in order
};

/// Why `value` is not a value of the parameter (its type, its range, its choices), or "".
std::string why_not_a_value(const ParamSpec& spec, const ParamValue& value);

struct PortSpec {
  std::string name;
  std::string type;  // a port type name ("point_pairs", "cells", ...)
  std::string doc;
  bool optional = false;  // inlets only: may stay unwired, then reads an empty value
};

/// The state variables a component may touch. Declared so the engine (and the reader of a
/// model) knows who reads and writes what.
enum StateVariable : std::uint8_t {
  kStateMotion = 1 << 0,
  kStateGMap = 1 << 1,
  kStateClusters = 1 << 2,
  kStateGeometry = 1 << 3,
  kStateFrame = 1 << 4,
};
std::string state_names(std::uint8_t mask);

struct ComponentSpec {
  std::string name;  // within its pack; the model names it pack.name
  Family family = Family::io;
  std::string doc;
  std::vector<ParamSpec> params;
  std::vector<PortSpec> inlets;
  std::vector<PortSpec> outlets;
  std::uint8_t reads = 0;   // StateVariable mask
  std::uint8_t writes = 0;  // StateVariable mask

  const ParamSpec* param(const std::string& param_name) const;
};

/// A small fluent builder so that hand-written components declare themselves plainly:
///   ComponentSpecBuilder("QuadGrid", Family::io).doc("...").param_int("width", 32,
///   1).writes(kStateGMap)
class ComponentSpecBuilder {
 public:
  ComponentSpecBuilder(std::string name, Family family);
  ComponentSpecBuilder& doc(std::string text);
  ComponentSpecBuilder& param_bool(std::string name, bool def, std::string doc = {});
  ComponentSpecBuilder& param_int(std::string name, std::int64_t def,
                                  std::optional<double> min = {}, std::optional<double> max = {},
                                  std::string doc = {});
  ComponentSpecBuilder& param_real(std::string name, double def, std::optional<double> min = {},
                                   std::optional<double> max = {}, std::string doc = {});
  ComponentSpecBuilder& param_string(std::string name, std::string def, std::string doc = {});
  ComponentSpecBuilder& param_vec3(std::string name, glm::vec3 def, std::string doc = {});
  /// One of `choices`; `def` among them.
  ComponentSpecBuilder& param_enum(std::string name, std::string def,
                                   std::vector<std::string> choices, std::string doc = {});
  /// A list: `type` ints, reals, strings or pairs, `def` a vector of its entries.
  ComponentSpecBuilder& param_list(std::string name, ParamType type, ParamValue def,
                                   std::optional<double> min = {}, std::optional<double> max = {},
                                   std::string doc = {});
  ComponentSpecBuilder& inlet(std::string name, std::string type, std::string doc = {},
                              bool optional = false);
  ComponentSpecBuilder& outlet(std::string name, std::string type, std::string doc = {});
  ComponentSpecBuilder& reads(std::uint8_t state);
  ComponentSpecBuilder& writes(std::uint8_t state);
  ComponentSpec build() const { return spec_; }
  operator ComponentSpec() const { return spec_; }

 private:
  ComponentSpec spec_;
};

}  // namespace morphomap
