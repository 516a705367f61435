// The studio's JSON API without the HTTP: a request (method, path, query, body) in, a reply out.
// server.cpp hands it every request under /api/; the routes and their fields are in
// studio/README.md. Thread-safe: requests may come from many threads at once.
#pragma once

#include <map>
#include <memory>
#include <string>

#include <gfo/studio/server.hpp>

namespace gfo::studio {

struct Reply {
  int status = 200;
  std::string body;
  std::string content_type = "application/json";
  std::string filename;  // set: the reply is a download of that name
  std::string cache_control = "no-store";
};

// {"error": message} with `status`.
Reply error_reply(int status, const std::string& message);

class Api {
 public:
  explicit Api(const StudioLimits& limits);
  ~Api();  // waits for the running jobs, drops the queued ones
  Api(const Api&) = delete;
  Api& operator=(const Api&) = delete;

  // A refusal becomes its 4xx reply; any other exception, a defect, is left to the caller
  // (answer_request replies 500 without its message).
  Reply handle(const std::string& method, const std::string& path,
               const std::multimap<std::string, std::string>& query, const std::string& body);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace gfo::studio
