// The API's state: its parts, each in a file of its own. routes.cpp reads a request's path
// and hands it on; sessions.cpp keeps the sessions, jobs.cpp runs the jobs, and each lesson
// (lesson.hpp; the robot's in problems/robot_apr20/studio_lesson.cpp) answers the routes under its
// name.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <gfo/studio/server.hpp>

#include "studio/api.hpp"
#include "studio/api_support.hpp"
#include "studio/jobs.hpp"
#include "studio/lesson.hpp"
#include "studio/sessions.hpp"

namespace gfo::studio {

struct Api::State {
  explicit State(const StudioLimits& limits);

  // GET /api/landscape, POST /api/sessions/S/runs (routes.cpp).
  Reply landscape(const std::multimap<std::string, std::string>& query);
  Reply search_run(const std::shared_ptr<detail::Session>& session, const std::string& body_text);

  StudioLimits limits;
  nlohmann::json problems;  // the reply of GET /api/problems, built once
  nlohmann::json solvers;

  std::mutex mutex;  // sessions, their contents, the queue and the jobs' fields
  detail::Sessions sessions;
  std::vector<std::unique_ptr<detail::Lesson>> lessons;
  detail::JobQueue jobs;  // declared last but one: its workers stop before the rest goes
  detail::LessonContext context;
};

}  // namespace gfo::studio
