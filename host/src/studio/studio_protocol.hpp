#pragma once
// The studio protocol's JSON Schema (host/studio/protocol.schema.json, compiled in) and the
// checks of messages against it: what the server receives (#/definitions/client_message) and,
// in tests, what it sends (#/definitions/server_message).

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace morphomap::host::studio {

/// The schema's text, byte for byte host/studio/protocol.schema.json.
std::string_view protocol_schema_text();

/// Empty when `message` is a valid client message; otherwise what is wrong with it, naming the
/// message type and the offending member, in words a page's developer can act on.
std::string check_client_message(const nlohmann::json& message);

/// Likewise for a server message (the tests check everything the server sends).
std::string check_server_message(const nlohmann::json& message);

/// The request's "id", which its reply carries back (null when it has none).
inline nlohmann::json request_id(const nlohmann::json& message) {
  return message.contains("id") ? message["id"] : nlohmann::json();
}

}  // namespace morphomap::host::studio
