#include "server/daemon/learn_job.hpp"

#include <stdexcept>

namespace autocolor::daemon {

std::string learn_job_description(const std::string& why) {
  return why + ": a learning session (Algorithm 2) — green and white by scanning in place, then each planned "
               "(pose, color) step — learns the colors of the light of the moment, stores them as an illumination "
               "(learned_how autonomous) and uses it";
}

std::optional<JobStatus> start_learn_job(JobRunner& jobs, const std::string& why, std::shared_ptr<LearnTicket> ticket) {
  return jobs.start("learn", learn_job_description(why), [ticket](const JobRunner::Progress& progress) {
    const LearnTicket::Outcome outcome = ticket->wait(progress);
    if (!outcome.succeeded) throw std::runtime_error(outcome.message);
    return outcome.message;
  });
}

}  // namespace autocolor::daemon
