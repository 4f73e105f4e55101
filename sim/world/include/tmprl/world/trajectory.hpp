#pragma once
// Recorded drives: poses at times (simulated seconds), and their CSV files (`t,x,y,yaw`, metres
// and radians), as `tmprl navigate --trajectory`, experiments and the renderer use them. Beside
// them, people files: where each person present stood at the same times (`t,name,x,y,radius`).

#include <string>
#include <vector>

#include "tmprl/world/geometry.hpp"

namespace tmprl::world {

/// The robot's pose at a time: the one sample type of every recorded drive (the Navigator's,
/// the executor's, experiments', the testing kit's and the renderer's).
struct TrajectorySample {
  double t = 0.0;  ///< simulated seconds
  Pose2 pose;
};
/// A recorded drive, samples in time order.
using Trajectory = std::vector<TrajectorySample>;
/// Reads a trajectory file: a `t,x,y,yaw` header, then one pose per line (metres, radians).
/// Throws LoadError with file:line:col on a bad line.
Trajectory readTrajectoryCsv(const std::string& path);
/// The points of a trajectory, for drawing.
std::vector<Vec2> positions(const Trajectory& trajectory);
/// The pose at time t (the nearest sample at or before it; the first or last outside).
Pose2 poseAt(const Trajectory& trajectory, double t);
/// Writes a trajectory file readTrajectoryCsv reads back. Throws std::runtime_error.
void writeTrajectoryCsv(const std::string& path, const Trajectory& trajectory);

/// Where one person stood at a time.
struct PersonSample {
  double t = 0.0;  ///< simulated seconds, on the clock of the drive it goes with
  std::string name;
  Vec2 position = Vec2::Zero();
  double radius = 0.25;  ///< metres
};
/// People at times: all those present at one time, then the next time, in time order.
using PeopleRecord = std::vector<PersonSample>;
/// "t,name,x,y,radius"
const char* peopleCsvHeader();
/// One line of a people file (no newline), at the precision of trajectory files.
std::string peopleCsvLine(const PersonSample& p);
/// Reads a people file. Throws LoadError with file:line:col on a bad line.
PeopleRecord readPeopleCsv(const std::string& path);
/// Writes a people file readPeopleCsv reads back. Throws std::runtime_error.
void writePeopleCsv(const std::string& path, const PeopleRecord& people);
/// The people of the latest recorded time at or before t. A time when nobody was present has no
/// lines, so a latest time more than `max_age` seconds before t shows nobody (records are taken
/// every 0.1 s by `tmprl navigate`, every 0.5 s in experiments).
std::vector<PersonSample> peopleAt(const PeopleRecord& people, double t, double max_age = 1.0);

}  // namespace tmprl::world
