#include "studio/studio_http.hpp"

#include <array>
#include <utility>

#include "model_schema.hpp"
#include "spec_json.hpp"
#include "studio/studio_files.hpp"
#include "studio/studio_protocol.hpp"

namespace morphomap::host::studio {
namespace {

namespace fs = std::filesystem;

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string percent_decode(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && hex_digit(s[i + 1]) >= 0 && hex_digit(s[i + 2]) >= 0) {
      out += static_cast<char>(hex_digit(s[i + 1]) * 16 + hex_digit(s[i + 2]));
      i += 2;
    } else {
      out += s[i] == '+' ? ' ' : s[i];
    }
  }
  return out;
}

std::string query_value(std::string_view target, std::string_view key) {
  const auto q = target.find('?');
  if (q == std::string_view::npos) return {};
  std::string_view rest = target.substr(q + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    const auto eq = pair.find('=');
    if (pair.substr(0, eq) == key && eq != std::string_view::npos)
      return percent_decode(pair.substr(eq + 1));
    if (amp == std::string_view::npos) break;
    rest = rest.substr(amp + 1);
  }
  return {};
}

HttpResponse make(const HttpRequest& request, http::status status, std::string content_type,
                  std::string body) {
  HttpResponse res{status, request.version()};
  res.set(http::field::server, "morphomap-studio");
  res.set(http::field::content_type, content_type);
  res.set(http::field::cache_control, "no-store");
  res.keep_alive(request.keep_alive());
  res.body() = std::move(body);
  res.prepare_payload();
  return res;
}

HttpResponse json_answer(const HttpRequest& request, http::status status,
                         const nlohmann::json& body) {
  return make(request, status, "application/json", body.dump(2) + "\n");
}

HttpResponse not_found(const HttpRequest& request, const std::string& what) {
  return json_answer(request, http::status::not_found, {{"error", what}});
}

const char* content_type_of(const fs::path& file) {
  static const std::array<std::pair<const char*, const char*>, 10> kTypes = {{
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".map", "application/json"},
      {".json", "application/json"},
      {".png", "image/png"},
      {".svg", "image/svg+xml"},
      {".wasm", "application/wasm"},
      {".txt", "text/plain; charset=utf-8"},
  }};
  const std::string ext = file.extension().string();
  for (const auto& [e, type] : kTypes)
    if (ext == e) return type;
  return "application/octet-stream";
}

HttpResponse front_end_missing(const HttpRequest& request, const fs::path& assets) {
  return make(request, http::status::internal_server_error, "text/plain; charset=utf-8",
              "The studio's front end was not built: there is no index.html in " + assets.string() +
                  ".\n\nIt is bundled by the CMake build when node and npm are found (they were "
                  "missing when this morphomap was built). Install them (apt-get install nodejs "
                  "npm), configure and build again, or point the studio at a built front end "
                  "with --assets DIR or MORPHOMAP_STUDIO_ASSETS=DIR.\n\nThe API still works: "
                  "/api/session, /api/components, /api/schema/model, /api/schema/protocol, "
                  "and the WebSocket /ws.\n");
}

HttpResponse static_file(const HttpRoutes& routes, const HttpRequest& request,
                         const std::string& path) {
  const std::string relative = path == "/" ? "index.html" : path.substr(1);
  const fs::path file = routes.assets / relative;
  if (path == "/" && !fs::is_regular_file(file)) return front_end_missing(request, routes.assets);
  // resolved before it is allowed: no "..", no symlink out of the assets folder
  if (relative.empty() || !path_within(file, routes.assets) || !fs::is_regular_file(file))
    return not_found(request, "no such file: " + path);
  const std::optional<std::string> body = read_text(file);
  if (!body) return not_found(request, "cannot read " + path);
  return make(request, http::status::ok, content_type_of(file), *body);
}

}  // namespace

std::string request_path(const HttpRequest& request) {
  const std::string_view target(request.target().data(), request.target().size());
  return percent_decode(target.substr(0, target.find('?')));
}

bool authorised(const HttpRequest& request, const std::string& token) {
  const std::string_view target(request.target().data(), request.target().size());
  if (!token.empty() && query_value(target, "token") == token) return true;
  const auto header = request.find("X-MorphoMap-Token");
  return header != request.end() && !token.empty() &&
         std::string_view(header->value().data(), header->value().size()) == token;
}

HttpResponse forbidden(const HttpRequest& request) {
  return json_answer(request, http::status::forbidden,
                     {{"error",
                       "forbidden: give the token the studio printed when it started, "
                       "?token=T or the X-MorphoMap-Token header"}});
}

HttpResponse answer(const HttpRoutes& routes, const HttpRequest& request) {
  if (!authorised(request, routes.token)) return forbidden(request);
  if (request.method() != http::verb::get) {
    HttpResponse res = json_answer(request, http::status::method_not_allowed,
                                   {{"error", "only GET is served here"}});
    res.set(http::field::allow, "GET");
    return res;
  }
  const std::string path = request_path(request);
  if (path == "/api/session")
    return json_answer(request, http::status::ok, routes.session.session_json());
  if (path == "/api/components")
    return make(request, http::status::ok, "application/json",
                all_specs_json(routes.session.packs()).dump(2) + "\n");
  if (path == "/api/schema/model")
    return make(request, http::status::ok, "application/json", std::string(model_schema_text()));
  if (path == "/api/schema/protocol")
    return make(request, http::status::ok, "application/json", std::string(protocol_schema_text()));
  if (path.rfind("/api/", 0) == 0 || path == "/ws")
    return not_found(request, "no endpoint " + path);
  return static_file(routes, request, path);
}

}  // namespace morphomap::host::studio
