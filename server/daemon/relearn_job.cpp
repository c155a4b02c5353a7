#include "server/daemon/relearn_job.hpp"

#include <chrono>
#include <cstdio>

#include "server/daemon/baseline.hpp"

namespace autocolor::daemon {
namespace {

std::string describe(const Lighting& lighting) {
  char text[64];
  std::snprintf(text, sizeof text, "%.0f lux, %.0f K", lighting.lux, lighting.cct_k);
  return text;
}

}  // namespace

std::string relearn_description(const Lighting& lighting) {
  return "rebuilds the color map for the current light (" + describe(lighting) + ") from " +
         std::to_string(kBaselineFrameCount) +
         " simulator-labelled frames; autonomous learning (Algorithm 2) replaces this when it lands";
}

JobRunner::Work make_relearn_job(const SimulationAccess& simulation, const Lighting& lighting, std::string name,
                                 double robot_time_s, std::uint64_t seed, IlluminationCatalog& catalog,
                                 CommandQueue& commands, EventLog& events) {
  return [&simulation, lighting, name = std::move(name), robot_time_s, seed, &catalog, &commands,
          &events](const JobRunner::Progress& progress) {
    std::vector<color::LabelledFrame> frames;
    for (int i = 0; i < kBaselineFrameCount; ++i) {
      progress(0.6 * i / kBaselineFrameCount, "rendering labelled frame " + std::to_string(i + 1) + " of " +
                                                  std::to_string(kBaselineFrameCount));
      auto rendered = simulation.render_labelled_frames(lighting, 1, seed + static_cast<std::uint64_t>(i));
      frames.insert(frames.end(), std::make_move_iterator(rendered.begin()), std::make_move_iterator(rendered.end()));
    }
    progress(0.6, "fitting color models and building the map");
    LearnedIllumination learned =
        learn_from_labelled_frames(frames, seed, [&](double f) { progress(0.6 + 0.35 * f, "fitting color models"); });
    progress(0.95, "storing the illumination");
    IlluminationEntry entry;
    entry.name = name;
    entry.created_unix_s =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    entry.created_robot_s = robot_time_s;
    entry.learned_how = "labelled";
    entry.origin = "map relearned from simulator labels at " + describe(lighting);
    entry.statistics = learned.statistics;
    entry.color_map = learned.color_map;
    auto stored = catalog.add(std::move(entry));
    if (!commands.push(UseIllumination{stored, "relearned from simulator labels"})) {
      throw std::runtime_error("the loop's command queue is full; illumination stored but not in use");
    }
    events.append(EventLevel::Info, "jobs", "illumination '" + stored->name + "' learned and stored", robot_time_s);
    return "illumination '" + stored->name + "' (id " + std::to_string(stored->id) + ") stored and in use";
  };
}

}  // namespace autocolor::daemon
