# The BWI segbot-like base used by the paper's experiments (a differential drive with a
# planar lidar). Units: metres, seconds, radians per second at the wheels, kilograms, degrees.
name: segbot
footprint_radius: 0.25
height: 0.6
wheel_base: 0.46
wheel_radius: 0.1
mass: 30
max_wheel_speed: 12.0     # rad/s at each wheel: 1.2 m/s straight ahead
max_wheel_accel: 20.0     # rad/s^2 at each wheel: 2 m/s^2
mesh: meshes/segbot.obj   # drawn by the renderer (tools/make_segbot_mesh.py writes it)
lidar:
  rays: 360
  fov: 360                # degrees
  range_min: 0.05
  range_max: 20.0
  noise_stddev: 0.01
  rate_hz: 10
  height: 0.3
