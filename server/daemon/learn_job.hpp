#pragma once
// A learning session as a job: the job's thread waits on the ticket the loop thread reports to (the session
// needs the robot, which only the loop may drive), passing the progress on to the job's status.

#include <memory>
#include <optional>
#include <string>

#include "server/daemon/jobs.hpp"
#include "server/daemon/learn_ticket.hpp"

namespace autocolor::daemon {

// What every learn job says it does.
std::string learn_job_description(const std::string& why);

// Starts the job unless one is running (then nothing). The job fails with the ticket's message if it fails.
std::optional<JobStatus> start_learn_job(JobRunner& jobs, const std::string& why, std::shared_ptr<LearnTicket> ticket);

}  // namespace autocolor::daemon
