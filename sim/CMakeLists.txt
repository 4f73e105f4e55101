# sim/ holds three targets, one per job, with dependencies running one way:
#   tmprl::world   world/    the world spec, YAML reading, loading and validation, ROS map import,
#                            the world writer, trajectory and scan files (no Bullet)
#   tmprl::sim     physics/  the Bullet world, the base, the doors, the lidar, seeded streams
#   tmprl::render  render/   off-screen pictures: OSMesa, images, fonts, meshes (assimp)
# render and sim both build on world; neither needs the other.
add_subdirectory(world)
add_subdirectory(physics)
add_subdirectory(render)
