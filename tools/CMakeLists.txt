# The tmprl command line: one program, one subcommand per file in tools/tmprl/.
add_executable(tmprl
  tmprl/main.cpp
  tmprl/cmd_check.cpp
  tmprl/cmd_plan.cpp
  tmprl/cmd_navigate.cpp
  tmprl/cmd_experiment.cpp
  tmprl/cmd_render.cpp
  tmprl/pictures.cpp
  tmprl/cmd_reproduce.cpp
  tmprl/cmd_import_ros.cpp
  tmprl/cmd_slurm.cpp
  tmprl/cmd_deploy.cpp
  tmprl/cmd_bench.cpp
  tmprl/bench_sim.cpp
  tmprl/bench_plan.cpp
  tmprl/bench_nav.cpp
  tmprl/bench_experiment.cpp
  tmprl/bench_render.cpp
  tmprl/bench_realmap.cpp
  tmprl/bench_soak.cpp
  tmprl/bench_crowd.cpp
  tmprl/bench_floor.cpp
  tmprl/bench_replay.cpp
  tmprl/bench_segmentation.cpp
  tmprl/cmd_replay.cpp
  tmprl/replay_html.cpp
  tmprl/replay_video.cpp
  tmprl/video.cpp
)
target_include_directories(tmprl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tmprl)
# Videos of replays (video.cpp): FFmpeg's libraries, found through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
target_link_libraries(tmprl PRIVATE PkgConfig::FFMPEG)
target_link_libraries(tmprl PRIVATE tmprl::learning tmprl::planning tmprl::sim tmprl::render tmprl::world tmprl_reference_grid tmprl_reference_paths
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(tmprl PRIVATE TMPRL_SOURCE_DATA_DIR="${TMPRL_SOURCE_DATA_DIR}")
