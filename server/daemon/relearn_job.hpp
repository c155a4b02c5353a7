#pragma once
// The learn job until autonomous learning (Algorithm 2) lands: rebuilds the color map for the current light
// from simulator-labelled frames, stores it as a new illumination and has the loop use it.

#include <cstdint>
#include <string>

#include "server/daemon/commands.hpp"
#include "server/daemon/event_log.hpp"
#include "server/daemon/illumination_catalog.hpp"
#include "server/daemon/jobs.hpp"

namespace autocolor::daemon {

std::string relearn_description(const Lighting& lighting);

// `name` must be unused in the catalog. Everything passed must outlive the job.
JobRunner::Work make_relearn_job(const SimulationAccess& simulation, const Lighting& lighting, std::string name,
                                 double robot_time_s, std::uint64_t seed, IlluminationCatalog& catalog,
                                 CommandQueue& commands, EventLog& events);

}  // namespace autocolor::daemon
