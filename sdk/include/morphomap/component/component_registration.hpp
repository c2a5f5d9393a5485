#pragma once
// MORPHOMAP_COMPONENT(T): the one line after a snippet's class
// (docs/components/writing-a-component.md).
//
// A snippet defines `class Foo final : public FooBase` (FooBase is generated from the spec in
// Foo.generated.hpp) and ends with MORPHOMAP_COMPONENT(morphomap_pack_<pack>::Foo). The macro
// defines the factory the generated header declares, FooBase::create(), and checks at compile time
// how Foo takes part in a checkpoint (docs/design/0007-checkpoint-and-resume.md):
//
//   - no data members of its own (sizeof(Foo) == sizeof(FooBase)): stateless by construction;
//   - `static constexpr Persistence persistence_kind = Persistence::stateless;` (with a comment
//     saying why a fresh instance behaves the same): stateless;
//   - public `void save_state(StateWriter&) const override` and `void load_state(StateReader&)
//     override`: saved;
//   - `static constexpr Persistence persistence_kind = Persistence::undeclared;`: keeps state on
//     purpose and cannot be checkpointed (a checkpoint of a model using it is refused);
//   - anything else (members and no declaration) does not compile.

#include <concepts>
#include <memory>
#include <type_traits>

#include "morphomap/component/component.hpp"

namespace morphomap {

/// Whether T itself (not a base) declares save_state / load_state with the Component signatures.
template <class T>
concept DefinesSaveState = requires {
  { &T::save_state } -> std::same_as<void (T::*)(StateWriter&) const>;
};
template <class T>
concept DefinesLoadState = requires {
  { &T::load_state } -> std::same_as<void (T::*)(StateReader&)>;
};
template <class T>
concept DeclaresPersistence = requires {
  { T::persistence_kind } -> std::convertible_to<Persistence>;
};

/// The persistence of component class T over its generated base Base; does not compile when T
/// keeps data members without saying how they survive a checkpoint.
template <class T, class Base>
consteval Persistence component_persistence() {
  static_assert(std::is_base_of_v<Base, T>,
                "MORPHOMAP_COMPONENT(T): T must derive from the generated TBase");
  static_assert(
      DefinesSaveState<T> == DefinesLoadState<T>,
      "a component that saves its state defines both `void save_state(StateWriter& archive) const "
      "override` and `void load_state(StateReader& archive) override` (public), load reading what "
      "save writes");
  if constexpr (DeclaresPersistence<T>) {
    static_assert(!DefinesSaveState<T>,
                  "a component either declares `persistence_kind` or defines "
                  "save_state/load_state, not both");
    static_assert(
        T::persistence_kind == Persistence::stateless ||
            T::persistence_kind == Persistence::undeclared,
        "persistence_kind is Persistence::stateless (nothing to save) or Persistence::undeclared "
        "(keeps "
        "state, cannot be checkpointed); to save state, define save_state and load_state instead");
    return T::persistence_kind;
  } else if constexpr (DefinesSaveState<T>) {
    return Persistence::saved;
  } else {
    static_assert(
        sizeof(T) == sizeof(Base),
        "this component has data members, which may keep something between frames: declare "
        "`static constexpr Persistence persistence_kind = Persistence::stateless;` (with a comment "
        "saying why a fresh instance behaves the same) or define `void save_state(StateWriter&) "
        "const override` and `void load_state(StateReader&) override` "
        "(docs/components/writing-a-component.md, Persistence)");
    return Persistence::stateless;
  }
}

}  // namespace morphomap

/// Defines TBase::create() for the snippet's class T (fully qualified) and checks its persistence.
#define MORPHOMAP_COMPONENT(...)                                                              \
  std::unique_ptr<::morphomap::Component> __VA_ARGS__::GeneratedBase::create() {              \
    static_assert(!std::is_abstract_v<__VA_ARGS__>,                                           \
                  "the component class must define `void execute(const Params& param, const " \
                  "Inlets& in, Outlets& out) override`");                                     \
    constexpr ::morphomap::Persistence kind =                                                 \
        ::morphomap::component_persistence<__VA_ARGS__, GeneratedBase>();                     \
    auto component = std::make_unique<__VA_ARGS__>();                                         \
    static_cast<GeneratedBase&>(*component).generated_persistence_ = kind;                    \
    return component;                                                                         \
  }
