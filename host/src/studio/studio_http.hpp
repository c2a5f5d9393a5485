#pragma once
// The studio's HTTP answers (docs/design/0016-studio.md): the token check, the bundled front end
// from the assets folder (never a file outside it), the /api endpoints; 404 as JSON, 405 for
// anything but GET. No socket here: the server hands requests in and writes what comes out.

#include <filesystem>
#include <string>

#include <boost/beast/http.hpp>

#include "studio/studio_session.hpp"

namespace morphomap::host::studio {

namespace http = boost::beast::http;
using HttpRequest = http::request<http::string_body>;
using HttpResponse = http::response<http::string_body>;

struct HttpRoutes {
  const StudioSession& session;
  std::string token;
  std::filesystem::path assets;  // index.html and what it loads
};

/// The request's path, its query cut off and %XX decoded.
std::string request_path(const HttpRequest& request);

/// The right token in the query (token=...) or in the X-MorphoMap-Token header.
bool authorised(const HttpRequest& request, const std::string& token);

/// 403 without the token; else the file or endpoint the path names.
HttpResponse answer(const HttpRoutes& routes, const HttpRequest& request);

/// A plain 403, also what a WebSocket upgrade without the token gets.
HttpResponse forbidden(const HttpRequest& request);

}  // namespace morphomap::host::studio
