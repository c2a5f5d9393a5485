#pragma once
// Outlet values in a checkpoint: the built-in port types (component/ports.hpp) are written and
// read here. A pack's own port type has no serializer yet, so a checkpointed run refuses it
// before frame 0, naming the outlet and the type.

#include "morphomap/component/ports.hpp"
#include "morphomap/component/state_archive.hpp"

namespace morphomap::host {

/// Whether save_port_value / load_port_value know `type`.
bool port_type_has_archive(const std::string& type);
/// Writes the slot's value; std::invalid_argument for a type port_type_has_archive refuses.
void save_port_value(const PortSlot& slot, StateWriter& archive);
/// Reads into a slot of the same type (made by the component's make_outlets).
void load_port_value(PortSlot& slot, StateReader& archive);

}  // namespace morphomap::host
