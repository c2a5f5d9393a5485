#include "studio/studio_command.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <random>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/asio/signal_set.hpp>

#include "exit_codes.hpp"
#include "studio/studio_server.hpp"

namespace morphomap::host {
namespace {

namespace fs = std::filesystem;

struct StudioArgs {
  fs::path model;
  unsigned short port = 0;
  std::string listen;
  bool no_open = false, no_library = false;
  fs::path out, assets, packs_dir;
};

// 128 random bits, in hex: what a page must present (another local user cannot guess it).
std::string new_token() {
  std::random_device random;
  std::string token;
  char hex[9];
  for (int i = 0; i < 4; ++i) {
    std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(random()));
    token += hex;
  }
  return token;
}

fs::path exe_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

fs::path assets_dir(const StudioArgs& a) {
  if (!a.assets.empty()) return fs::absolute(a.assets);
  if (const char* env = std::getenv("MORPHOMAP_STUDIO_ASSETS"); env && *env)
    return fs::absolute(env);
  return (exe_dir() / ".." / "share" / "morphomap" / "studio").lexically_normal();
}

// xdg-open, detached (its own session, a grandchild nobody waits for), silent: our stdout's
// first line is the URL, for scripts. A failure only means no browser opens.
void open_browser(const std::string& url) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) return;
  const pid_t child = ::fork();
  if (child < 0) return;
  if (child == 0) {
    ::setsid();
    if (::fork() != 0) ::_exit(0);
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
      ::dup2(null, 0);
      ::dup2(null, 1);
      ::dup2(null, 2);
    }
    ::execlp("xdg-open", "xdg-open", url.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
}

PackRegistry load_packs(const std::vector<fs::path>& plugin_dirs) {
  PackRegistry registry;
  registry.add_search_path(PackRegistry::search_path(plugin_dirs));
  for (const auto& d : registry.diagnostics()) std::cerr << "morphomap: " << d << "\n";
  return registry;
}

// The packs folder's earlier builds, so that its components are there again after a restart; a
// pack of the same name on the plugin path wins (it was asked for).
void load_workshop_builds(PackRegistry& packs, const fs::path& packs_dir) {
  const studio::ComponentWorkshop workshop(packs_dir);
  for (const auto& lib : workshop.built_libraries()) {
    try {
      packs.load_new_version(lib, [](const LoadedPack&) { return false; });
    } catch (const std::exception& e) {
      std::cerr << "morphomap studio: " << e.what() << "; skipped\n";
    }
  }
}

int run(const StudioArgs& a, const std::vector<fs::path>& plugin_dirs,
        const LibraryFile& library_file) {
  PackRegistry packs = load_packs(plugin_dirs);
  studio::StudioOptions options;
  if (!a.model.empty()) options.model_file = fs::absolute(a.model).lexically_normal();
  options.packs_dir =
      fs::absolute(!a.packs_dir.empty()         ? a.packs_dir
                   : options.model_file.empty() ? fs::path("packs")
                                                : options.model_file.parent_path() / "packs")
          .lexically_normal();
  load_workshop_builds(packs, options.packs_dir);
  options.library_file = a.no_library ? fs::path() : fs::absolute(library_file());
  options.output_dir =
      fs::absolute(!a.out.empty() ? a.out
                   : options.model_file.empty()
                       ? fs::path("morphomap-out") / "untitled"
                       : fs::path("morphomap-out") / options.model_file.parent_path().filename());
  studio::ServerOptions server_options;
  if (!a.listen.empty()) server_options.address = a.listen;
  server_options.port = a.port;
  server_options.token = new_token();
  server_options.assets = assets_dir(a);

  std::unique_ptr<studio::StudioSession> session;
  try {
    session = std::make_unique<studio::StudioSession>(packs, options);
  } catch (const std::exception& e) {
    std::cerr << "morphomap studio: " << e.what() << "\n";
    return kBadInput;
  }
  boost::asio::io_context io;  // after the session: destroyed first, with its connections
  std::unique_ptr<studio::StudioServer> server;
  try {
    server = std::make_unique<studio::StudioServer>(io, *session, server_options);
  } catch (const std::exception& e) {
    std::cerr << "morphomap studio: cannot listen on " << server_options.address << ":"
              << server_options.port << ": " << e.what()
              << " (--listen takes an IP address such as 127.0.0.1; a port in use: another "
                 "--port, or --port 0 for a free one)\n";
    return kUsage;
  }
  if (server_options.address != "127.0.0.1")
    std::cerr << "morphomap studio: warning: listening on " << server_options.address
              << ", not only on this machine: anyone who can reach it and has the token can "
                 "edit and run models and write files in the model's folder\n";
  const std::string host = server_options.address.find(':') != std::string::npos
                               ? "[" + server_options.address + "]"
                               : server_options.address;
  const std::string url =
      "http://" + host + ":" + std::to_string(server->port()) + "/?token=" + server_options.token;
  std::cout << "studio: " << url << std::endl;  // the first line, flushed: scripts wait for it
  if (!a.no_open) open_browser(url);

  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code&, int) {
    server->stop();
    io.stop();
  });
  server->start();
  io.run();
  std::cout << "studio: stopped" << std::endl;
  return kOk;
}

}  // namespace

Subcommand add_studio_command(CLI::App& app, const std::vector<fs::path>& plugin_dirs,
                              LibraryFile library_file) {
  auto args = std::make_shared<StudioArgs>();
  auto* cmd = app.add_subcommand(
      "studio", "edit, run and inspect a model in the browser (a local web server)");
  cmd->add_option("model", args->model, "the model file (JSON); none: a new model")
      ->check(CLI::ExistingFile);
  cmd->add_option("--port", args->port, "the port to listen on (0: a free one)")
      ->capture_default_str();
  cmd->add_option("--listen", args->listen,
                  "listen on this address instead of 127.0.0.1 (reachable by others: a warning)");
  cmd->add_flag("--no-open", args->no_open, "do not open a browser");
  cmd->add_option("--out", args->out, "output directory (default: morphomap-out/<model name>)");
  cmd->add_option("--packs-dir", args->packs_dir,
                  "the folder of the component editor's packs, one folder per pack (default: "
                  "packs/ beside the model)");
  cmd->add_option("--assets", args->assets,
                  "the front end's folder (default: MORPHOMAP_STUDIO_ASSETS, else "
                  "../share/morphomap/studio beside the executable)");
  cmd->add_flag("--no-library", args->no_library,
                "no library pane and no drafts (the library is --library, MORPHOMAP_LIBRARY or "
                "the default)");
  return {cmd, [args, &plugin_dirs, library_file = std::move(library_file)] {
            return run(*args, plugin_dirs, library_file);
          }};
}

}  // namespace morphomap::host
