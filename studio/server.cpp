#include <gfo/studio/server.hpp>

#include <httplib.h>
#include <sys/socket.h>

#include <chrono>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <thread>
#include <vector>

#include "studio/api.hpp"

#ifndef GFO_STUDIO_INSTALLED_WEB_ROOT
#define GFO_STUDIO_INSTALLED_WEB_ROOT ""
#endif

namespace gfo::studio {
namespace fs = std::filesystem;

fs::path default_web_root() {
  std::vector<fs::path> candidates;
  std::error_code error;
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    // build/cli/gfobench, build/tests/test_studio and <prefix>/bin/gfobench all have their
    // share/ one folder up.
    candidates.push_back(program.parent_path().parent_path() / "share" / "gfobench" / "studio");
  }
  if (std::string(GFO_STUDIO_INSTALLED_WEB_ROOT) != "")
    candidates.emplace_back(GFO_STUDIO_INSTALLED_WEB_ROOT);
  std::string tried;
  for (const auto& candidate : candidates) {
    if (fs::is_regular_file(candidate / "index.html")) return candidate;
    tried += (tried.empty() ? "" : ", ") + candidate.string();
  }
  throw std::runtime_error("the studio's page (index.html) is in none of: " + tried +
                           "; build the target gfo_studio_web or give --web-root DIR");
}

namespace {

const std::map<std::string, std::string>& content_types() {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".png", "image/png"},
      {".svg", "image/svg+xml"},
      {".txt", "text/plain; charset=utf-8"},
      {".md", "text/plain; charset=utf-8"}};
  return types;
}

void send(httplib::Response& response, const Reply& reply) {
  response.status = reply.status;
  response.set_content(reply.body, reply.content_type.c_str());
  response.set_header("Cache-Control", "no-store");
  if (!reply.filename.empty())
    response.set_header("Content-Disposition", "attachment; filename=\"" + reply.filename + "\"");
}

}  // namespace

struct StudioServer::Impl {
  StudioOptions options;
  fs::path web_root;
  httplib::Server http;
  std::unique_ptr<Api> api;
  int port = 0;
  std::string url;
  std::thread thread;

  // The query of the request's target, each item split at its first '=' and URL-decoded.
  // httplib's own params split "problem=bbob-f1-2:instance=3" at every '=' and keep the last
  // piece, and a problem id may hold '=' (its parameters).
  static std::multimap<std::string, std::string> query_of(const httplib::Request& request) {
    std::multimap<std::string, std::string> query;
    const auto mark = request.target.find('?');
    if (mark == std::string::npos) return query;
    std::string_view rest(request.target);
    rest.remove_prefix(mark + 1);
    while (!rest.empty()) {
      const auto amp = rest.find('&');
      const std::string_view item = rest.substr(0, amp);
      rest = amp == std::string_view::npos ? std::string_view() : rest.substr(amp + 1);
      if (item.empty()) continue;
      const auto equals = item.find('=');
      const std::string key(item.substr(0, equals));
      const std::string value(equals == std::string_view::npos ? std::string_view()
                                                               : item.substr(equals + 1));
      query.emplace(httplib::detail::decode_url(key, true),
                    httplib::detail::decode_url(value, true));
    }
    return query;
  }

  void serve_file(const httplib::Request& request, httplib::Response& response) {
    std::string relative = request.path == "/" ? "index.html" : request.path.substr(1);
    // Only files of the web root: no '..', no hidden files, no absolute paths.
    const fs::path path = fs::path(relative).lexically_normal();
    const bool safe = !path.empty() && path.is_relative() &&
                      relative.find("..") == std::string::npos &&
                      relative.find('\\') == relative.npos && path.filename().string()[0] != '.';
    const auto type = content_types().find(path.extension().string());
    const fs::path file = web_root / path;
    if (!safe || type == content_types().end() || !fs::is_regular_file(file)) {
      send(response, error_reply(404, "no file '" + request.path + "' in the studio"));
      return;
    }
    std::ifstream in(file, std::ios::binary);
    std::ostringstream content;
    content << in.rdbuf();
    response.set_content(content.str(), type->second.c_str());
    response.set_header("Cache-Control", "no-cache");
  }

