// A lesson of the studio: routes of its own under /api/sessions/S/<route>/, state kept in the
// session, runs through the job queue. The robot's interval reduction
// (problems/robot_apr20/studio_lesson.cpp) is one; routes.cpp hands a lesson every request under
// its route.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <gfo/studio/server.hpp>

#include "studio/api.hpp"
#include "studio/jobs.hpp"
#include "studio/sessions.hpp"

namespace gfo::studio::detail {

// What a lesson may use; lives as long as the API.
struct LessonContext {
  const StudioLimits& limits;
  std::mutex& mutex;  // the studio's one lock: sessions (and their lessons' state), jobs
  JobQueue& jobs;
};

class Lesson {
 public:
  virtual ~Lesson() = default;
  // The route's segment after /api/sessions/S/, and the key of its state in a session.
  virtual std::string route() const = 0;
  // Its part of GET /api/problems, under route().
  virtual nlohmann::json problems() const = 0;
  // A request to /api/sessions/S/<route>/<rest...> (rest not empty); nullopt: no such route.
  // Refuses (detail::refuse) what the client must correct.
  virtual std::optional<Reply> handle(const std::string& method,
                                      const std::vector<std::string>& rest,
                                      const std::shared_ptr<Session>& session,
                                      const std::string& body, LessonContext& context) = 0;
};

// GOOD's interval reduction on the APR 20 robot (route "robot"); with the robot, in
// problems/robot_apr20/studio_lesson.cpp.
std::unique_ptr<Lesson> make_robot_lesson();

}  // namespace gfo::studio::detail
