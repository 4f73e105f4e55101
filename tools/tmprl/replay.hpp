#pragma once
// `tmprl replay`: a recording (recording.hpp) as an interactive page (replay_html.cpp).

#include <string>

#include "recording.hpp"

namespace tmprl::cli {

/// One self-contained HTML page that replays the recording: the map, the robot, its lidar and
/// path, the doors, a timeline with play, pause and speed, and the time and action.
std::string replayHtml(const Recording& recording);

}  // namespace tmprl::cli