  explicit Impl(const StudioOptions& options_) : options(options_) {
    web_root = options.web_root.empty() ? default_web_root() : options.web_root;
    if (!fs::is_regular_file(web_root / "index.html"))
      throw std::runtime_error("web root '" + web_root.string() + "' has no index.html");
    api = std::make_unique<Api>(options.limits);
    // SO_REUSEADDR only: httplib's default adds SO_REUSEPORT, with which a second studio on the
    // same port would bind and share the requests instead of being refused.
    http.set_socket_options([](socket_t socket) {
      int yes = 1;
      setsockopt(socket, SOL_SOCKET, SO_REUSEADDR, reinterpret_cast<const void*>(&yes), sizeof yes);
    });
    http.set_payload_max_length(options.limits.max_request_bytes);
    http.set_read_timeout(10, 0);
    http.set_write_timeout(10, 0);
    const auto api_handler = [this](const httplib::Request& request, httplib::Response& response) {
      send(response, api->handle(request.method, request.path, query_of(request), request.body));
    };
    http.Get(R"(/api/.*)", api_handler);
    http.Post(R"(/api/.*)", api_handler);
    http.Get(R"(/.*)", [this](const httplib::Request& request, httplib::Response& response) {
      serve_file(request, response);
    });
    http.set_exception_handler(
        [](const httplib::Request&, httplib::Response& response, std::exception_ptr error) {
          std::string message = "internal error";
          try {
            std::rethrow_exception(error);
          } catch (const std::exception& e) {
            message += std::string(": ") + e.what();
          } catch (...) {
          }
          send(response, error_reply(500, message));
        });
    // Statuses httplib sets itself (413 over the payload cap, 400 for a malformed request, 405):
    // the same JSON form as the API's refusals.
    http.set_error_handler([this](const httplib::Request& request, httplib::Response& response) {
      if (!response.body.empty()) return;
      std::string message = "request refused with HTTP status " + std::to_string(response.status);
      if (response.status == 400)
        message =
            "the request could not be read; expected HTTP/1.1 with a Content-Length header "
            "and a JSON body (at least {}) for a POST";
      if (response.status == 413)
        message = "the request is larger than the studio takes (" +
                  std::to_string(options.limits.max_request_bytes) + " bytes at most)";
      if (response.status == 405 || response.status == 404)
        message = "no route " + request.method + " " + request.path;
      response.set_content(nlohmann_free_error(message), "application/json");
    });
    port = options.port == 0 ? http.bind_to_any_port(options.host)
                             : (http.bind_to_port(options.host, options.port) ? options.port : -1);
    if (port <= 0)
      throw std::runtime_error("cannot listen on " + options.host + ":" +
                               std::to_string(options.port) +
                               " (in use, or not an address of this machine); expected a free "
                               "port, e.g. --port 0 for any");
    url = "http://" + options.host + ":" + std::to_string(port) + "/";
  }

  // {"error": message} without pulling nlohmann into this file's interface.
  static std::string nlohmann_free_error(const std::string& message) {
    return error_reply(400, message).body;
  }
};

std::optional<std::string> exposure_warning(const std::string& host) {
  if (host == "localhost" || host == "::1" || host == "[::1]" || host.rfind("127.", 0) == 0)
    return std::nullopt;
  return "gfobench studio: listening on " + host +
         ", an address other machines may reach: anyone who can connect to this port can run "
         "jobs here; use --host 127.0.0.1 (the default) to keep it to this machine";
}

StudioServer::StudioServer(const StudioOptions& options) : impl_(std::make_unique<Impl>(options)) {}

StudioServer::~StudioServer() {
  stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

int StudioServer::port() const {
  return impl_->port;
}
const std::string& StudioServer::url() const {
  return impl_->url;
}

void StudioServer::run() {
  impl_->http.listen_after_bind();
}

void StudioServer::start() {
  impl_->thread = std::thread([this] { impl_->http.listen_after_bind(); });
  // Bound already, so requests wait in the socket's queue; stop() needs the loop running.
  while (!impl_->http.is_running())
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void StudioServer::stop() {
  impl_->http.stop();
}

}  // namespace gfo::studio
