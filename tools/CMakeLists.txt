# The tmprl command line: one program, in rooms by job (tools/tmprl/): commands/ one file per
# subcommand, bench/ one file per benchmark, media/ the pictures, the replays (viewer page, video).
add_executable(tmprl
  tmprl/main.cpp
  tmprl/child_process.cpp
  # One subcommand per file.
  tmprl/commands/cmd_bench.cpp
  tmprl/commands/cmd_check.cpp
  tmprl/commands/cmd_deploy.cpp
  tmprl/commands/cmd_experiment.cpp
  tmprl/commands/cmd_import_ros.cpp
  tmprl/commands/cmd_navigate.cpp
  tmprl/commands/cmd_plan.cpp
  tmprl/commands/cmd_render.cpp
  tmprl/commands/cmd_replay.cpp
  tmprl/commands/cmd_reproduce.cpp
  tmprl/commands/cmd_slurm.cpp
  # tmprl bench NAME: one benchmark per file.
  tmprl/bench/bench_crowd.cpp
  tmprl/bench/bench_fleet.cpp
  tmprl/bench/bench_experiment.cpp
  tmprl/bench/bench_floor.cpp
  tmprl/bench/bench_nav.cpp
  tmprl/bench/bench_plan.cpp
  tmprl/bench/bench_realmap.cpp
  tmprl/bench/bench_render.cpp
  tmprl/bench/bench_replay.cpp
  tmprl/bench/bench_segmentation.cpp
  tmprl/bench/bench_sim.cpp
  tmprl/bench/bench_wait.cpp
  tmprl/bench/bench_soak.cpp
  # Pictures, replays and videos.
  tmprl/media/pictures.cpp
  tmprl/media/replay_html.cpp
  tmprl/media/replay_video.cpp
  tmprl/media/video.cpp
)
target_include_directories(tmprl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tmprl)
# Videos of replays (video.cpp): FFmpeg's libraries, found through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
target_link_libraries(tmprl PRIVATE PkgConfig::FFMPEG)
target_link_libraries(tmprl PRIVATE tmprl::learning tmprl::planning tmprl::sim tmprl::render tmprl::world tmprl_reference_grid tmprl_reference_paths
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
add_dependencies(tmprl tmprl_render_gl)  # loaded by its first perspective picture
target_compile_definitions(tmprl PRIVATE TMPRL_SOURCE_DATA_DIR="${TMPRL_SOURCE_DATA_DIR}")
