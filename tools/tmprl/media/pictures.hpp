#pragma once
// Pictures of a finished experiment, drawn from its result files after the run (the learners
// draw nothing): maps of the plans each agent executed and of its last episode, a perspective
// snapshot, and the plots of tools/plot_learning.py.

#include <string>
#include <vector>

#include "tmprl/learning/experiment.hpp"
#include "tmprl/render/renderer.hpp"
#include "tmprl/world/trajectory.hpp"

namespace tmprl::cli {

/// The first recorded drive of each distinct plan an agent's run executed, labelled with how
/// the plan goes and how many episodes used it.
std::vector<render::LabelledPath> planTrajectories(const learning::ExperimentConfig& config,
                                                   const std::string& dir, const std::string& agent, int run);

/// The people of a people file at time t, drawn with their bodies from the world (a crowd's
/// members are named CROWD.K).
std::vector<render::PersonFigure> peopleFigures(const world::WorldSpec& spec,
                                                const world::PeopleRecord& people, double t);
/// As above, from the people file recorded beside a trajectory file; none when there is none
/// (a world without people).
std::vector<render::PersonFigure> peopleFiguresBeside(const world::WorldSpec& spec,
                                                      const std::string& trajectory_file, double t);

/// Draws the experiment's maps into DIR/images/: per agent, the distinct plans its first run
/// executed (the first drive of each) and its first run's last episode; and a perspective
/// snapshot of the last agent's last episode. Returns the files written.
std::vector<std::string> renderExperimentImages(const learning::ExperimentConfig& config,
                                                const std::string& dir);

/// The maps above and the plots (tools/plot_learning.py, python3-matplotlib) into `out`. A
/// missing Python is a warning, not a failed experiment.
void experimentPictures(const learning::ExperimentConfig& config, const std::string& out);

}  // namespace tmprl::cli
