#pragma once
// A side-to-side sweep of the head, so that the landmarks along the field's edge come into view in turn
// while the robot walks or stands (the camera sees 57° of the 360° around it).

#include "core/world/camera.hpp"
#include "core/world/pose.hpp"

namespace autocolor::agent {

struct HeadScan {
  double amplitude_rad = 1.2;  // pan sweeps from -amplitude to +amplitude and back
  double period_s = 3.0;       // one sweep there and back; 4·amplitude/period must stay within the neck's rate
  double tilt_rad = -0.1;      // the horizon a little above the image centre: beacons, goals and near carpet

  // The head angles to command at robot time `time_s`: a triangle wave in pan, constant tilt.
  world::HeadAngles at(double time_s) const;
};

}  // namespace autocolor::agent
